// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/amc_reader.h"
#include "core/skeleton/clip.h"

#include <optional>
#include <string>
#include <string_view>

namespace motioncuts {

/// The ASF that belongs to `amcPath`: "dir/86_01.amc" -> "dir/86.asf" (the subject's prefix
/// before the first '_', extension matched case-insensitively) when it exists; otherwise the
/// only .asf in the same folder; "" when there is none, or several and none matches.
std::string findAsfFor(const std::string& amcPath);

/// How to open a clip of any supported format.
struct ClipLoadOptions {
    std::string skeletonPath;            ///< an AMC's ASF; found beside it when empty; unused for BVH
    double amcFps = 120.0;               ///< AMC files do not store their rate (CMU: 120)
    std::optional<double> metresPerUnit; ///< overrides the file's unit (or a BVH's guessed one)
    std::optional<UpAxis> up;            ///< overrides the up axis (Y for Acclaim, detected for BVH)
    std::optional<ClipFormat> format;    ///< the file's format; unset: from the extension (isBvhPath)
};

/// True when `path` names a BVH file (extension .bvh, any case).
bool isBvhPath(const std::string& path);

/// Opens `path` as BVH (options.format, else isBvhPath) or as AMC with its ASF. Throws
/// ParseError for any problem, including a `path` that is not a regular file (directory, FIFO).
Clip loadClip(const std::string& path, const ClipLoadOptions& options);

/// A clip whose motion text is already in memory (e.g. read from standard input), as
/// `format`; an AMC's skeleton is read from options.skeletonPath, which must then be set.
/// `nameForErrors` (e.g. "<stdin>") names the text in messages and becomes Clip::motionPath.
/// Throws ParseError for any problem.
Clip parseClip(std::string_view text, const std::string& nameForErrors, ClipFormat format,
               const ClipLoadOptions& options);

/// Reads `amcPath` with its skeleton (`asfPath`, or findAsfFor(amcPath) when empty).
/// Throws ParseError for any problem in either file, including
/// "no ASF found beside <amcPath>; pass --asf".
Clip loadClip(const std::string& amcPath, const std::string& asfPath = "", const AmcReadOptions& options = {});

} // namespace motioncuts
