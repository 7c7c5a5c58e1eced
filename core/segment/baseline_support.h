// SPDX-License-Identifier: MIT
#pragma once

// Small helpers shared by the Barbic et al. baselines (PCA, PPCA, GMM segmenters).

#include <Eigen/Core>

namespace motioncuts::baseline {

/// `seconds` at `fps` as a whole number of frames, at least `minimum`.
int framesFromSeconds(double seconds, double fps, int minimum);

/// Smallest r whose leading values (squared singular values or eigenvalues, descending)
/// hold `energy` of their sum; 0 when they sum to nothing.
int energyRank(const Eigen::VectorXd& descendingValues, double energy);

/// True when every row equals the first (to a relative 1e-12): no structure to segment.
bool allRowsEqual(const Eigen::MatrixXd& X);

} // namespace motioncuts::baseline
