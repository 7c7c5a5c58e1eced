// SPDX-License-Identifier: MIT
#pragma once

#include "core/features/feature_matrix.h"
#include "core/skeleton/clip.h"

namespace motioncuts {

/// Barbic et al. (2004)'s features: every joint that has rotation channels (the root included)
/// contributes its local rotation L_j = G_parent^T G_j (ForwardKinematics) as a unit
/// quaternion (w, x, y, z), so D = 4J for the J such joints. The rotation itself, not how a
/// file writes it: an AMC clip and its BVH export (other Euler order, no rest axes) give the
/// same features. Translations and `l` dofs are ignored.
///
/// Working frame i is Motion row round(i * motion.fps / workingFps) (nearest row; rows are
/// repeated when workingFps exceeds the source rate), recorded in FeatureMatrix::sourceRows.
/// Since q and -q are the same rotation, each joint's sign is kept continuous over working
/// frames (dot(q_t, q_{t-1}) >= 0), starting with w >= 0.
///
/// Throws std::invalid_argument when workingFps or motion.fps is not positive and finite, or
/// when the motion's channel count does not match the skeleton's. An empty motion gives an
/// empty matrix (0 rows, 4J columns).
FeatureMatrix quaternionFeatures(const Clip& clip, double workingFps);

} // namespace motioncuts
