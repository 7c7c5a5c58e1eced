// SPDX-License-Identifier: MIT
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace motioncuts::cli {

/// Exit codes of motioncuts-cli.
enum ExitCode { ExitOk = 0, ExitBadInput = 1, ExitUsage = 2 };

/// Thrown for bad command-line usage (exit code 2); the message is printed with the usage.
struct UsageError {
    std::string message;
};

/// Each subcommand: `args` excludes the program and subcommand names. Returns an ExitCode.
/// Bad input files are reported by throwing ParseError / std::runtime_error (exit code 1).
int runInfo(const std::vector<std::string>& args, std::ostream& out);
int runExport(const std::vector<std::string>& args, std::ostream& out);
int runSegment(const std::vector<std::string>& args, std::ostream& out);
int runEvaluate(const std::vector<std::string>& args, std::ostream& out);
int runEvaluateSplices(const std::vector<std::string>& args, std::ostream& out);
int runBatch(const std::vector<std::string>& args, std::ostream& out);
int runBench(const std::vector<std::string>& args, std::ostream& out);
int runMakeDemo(const std::vector<std::string>& args, std::ostream& out);

} // namespace motioncuts::cli
