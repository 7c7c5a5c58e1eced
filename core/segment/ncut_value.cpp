// SPDX-License-Identifier: MIT
#include "core/segment/ncut_value.h"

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
    const int n = W.size();
    checkCuts(n, cuts);
    // Row i of segment [s, e): its upper entries up to column e - 1 are within the segment,
    // the rest cross to later segments. Two plain partial sums per row, no label lookups;
    // four accumulators so that the sums are not one latency-bound chain.
    auto sum = [](const float* v, int count) {
        double a0 = 0.0, a1 = 0.0, a2 = 0.0, a3 = 0.0;
        int o = 0;
        for (; o + 4 <= count; o += 4) {
            a0 += v[o];
            a1 += v[o + 1];
            a2 += v[o + 2];
            a3 += v[o + 3];
        }
        for (; o < count; ++o)
            a0 += v[o];
        return (a0 + a1) + (a2 + a3);
    };
    const int b = W.bandwidth();
    std::vector<double> volume(cuts.size() + 1, 0.0), within(cuts.size() + 1, 0.0);
    std::size_t segment = 0;
    for (int i = 0; i < n; ++i) {
        while (segment < cuts.size() && i >= cuts[segment])
            ++segment;
        const int end = segment < cuts.size() ? cuts[segment] : n;
        const float* row = W.upperRow(i);
        const int last = std::min(b, n - 1 - i);
        const int inside = std::min(last, end - 1 - i); // entries 1..inside stay in the segment
        const double in = sum(row + 1, inside);
        const double out = sum(row + 1 + inside, last - inside);
        within[segment] += row[0] + 2.0 * in;
        volume[segment] += row[0] + 2.0 * in + out;
        // The crossing entries (i, j >= end) add to the volumes of the later segments.
        std::size_t later = segment + 1;
        int o = inside + 1;
        while (o <= last) {
            const int segEnd = later < cuts.size() ? cuts[later] : n;
            const int upTo = std::min(last, segEnd - 1 - i);
            volume[later] += sum(row + o, upTo - o + 1);
            o = upTo + 1;
            ++later;
        }
    }
    double ncut = 0.0;
    for (std::size_t k = 0; k < volume.size(); ++k)
        if (volume[k] > 0.0)
            ncut += (volume[k] - within[k]) / volume[k];
    return ncut;
}

} // namespace motioncuts
