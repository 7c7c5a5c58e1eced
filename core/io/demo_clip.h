// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/cut_segment.h"
#include "core/skeleton/clip.h"

#include <vector>

namespace motioncuts {

/// A procedurally generated clip that ships with MotionCuts (data/demo.*), so the editor
/// and the tests have a clip with known behaviours without the CMU database.
///
/// The skeleton is CMU-like (24 bones, `:units length 0.45`, `angle deg`, Y up, facing +Z);
/// the motion is 36 s at 120 fps: walk, jump, punch, leg_kick, squat, walk, blended over
/// 0.5 s at each boundary, plus small smooth noise from a fixed-seed SplitMix64 generator
/// (no std:: distributions, so the values do not depend on the standard library).
/// Angles are rounded to 0.01 degree and translations to 0.001 length units, so the clip
/// equals what AmcWriter writes and AmcReader reads back.
Clip makeDemoClip();

/// The behaviours of makeDemoClip(), in its frame numbers (1-based, inclusive, 120 fps);
/// each boundary is the middle of a blend.
std::vector<CutSegment> demoGroundTruth();

} // namespace motioncuts
