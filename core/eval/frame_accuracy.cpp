// SPDX-License-Identifier: MIT
#include "core/eval/frame_accuracy.h"

#include "core/eval/label_contingency.h"
#include "core/eval/optimal_assignment.h"

#include <limits>

namespace motioncuts {

double frameAccuracy(const std::vector<int>& reportedCuts, const std::vector<int>& reportedLabels, const GroundTruth& truth)
{
    const Eigen::MatrixXd overlap = labelContingency(reportedCuts, reportedLabels, truth);
    const double total = overlap.sum();
    if (total <= 0.0)
        return std::numeric_limits<double>::quiet_NaN();
    const std::vector<int> assignment = maximumWeightAssignment(overlap);
    double correct = 0.0;
    for (int l = 0; l < int(overlap.rows()); ++l)
        if (assignment[std::size_t(l)] >= 0)
            correct += overlap(l, assignment[std::size_t(l)]);
    return correct / total;
}

double adjustedRandIndex(const std::vector<int>& reportedCuts, const std::vector<int>& reportedLabels,
                         const GroundTruth& truth)
{
    return adjustedRandIndex(labelContingency(reportedCuts, reportedLabels, truth));
}

double adjustedRandIndex(const Eigen::MatrixXd& n)
{
    // Hubert & Arabie (1985) over frame pairs, from the contingency table.
    const double total = n.sum();
    if (total <= 0.0)
        return std::numeric_limits<double>::quiet_NaN();
    auto pairs = [](double x) { return x * (x - 1.0) / 2.0; };
    double index = 0.0, rows = 0.0, cols = 0.0;
    for (int i = 0; i < int(n.rows()); ++i)
        for (int j = 0; j < int(n.cols()); ++j)
            index += pairs(n(i, j));
    for (int i = 0; i < int(n.rows()); ++i)
        rows += pairs(n.row(i).sum());
    for (int j = 0; j < int(n.cols()); ++j)
        cols += pairs(n.col(j).sum());
    const double expected = rows * cols / pairs(total);
    const double maximum = 0.5 * (rows + cols);
    // Both partitions trivial (one class each, or every frame alone): they agree fully.
    if (maximum == expected)
        return 1.0;
    return (index - expected) / (maximum - expected);
}

} // namespace motioncuts
