// SPDX-License-Identifier: MIT
#include "core/segment/ncut_value.h"

#include "core/segment/contiguous_ncut_sum.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace motioncuts {

namespace {

void checkCuts(int n, const std::vector<int>& cuts)
{
    int previous = 0;
    for (int c : cuts) {
        if (c <= previous || c >= n)
            throw std::invalid_argument("cuts must be strictly increasing and inside (0, " + std::to_string(n)
                                        + "), got " + std::to_string(c));
        previous = c;
    }
}

} // namespace

double ncutValue(const BandedMatrix& W, const std::vector<int>& labels)
{
    const int n = W.size();
    if (int(labels.size()) != n)
        throw std::invalid_argument("ncutValue: " + std::to_string(labels.size()) + " labels for "
                                    + std::to_string(n) + " frames");
    int classes = 0;
    for (int l : labels) {
        if (l < 0)
            throw std::invalid_argument("ncutValue: negative label");
        classes = std::max(classes, l + 1);
    }
    std::vector<double> volume(std::size_t(classes), 0.0);
    std::vector<double> within(std::size_t(classes), 0.0);
    const int b = W.bandwidth();
    for (int i = 0; i < n; ++i) {
        const float* row = W.upperRow(i);
        const int li = labels[std::size_t(i)];
        const int last = std::min(b, n - 1 - i);
        volume[std::size_t(li)] += row[0];
        within[std::size_t(li)] += row[0];
        for (int o = 1; o <= last; ++o) {
            const int lj = labels[std::size_t(i + o)];
            const double v = row[o];
            volume[std::size_t(li)] += v;
            volume[std::size_t(lj)] += v;
            if (li == lj)
                within[std::size_t(li)] += 2.0 * v;
        }
    }
    double ncut = 0.0;
    for (int k = 0; k < classes; ++k)
        if (volume[std::size_t(k)] > 0.0)
            ncut += (volume[std::size_t(k)] - within[std::size_t(k)]) / volume[std::size_t(k)];
    return ncut;
}

std::vector<int> frameLabelsFromCuts(int frameCount, const std::vector<int>& cuts,
                                     const std::vector<int>& segmentLabels)
{
    checkCuts(frameCount, cuts);
    if (segmentLabels.size() != cuts.size() + 1)
        throw std::invalid_argument("frameLabelsFromCuts: need cuts.size() + 1 segment labels");
    std::vector<int> labels(static_cast<std::size_t>(frameCount));
    std::size_t segment = 0;
    for (int f = 0; f < frameCount; ++f) {
        while (segment < cuts.size() && f >= cuts[segment])
            ++segment;
        labels[std::size_t(f)] = segmentLabels[segment];
    }
    return labels;
}

double contiguousNcutValue(const BandedMatrix& W, const std::vector<int>& cuts)
{
    checkCuts(W.size(), cuts);
    return detail::contiguousNcutSum(
        W.size(), W.bandwidth(), cuts, [&W](int i) { return W.upperRow(i); },
        [](int) { return std::pair{0.0, 0.0}; }); // every row is given
}

} // namespace motioncuts
