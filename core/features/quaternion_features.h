// SPDX-License-Identifier: MIT
#pragma once

#include "core/features/feature_matrix.h"
#include "core/skeleton/clip.h"

namespace motioncuts {

/// Barbic et al. (2004)'s features: every bone that has rotation dofs (the root included)
/// contributes its local AMC rotation as a unit quaternion (w, x, y, z), so D = 4J for the
/// J such bones. Translations (the root's tx/ty/tz) and `l` dofs are ignored.
///
/// Working frame i is Motion row round(i * motion.fps / workingFps) (nearest row; rows are
/// repeated when workingFps exceeds the source rate), recorded in FeatureMatrix::sourceRows.
/// A bone's rotation is composed from its dofs in their ASF order, the first dof applied
/// first (M = R_last * ... * R_first, the Acclaim convention); angles are read in degrees or
/// radians per Motion::anglesInDegrees. Since q and -q are the same rotation, each bone's
/// sign is kept continuous over working frames (dot(q_t, q_{t-1}) >= 0), starting with w >= 0.
///
/// Throws std::invalid_argument when workingFps or motion.fps is not positive and finite, or
/// when the motion's channel count does not match the skeleton's. An empty motion gives an
/// empty matrix (0 rows, 4J columns).
FeatureMatrix quaternionFeatures(const Clip& clip, double workingFps);

} // namespace motioncuts
