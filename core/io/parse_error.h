// SPDX-License-Identifier: MIT
#pragma once

#include <stdexcept>
#include <string>

namespace motioncuts {

/// A problem in a user's file, located so the user can fix it.
/// what() reads "path:line:column: message" (line/column omitted when 0).
class ParseError : public std::runtime_error {
public:
    ParseError(std::string path, int line, int column, std::string message);

    const std::string& path() const { return m_path; }
    int line() const { return m_line; }     ///< 1-based; 0 when not tied to a line
    int column() const { return m_column; } ///< 1-based; 0 when not tied to a column
    const std::string& message() const { return m_message; }

private:
    std::string m_path;
    int m_line;
    int m_column;
    std::string m_message;
};

} // namespace motioncuts
