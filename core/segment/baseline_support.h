// SPDX-License-Identifier: MIT
#pragma once

// Small helpers shared by the Barbic et al. baselines (PCA, PPCA, GMM segmenters).

#include <Eigen/Core>

namespace motioncuts::baseline {

/// Throws std::invalid_argument, prefixed with `who`, for an empty or non-finite feature
/// matrix or a frame rate that is not positive and finite.
void requireValidInput(const Eigen::MatrixXd& X, double fps, const char* who);

/// `seconds` at `fps` as a whole number of frames, at least `minimum`.
int framesFromSeconds(double seconds, double fps, int minimum);

/// Smallest r whose leading values (squared singular values or eigenvalues, descending)
/// hold `energy` of their sum; 0 when they sum to nothing.
int energyRank(const Eigen::VectorXd& descendingValues, double energy);

/// True when every row equals the first (to a relative 1e-12): no structure to segment.
bool allRowsEqual(const Eigen::MatrixXd& X);

} // namespace motioncuts::baseline
