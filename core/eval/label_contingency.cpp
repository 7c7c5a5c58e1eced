// SPDX-License-Identifier: MIT
#include "core/eval/label_contingency.h"

#include <algorithm>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

namespace motioncuts {

Eigen::MatrixXd labelContingency(const std::vector<int>& reportedCuts, const std::vector<int>& reportedLabels,
                                 const GroundTruth& truth)
{
    if (reportedLabels.size() != reportedCuts.size() + 1)
        throw std::invalid_argument("labels: " + std::to_string(reportedLabels.size()) + " labels for "
                                    + std::to_string(reportedCuts.size() + 1) + " segments");
    for (std::size_t i = 1; i < reportedCuts.size(); ++i)
        if (reportedCuts[i] <= reportedCuts[i - 1])
            throw std::invalid_argument("labels: cuts must be strictly increasing");
    int labelCount = 0;
    for (int l : reportedLabels) {
        if (l < 0)
            throw std::invalid_argument("labels: negative label");
        labelCount = std::max(labelCount, l + 1);
    }
    std::map<std::string, int> classes;
    for (const GroundTruthSegment& s : truth.segments)
        classes.emplace(s.label, int(classes.size()));

    Eigen::MatrixXd overlap = Eigen::MatrixXd::Zero(labelCount, int(classes.size()));
    const long long lowest = std::numeric_limits<int>::min();
    for (const GroundTruthSegment& s : truth.segments) {
        if (s.lastFrame < s.firstFrame)
            continue;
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
    return overlap;
}

} // namespace motioncuts
