// SPDX-License-Identifier: MIT
#pragma once

#include <algorithm>
#include <cstddef>
#include <string_view>
#include <utility>

namespace motioncuts {

/// Line and column (both 1-based) of byte `offset` (0-based) of `text`: where a JSON
/// parser's byte position points, for a ParseError a person can find.
inline std::pair<int, int> lineAndColumn(std::string_view text, std::size_t offset)
{
    offset = std::min(offset, text.size());
    const std::string_view before = text.substr(0, offset);
    const int line = 1 + int(std::count(before.begin(), before.end(), '\n'));
    const std::size_t lineStart = before.rfind('\n');
    return {line, int(offset - (lineStart == std::string_view::npos ? 0 : lineStart + 1)) + 1};
}

} // namespace motioncuts
