// SPDX-License-Identifier: MIT
#pragma once

#include "command.h"

#include <iosfwd>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace CLI {
class App;
}

namespace motioncuts::cli {

/// The whole motioncuts-cli command line: every subcommand with its options declared once,
/// from which --help is generated. main() only calls run(); tests inspect app().
class CommandLine {
public:
    CommandLine();
    ~CommandLine();

    CommandLine(const CommandLine&) = delete;
    CommandLine& operator=(const CommandLine&) = delete;

    /// The CLI11 application, with one subcommand per command.
    CLI::App& app() { return *m_app; }

    /// Parses `args` (without the program name) and runs the chosen command. Help and
    /// --version go to `out` (exit 0); usage errors to `err` (exit 2); bad input files to
    /// `err` (exit 1). Options keep their parsed values: one run per object.
    int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

    /// "motioncuts-cli VERSION", as --version prints it.
    static std::string versionText();

private:
    std::unique_ptr<CLI::App> m_app;
    std::vector<std::pair<CLI::App*, CommandAction>> m_commands;
};

} // namespace motioncuts::cli
