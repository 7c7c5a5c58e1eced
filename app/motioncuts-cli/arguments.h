// SPDX-License-Identifier: MIT
#pragma once

#include "command.h"

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace motioncuts::cli {

/// Minimal option parser: "--name value", "--name=value", boolean "--flag", positionals.
/// Unknown options and missing values throw UsageError.
class Arguments {
public:
    /// `valued` lists options that take a value, `flags` options that do not.
    Arguments(const std::vector<std::string>& args, std::set<std::string> valued, std::set<std::string> flags);

    bool has(const std::string& name) const;
    std::optional<std::string> value(const std::string& name) const;
    std::vector<std::string> values(const std::string& name) const; ///< every occurrence
    std::string required(const std::string& name) const;            ///< throws UsageError when absent
    double number(const std::string& name, double fallback) const;  ///< throws UsageError when not a number
    int integer(const std::string& name, int fallback) const;
    const std::vector<std::string>& positionals() const { return m_positionals; }

private:
    std::vector<std::pair<std::string, std::string>> m_options;
    std::vector<std::string> m_positionals;
};

} // namespace motioncuts::cli
