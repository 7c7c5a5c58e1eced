// SPDX-License-Identifier: MIT
#include "command_line.h"

#include "batch_command.h"
#include "bench_command.h"
#include "evaluate_command.h"
#include "evaluate_splices_command.h"
#include "export_command.h"
#include "export_library_command.h"
#include "info_command.h"
#include "library_command.h"
#include "make_demo_command.h"
#include "segment_command.h"

#include "core/io/parse_error.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <exception>
#include <ostream>

namespace motioncuts::cli {

namespace {

const char* const kProgram = "motioncuts-cli";

} // namespace

CommandLine::CommandLine()
    : m_app(std::make_unique<CLI::App>("Inspect, segment, evaluate and export Acclaim ASF/AMC motion-capture clips.", kProgram))
{
    CLI::App& app = *m_app;
    app.set_version_flag("--version", versionText(), "Print the version and exit");
    app.require_subcommand(1);
    const std::string exitCodes = "Exit codes: 0 ok, 1 bad input, 2 bad usage.";
    app.footer(exitCodes); // inherited by the subcommands added below
    using AddCommand = CommandAction (*)(CLI::App&);
    for (const AddCommand add : {addInfoCommand, addExportCommand, addSegmentCommand, addEvaluateCommand,
                                 addEvaluateSplicesCommand, addBatchCommand, addLibraryCommand, addExportLibraryCommand,
                                 addBenchCommand, addMakeDemoCommand}) {
        CommandAction action = add(app);
        m_commands.emplace_back(app.get_subcommands({}).back(), std::move(action));
    }
    app.footer("Run 'motioncuts-cli COMMAND --help' for a command's options.\n" + exitCodes);
}

CommandLine::~CommandLine() = default;

std::string CommandLine::versionText() { return std::string(kProgram) + " " + MOTIONCUTS_VERSION; }

int CommandLine::run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err)
{
    CLI::App& app = *m_app;
    if (args.empty()) {
        err << app.help();
        return ExitUsage;
    }
    std::vector<std::string> reversed(args.rbegin(), args.rend()); // CLI11 pops arguments from the back
    if (args.size() == 1 && args[0] == "help")
        reversed = {"--help"};
    // CLI11 would call a misspelt command an unexpected argument; name the mistake.
    const std::string& first = args[0];
    const bool isCommand = std::any_of(m_commands.begin(), m_commands.end(),
                                       [&](const auto& command) { return command.first->get_name() == first; });
    if (!first.empty() && first[0] != '-' && first != "help" && !isCommand) {
        err << kProgram << ": unknown command '" << first << "'\nRun '" << kProgram << " --help' for the commands.\n";
        return ExitUsage;
    }

    std::string commandName;
    try {
        app.parse(reversed);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == int(CLI::ExitCodes::Success))
            return app.exit(e, out, err); // --help, --version
        const auto selected = app.get_subcommands();
        const std::string name = selected.empty() ? std::string(kProgram) : std::string(kProgram) + " " + selected.front()->get_name();
        err << name << ": " << e.what() << "\nRun '" << name << " --help' for the options.\n";
        return ExitUsage;
    }

    for (const auto& [command, action] : m_commands) {
        if (!command->parsed())
            continue;
        const std::string name = std::string(kProgram) + " " + command->get_name();
        try {
            return action(out, err);
        } catch (const UsageError& e) {
            err << name << ": " << e.message << "\nRun '" << name << " --help' for the options.\n";
            return ExitUsage;
        } catch (const ParseError& e) {
            err << kProgram << ": " << e.what() << '\n';
            return ExitBadInput;
        } catch (const std::exception& e) {
            err << kProgram << ": " << e.what() << '\n';
            return ExitBadInput;
        }
    }
    return ExitUsage; // unreachable: require_subcommand(1)
}

} // namespace motioncuts::cli
