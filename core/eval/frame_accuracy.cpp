// SPDX-License-Identifier: MIT
#include "core/eval/frame_accuracy.h"

#include "core/eval/optimal_assignment.h"

#include <algorithm>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

namespace motioncuts {

double frameAccuracy(const std::vector<int>& reportedCuts, const std::vector<int>& reportedLabels, const GroundTruth& truth)
{
    if (reportedLabels.size() != reportedCuts.size() + 1)
        throw std::invalid_argument("frameAccuracy: " + std::to_string(reportedLabels.size()) + " labels for "
                                    + std::to_string(reportedCuts.size() + 1) + " segments");
    for (std::size_t i = 1; i < reportedCuts.size(); ++i)
        if (reportedCuts[i] <= reportedCuts[i - 1])
            throw std::invalid_argument("frameAccuracy: cuts must be strictly increasing");
    int labelCount = 0;
    for (int l : reportedLabels) {
        if (l < 0)
            throw std::invalid_argument("frameAccuracy: negative label");
        labelCount = std::max(labelCount, l + 1);
    }
    std::map<std::string, int> classes;
    for (const GroundTruthSegment& s : truth.segments)
        classes.emplace(s.label, int(classes.size()));

    Eigen::MatrixXd overlap = Eigen::MatrixXd::Zero(labelCount, int(classes.size()));
    double total = 0.0;
    const long long lowest = std::numeric_limits<int>::min();
    for (const GroundTruthSegment& s : truth.segments) {
        if (s.lastFrame < s.firstFrame)
            continue;
        total += double(s.lastFrame - s.firstFrame + 1);
        const int c = classes.at(s.label);
        // Reported segment m covers [cut_{m-1}, cut_m - 1], segment 0 from -infinity.
        for (std::size_t m = 0; m < reportedLabels.size(); ++m) {
            const long long begin = m == 0 ? lowest : reportedCuts[m - 1];
            const long long end = m < reportedCuts.size() ? reportedCuts[m] - 1LL : std::numeric_limits<int>::max();
            const long long from = std::max<long long>(begin, s.firstFrame);
            const long long to = std::min<long long>(end, s.lastFrame);
            if (to >= from)
                overlap(reportedLabels[m], c) += double(to - from + 1);
        }
    }
    if (total <= 0.0)
        return std::numeric_limits<double>::quiet_NaN();
    const std::vector<int> assignment = maximumWeightAssignment(overlap);
    double correct = 0.0;
    for (int l = 0; l < labelCount; ++l)
        if (assignment[std::size_t(l)] >= 0)
            correct += overlap(l, assignment[std::size_t(l)]);
    return correct / total;
}

} // namespace motioncuts
