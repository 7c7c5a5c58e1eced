// SPDX-License-Identifier: MIT
// motioncuts-cli: inspect, segment, evaluate and export Acclaim ASF/AMC clips.
#include "command_line.h"

#include "core/engine/heap_reuse.h"

#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
    // `--version` alone answers without building the command line (eight subcommands, their
    // options and validators): the same text CLI11's version flag prints.
    if (argc == 2 && std::strcmp(argv[1], "--version") == 0) {
        const std::string text = motioncuts::cli::CommandLine::versionText() + '\n';
        return std::fwrite(text.data(), 1, text.size(), stdout) == text.size() && std::fflush(stdout) == 0 ? 0 : 1;
    }
    motioncuts::reuseFreedHeapMemory(); // batch, library and the evaluations run many segmentations
    motioncuts::cli::CommandLine commandLine;
    return commandLine.run(std::vector<std::string>(argv + 1, argv + argc), std::cout, std::cerr);
}
