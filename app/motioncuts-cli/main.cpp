// SPDX-License-Identifier: MIT
// motioncuts-cli: inspect, segment, evaluate and export Acclaim ASF/AMC clips.
#include "command.h"

#include "core/io/parse_error.h"

#include <exception>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace {

const char* const kUsage = R"(usage: motioncuts-cli COMMAND [options]

commands:
  info CLIP.amc [--asf FILE] [--fps F]
  export CLIP.amc --range A:B --out DIR [--format amc|bvh] [--asf FILE] [--force]
  segment CLIP.amc [--sigma S] [--k K] [--method spectral|exact|pca|ppca|gmm] [--auto]
          [--features NAME] [--window S] [--no-refine] [--fps F] [--asf FILE] --out cuts.csv|cuts.json
  evaluate --gt FILE [--trial 86_01] [--sweep-sigma] CLIP.amc...
  evaluate-splices [--seed S] [--count N] [--clips-per-splice M|A-B] [--window S,...] [--sweep]
                   [--objective ncut,null,excess,kkm] [--no-auto] DIR...
  batch DIR --out DIR [--jobs N]
  bench [CLIP.amc | --splice DIR --frames N [--write-splice FILE.amc]] [--baselines] [--skip-spectral]
  make-demo --out DIR

exit codes: 0 ok, 1 bad input, 2 bad usage
)";

} // namespace

int main(int argc, char** argv)
{
    using namespace motioncuts::cli;
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        (args.empty() ? std::cerr : std::cout) << kUsage;
        return args.empty() ? ExitUsage : ExitOk;
    }
    const std::map<std::string, int (*)(const std::vector<std::string>&, std::ostream&)> commands = {
        {"info", runInfo},         {"export", runExport}, {"segment", runSegment}, {"evaluate", runEvaluate}, {"evaluate-splices", runEvaluateSplices},
        {"batch", runBatch},       {"bench", runBench},   {"make-demo", runMakeDemo},
    };
    const auto command = commands.find(args[0]);
    if (command == commands.end()) {
        std::cerr << "motioncuts-cli: unknown command '" << args[0] << "'\n\n" << kUsage;
        return ExitUsage;
    }
    args.erase(args.begin());
    try {
        return command->second(args, std::cout);
    } catch (const UsageError& e) {
        std::cerr << "motioncuts-cli " << command->first << ": " << e.message << "\n\n" << kUsage;
        return ExitUsage;
    } catch (const motioncuts::ParseError& e) {
        std::cerr << "motioncuts-cli: " << e.what() << '\n';
        return ExitBadInput;
    } catch (const std::exception& e) {
        std::cerr << "motioncuts-cli: " << e.what() << '\n';
        return ExitBadInput;
    }
}
