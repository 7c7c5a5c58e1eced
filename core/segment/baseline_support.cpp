// SPDX-License-Identifier: MIT
#include "core/segment/baseline_support.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace motioncuts::baseline {

void requireValidInput(const Eigen::MatrixXd& X, double fps, const char* who)
{
    if (X.rows() == 0 || X.cols() == 0)
        throw std::invalid_argument(std::string(who) + ": empty feature matrix");
    if (!X.allFinite())
        throw std::invalid_argument(std::string(who) + ": features contain NaN or infinity");
    if (!(fps > 0.0) || !std::isfinite(fps))
        throw std::invalid_argument(std::string(who) + ": fps must be positive and finite");
}

int framesFromSeconds(double seconds, double fps, int minimum)
{
    return std::max(minimum, int(std::lround(seconds * fps)));
}

int energyRank(const Eigen::VectorXd& descendingValues, double energy)
{
    const double total = descendingValues.sum();
    if (!(total > 0.0))
        return 0;
    double kept = 0.0;
    for (Eigen::Index r = 0; r < descendingValues.size(); ++r) {
        kept += descendingValues[r];
        // The tolerance keeps energy = 1 from asking for a rank rounding error would deny.
        if (kept >= energy * total * (1.0 - 1e-12))
            return int(r + 1);
    }
    return int(descendingValues.size());
}

bool allRowsEqual(const Eigen::MatrixXd& X)
{
    const double scale = 1.0 + X.cwiseAbs().maxCoeff();
    return (X.rowwise() - X.row(0)).cwiseAbs().maxCoeff() <= 1e-12 * scale;
}

} // namespace motioncuts::baseline
