// SPDX-License-Identifier: MIT
#pragma once

#include "core/skeleton/clip.h"
#include "core/skeleton/skeleton.h"

#include <string>
#include <string_view>

namespace motioncuts {

/// How to read an AMC file (AMC files do not store their frame rate).
struct AmcReadOptions {
    double fps = 120.0; ///< frames per second of the file (CMU: 120); must be > 0
};

/// Reads Acclaim motion files (AMC) against their skeleton.
///
/// Accepts `:FULLY-SPECIFIED`, `:DEGREES`/`:RADIANS`, `#` comment lines (the leading ones are
/// kept in Motion::headerLines), frame numbers starting anywhere and increasing by exactly 1,
/// bone lines in any order within a frame (names case-insensitive), each bone at most once per
/// frame with exactly as many values as its dofs; bones without dofs may be absent.
/// Values are stored exactly as in the file, laid out as Skeleton::channelOffsets().
///
/// Reads the file once into memory and scans it with pointers (no per-line allocation).
class AmcReader {
public:
    /// Reads and parses `path`. Throws ParseError (path, line, column, what was expected) on
    /// every problem in the file; std::invalid_argument when `options.fps` is not positive or
    /// the skeleton has no bones.
    static Motion readFile(const std::string& path, const Skeleton& skeleton, const AmcReadOptions& options = {});

    /// Parses AMC text already in memory; `pathForErrors` is used only in error messages.
    static Motion parse(std::string_view text, const Skeleton& skeleton, const std::string& pathForErrors,
                        const AmcReadOptions& options = {});
};

} // namespace motioncuts
