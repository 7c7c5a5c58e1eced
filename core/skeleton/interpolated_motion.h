// SPDX-License-Identifier: MIT
#pragma once

#include "core/skeleton/clip.h"

namespace motioncuts {

/// Rows firstRow..lastRow of `motion` (0-based, inclusive) resampled to `fps` frames per
/// second, higher or lower than the motion's: frame k of the result is the pose at
/// k / fps seconds after firstRow, for every such time up to lastRow's, so a range of n
/// rows gives floor((n - 1) * fps / motion.fps) + 1 frames (+1e-9 against rounding).
///
/// Between two source rows, translations (and the Acclaim `l` stretch) are interpolated
/// linearly; a joint's rotation is interpolated by slerp of the rotation its three rotation
/// channels compose (Joint::firstListedRotationFirst order) and written back as angles of
/// the same channels, choosing among the equivalent angle triples the one nearest the
/// source's, so curves stay continuous. A joint with fewer than three rotation channels
/// (an Acclaim knee) cannot hold every rotation in between: its angles are interpolated
/// linearly, which is the slerp about a single axis. Angles in the motion's unit; the result
/// starts at frame number 1 and keeps the header lines.
/// Throws std::invalid_argument for an empty or out-of-range row range, a rate that is not a
/// positive number, or a motion whose channel count is not the skeleton's.
Motion interpolatedMotion(const Skeleton& skeleton, const Motion& motion, int firstRow, int lastRow, double fps);

} // namespace motioncuts
