// SPDX-License-Identifier: MIT
#include "core/eval/optimal_assignment.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace motioncuts {

std::vector<int> maximumWeightAssignment(const Eigen::MatrixXd& weights)
{
    if (!weights.allFinite())
        throw std::invalid_argument("maximumWeightAssignment: weights must be finite");
    const int rows = int(weights.rows());
    const int cols = int(weights.cols());
    std::vector<int> result(std::size_t(rows), -1);
    if (rows == 0 || cols == 0)
        return result;
    // Square cost matrix (padding has weight 0), minimising maxWeight - weight.
    const int n = std::max(rows, cols);
    const double top = std::max(0.0, weights.maxCoeff());
    auto cost = [&](int i, int j) { return top - (i < rows && j < cols ? weights(i, j) : 0.0); };

    // Potentials formulation (e-maxx), 1-based with a virtual column 0.
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> u(std::size_t(n) + 1, 0.0), v(std::size_t(n) + 1, 0.0);
    std::vector<int> p(std::size_t(n) + 1, 0), way(std::size_t(n) + 1, 0);
    for (int i = 1; i <= n; ++i) {
        p[0] = i;
        int j0 = 0;
        std::vector<double> minv(std::size_t(n) + 1, inf);
        std::vector<char> used(std::size_t(n) + 1, 0);
        do {
            used[std::size_t(j0)] = 1;
            const int i0 = p[std::size_t(j0)];
            double delta = inf;
            int j1 = 0;
            for (int j = 1; j <= n; ++j) {
                if (used[std::size_t(j)])
                    continue;
                const double cur = cost(i0 - 1, j - 1) - u[std::size_t(i0)] - v[std::size_t(j)];
                if (cur < minv[std::size_t(j)]) {
                    minv[std::size_t(j)] = cur;
                    way[std::size_t(j)] = j0;
                }
                if (minv[std::size_t(j)] < delta) {
                    delta = minv[std::size_t(j)];
                    j1 = j;
                }
            }
            for (int j = 0; j <= n; ++j) {
                if (used[std::size_t(j)]) {
                    u[std::size_t(p[std::size_t(j)])] += delta;
                    v[std::size_t(j)] -= delta;
                } else {
                    minv[std::size_t(j)] -= delta;
                }
            }
            j0 = j1;
        } while (p[std::size_t(j0)] != 0);
        do {
            const int j1 = way[std::size_t(j0)];
            p[std::size_t(j0)] = p[std::size_t(j1)];
            j0 = j1;
        } while (j0);
    }
    for (int j = 1; j <= n; ++j) {
        const int i = p[std::size_t(j)] - 1;
        if (i < rows && j - 1 < cols && weights(i, j - 1) > 0.0)
            result[std::size_t(i)] = j - 1;
    }
    return result;
}

} // namespace motioncuts
