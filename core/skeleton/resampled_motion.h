// SPDX-License-Identifier: MIT
#pragma once

#include "core/skeleton/clip.h"

namespace motioncuts {

/// Rows firstRow..lastRow of `motion` at `fps` frames per second (a lower rate than the
/// motion's): every (motion.fps / fps)-th row, the nearest one where the ratio is not whole,
/// so 120 -> 30 fps keeps rows 0, 4, 8, ... exactly as they are (no blending of angles).
/// Throws std::invalid_argument for an empty or out-of-range row range or a rate that is not
/// positive or above the motion's.
Motion resampledMotion(const Motion& motion, int firstRow, int lastRow, double fps);

} // namespace motioncuts
