// SPDX-License-Identifier: MIT
#pragma once

#include "core/skeleton/clip.h"

#include <optional>
#include <string_view>

namespace motioncuts {

/// What a file format may leave unsaid about a clip, read off its motion instead: where the
/// root is, which axis is up, and what the length unit is. Formats that say it (an ASF's
/// `:units`) need none of these.

/// The topmost joint (fewest steps below joints[0], then the first in joint order) whose
/// channels change over the clip (a fixed top joint, as BVH exporters often add above the hips,
/// is not the root). In a clip where nothing changes (one frame), the topmost joint whose values
/// leave the rest pose (rotations 0, positions that replace the offset equal to it); 0 when
/// there is none.
int topMovingJoint(const Skeleton& skeleton, const Motion& motion);

/// The axis the body stands along: over up to 200 frames spread over the clip, the median
/// extent of the body (Skeleton::rootJoint and the joints below it, their End Sites included;
/// a fixed joint above the root is left out) along Y and along Z (a standing or walking body is about three times
/// taller than it is wide or deep); Y unless Z is clearly the longer.
UpAxis detectUpAxis(const Skeleton& skeleton, const Motion& motion);

/// Metres per file unit for a file that does not say: the body's median height over the
/// frames (measured as detectUpAxis does), taken along `up` in file units, against the height of a person (1.7 m) in
/// metres, centimetres, inches and millimetres, the nearest ratio on a log scale (1.7 means metres, 170 centimetres, 67
/// inches, 1,700 millimetres). 0.01 when nothing can be measured.
double guessMetresPerUnit(const Skeleton& skeleton, const Motion& motion, UpAxis up);

/// The up axis (`up` when given, else detectUpAxis) and guessMetresPerUnit along it, from one
/// pass of forward kinematics over the sampled frames (what the BVH reader uses).
struct UpAndUnit {
    UpAxis up = UpAxis::Y;
    double metresPerUnit = 0.01;
};
UpAndUnit guessUpAndUnit(const Skeleton& skeleton, const Motion& motion, std::optional<UpAxis> up = {});

/// The figure's median height along `up`, in file units (what guessMetresPerUnit compares).
double medianBodyHeight(const Skeleton& skeleton, const Motion& motion, UpAxis up);

/// "m", "cm", "in", "mm" -> metres per unit; nullopt otherwise.
std::optional<double> metresPerUnitFromName(std::string_view name);
/// "y", "z" (either case) -> UpAxis; nullopt otherwise.
std::optional<UpAxis> upAxisFromName(std::string_view name);

} // namespace motioncuts
