// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace motioncuts {

/// Features of a clip resampled to a working rate: one row per working frame.
struct FeatureMatrix {
    Eigen::MatrixXd values;       ///< workingFrames x dimensions
    double fps = 30.0;            ///< working frame rate
    std::vector<int> sourceRows;  ///< Motion row (0-based) each working frame was taken from
    std::vector<std::string> names; ///< one per column, for display and debugging

    int frameCount() const { return int(values.rows()); }
    int dimension() const { return int(values.cols()); }
};

} // namespace motioncuts
