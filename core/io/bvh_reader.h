// SPDX-License-Identifier: MIT
#pragma once

#include "core/skeleton/clip.h"

#include <optional>
#include <string>
#include <string_view>

namespace motioncuts {

/// How to read a BVH file: BVH stores neither its length unit nor its up axis.
struct BvhReadOptions {
    std::optional<double> metresPerUnit; ///< overrides the guess (guessMetresPerUnit)
    std::optional<UpAxis> up; ///< overrides the detection (detectUpAxis)
};

/// Reads Biovision hierarchy files (BVH) into the neutral clip model.
///
/// Accepts every legal form seen in the wild: 0, 3 or 6 channels (any count, each of the six
/// names at most once; a joint may also have no CHANNELS line) on any joint, positions on any
/// joint, any rotation order per joint, `End Site`, `ROOT` with or without positions, names with
/// spaces, colons and dots (`mixamorig:Hips`), a `{` on the ROOT/JOINT/End Site line, tabs, runs
/// of spaces, CRLF, a final line without a newline, numbers such as `-1.2e-05`, `+2` or `.25`,
/// `Frames:273` written without a space, any positive `Frame Time`. Keywords are
/// case-insensitive. Refused: a second ROOT (one skeleton per file), two joints whose names
/// differ only in case, values beyond 1e6 in magnitude.
///
/// Motion values are kept as read (a value too small for a double, 1e-400, is 0); a joint's
/// position channels replace its OFFSET along their axes (the reading of Blender, MotionBuilder
/// and the Bandai files, whose position channels repeat the offsets); rotations act in the
/// reverse of the listed order (`Zrotation Xrotation Yrotation` is R = Rz Rx Ry on column
/// vectors). Row 0 is frame 1. Motion::fps is 1 / Frame Time, rounded to a whole number when
/// within a relative 1e-4 of one (0.0333333 is 30 fps, 0.0083333 is 120; 0.0333667 stays 29.97).
///
/// The skeleton's Skeleton::rootJoint is the topmost joint whose channels move (topMovingJoint);
/// its length unit and up axis are guessed from the posed frames (guessUpAndUnit) unless the
/// options set them.
class BvhReader {
public:
    /// Reads and parses `path`. Throws ParseError (path, line, column, what was expected) on
    /// every problem in the file; std::invalid_argument for bad options, as parse().
    static Clip readFile(const std::string& path, const BvhReadOptions& options = {});

    /// Parses BVH text already in memory; `pathForErrors` is used only in error messages.
    /// Throws std::invalid_argument when options.metresPerUnit is set but not positive and finite.
    static Clip parse(std::string_view text, const std::string& pathForErrors, const BvhReadOptions& options = {});
};

} // namespace motioncuts
