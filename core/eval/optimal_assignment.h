// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

#include <vector>

namespace motioncuts {

/// Maximum-weight one-to-one assignment of rows to columns (Hungarian / Kuhn-Munkres,
/// O(max(R, C)^3)). Returns, per row, its column or -1 if the row is left unassigned
/// (only when R > C, or when its assigned weight would be <= 0: pairs of weight <= 0 are
/// never reported). Throws std::invalid_argument on non-finite weights.
std::vector<int> maximumWeightAssignment(const Eigen::MatrixXd& weights);

} // namespace motioncuts
