// SPDX-License-Identifier: MIT
#pragma once

#include "core/skeleton/clip.h"

namespace motioncuts {

/// `motion` moved over the floor so that the root (Skeleton::rootJoint) stands at the
/// horizontal origin in its first frame: the same horizontal shift (file length units; X and
/// Z for a Y-up skeleton, X and Y for a Z-up one) is applied to the root's translation
/// channels in every frame, so the path keeps its shape and the height is untouched. Joints
/// above the root carry no motion (that is what makes it the root), so the root's rest place
/// is the sum of their offsets and its own. A horizontal axis without a root translation
/// channel cannot move and is left as it is. Throws std::invalid_argument when the motion's
/// channel count is not the skeleton's or the motion is empty.
Motion recentredMotion(const Skeleton& skeleton, const Motion& motion);

} // namespace motioncuts
