// SPDX-License-Identifier: MIT
#pragma once

#include <charconv>
#include <string>

namespace motioncuts {

/// Appends the shortest decimal text that reads back as exactly `value` (std::to_chars).
/// Used by every writer so that write -> read round trips are bit-exact.
inline void appendShortest(std::string& out, double value)
{
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, result.ptr);
}

inline std::string shortestText(double value)
{
    std::string text;
    appendShortest(text, value);
    return text;
}

} // namespace motioncuts
