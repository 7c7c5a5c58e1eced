// SPDX-License-Identifier: MIT
#pragma once

#include "core/skeleton/skeleton.h"

#include <string>
#include <string_view>

namespace motioncuts {

/// Reads Acclaim skeleton files (ASF), as written by CMU/VICON and in the other legal forms of
/// the Acclaim spec: `:version`, `:name`, `:units`, `:documentation`, `:root`, `:bonedata`,
/// `:hierarchy` (and `:skin`, ignored). Keywords and names are case-insensitive; `#` comments,
/// CRLF/LF, tabs, blank lines and a UTF-8 BOM are accepted.
///
/// The result is the neutral Skeleton (skeletonFromAcclaim): joints[0] is the root (name "root", channels = the
/// `:root order`), the other bones in topological order (the file order when it already is one,
/// otherwise the smallest reordering of it), lengths in file units, angles in the ASF's unit.
/// Directions are normalised only when the file's are not unit length (to 1e-6).
class AsfReader {
public:
    /// Reads and parses `path`. Throws ParseError (path, line, column, what was expected) for
    /// every problem: missing/unreadable file, empty or binary file, unknown keywords, bad
    /// numbers, duplicate bones, undefined parents, cycles, unreachable bones, ...
    static Skeleton readFile(const std::string& path);

    /// Parses ASF text already in memory; `pathForErrors` is used only in error messages.
    static Skeleton parse(std::string_view text, const std::string& pathForErrors);
};

} // namespace motioncuts
