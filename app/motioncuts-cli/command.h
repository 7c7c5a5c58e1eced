// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
#include <iosfwd>
#include <string>

namespace motioncuts::cli {

/// Exit codes of motioncuts-cli.
enum ExitCode { ExitOk = 0, ExitBadInput = 1, ExitUsage = 2 };

/// Bad command-line usage that parsing cannot see (e.g. a malformed --range): exit code 2.
struct UsageError {
    std::string message;
};

/// A subcommand's work once its options are parsed: reports to `out`, diagnostics to `err`,
/// returns an ExitCode. Bad input files throw ParseError / std::runtime_error (exit code 1).
using CommandAction = std::function<int(std::ostream& out, std::ostream& err)>;

} // namespace motioncuts::cli
