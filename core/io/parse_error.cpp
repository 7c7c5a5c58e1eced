// SPDX-License-Identifier: MIT
#include "core/io/parse_error.h"

namespace motioncuts {

namespace {
std::string describe(const std::string& path, int line, int column, const std::string& message)
{
    std::string text = path;
    if (line > 0) {
        text += ':' + std::to_string(line);
        if (column > 0)
            text += ':' + std::to_string(column);
    }
    return text + ": " + message;
}
} // namespace

ParseError::ParseError(std::string path, int line, int column, std::string message)
    : std::runtime_error(describe(path, line, column, message))
    , m_path(std::move(path))
    , m_line(line)
    , m_column(column)
    , m_message(std::move(message))
{
}

} // namespace motioncuts
