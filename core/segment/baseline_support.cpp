// SPDX-License-Identifier: MIT
#include "core/segment/baseline_support.h"

#include <algorithm>
#include <cmath>

namespace motioncuts::baseline {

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
