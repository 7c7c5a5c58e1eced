// SPDX-License-Identifier: MIT
#include "core/segment/contiguous_segments.h"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace motioncuts {

namespace {

struct Run {
    int begin;
    int end; // exclusive
    int label;
};

// Total weight between frames [a0, a1) and [b0, b1) (disjoint, a before b).
double connection(const BandedMatrix& W, int a0, int a1, int b0, int b1)
{
    const int band = W.bandwidth();
    double sum = 0.0;
    for (int i = std::max(a0, b0 - band); i < a1; ++i) {
        const float* row = W.upperRow(i);
        const int last = std::min(b1 - 1, i + band);
        for (int j = b0; j <= last; ++j)
            sum += row[j - i];
    }
    return sum;
}

} // namespace

ContiguousSegments ContiguousSegments::fromFrameLabels(const BandedMatrix& W, const std::vector<int>& frameLabels,
                                                       int minSegmentFrames)
{
    const int n = W.size();
    if (int(frameLabels.size()) != n)
        throw std::invalid_argument("ContiguousSegments: one label per frame required");
    if (minSegmentFrames < 1)
        throw std::invalid_argument("ContiguousSegments: minSegmentFrames must be >= 1");
    ContiguousSegments out;
    if (n == 0) {
        out.labels = {0};
        return out;
    }
    std::vector<Run> runs;
    for (int f = 0; f < n; ++f) {
        if (runs.empty() || runs.back().label != frameLabels[std::size_t(f)])
            runs.push_back({f, f + 1, frameLabels[std::size_t(f)]});
        else
            runs.back().end = f + 1;
    }

    while (runs.size() > 1) {
        std::size_t shortest = runs.size();
        for (std::size_t r = 0; r < runs.size(); ++r) {
            const int length = runs[r].end - runs[r].begin;
            if (length < minSegmentFrames
                && (shortest == runs.size() || length < runs[shortest].end - runs[shortest].begin))
                shortest = r;
        }
        if (shortest == runs.size())
            break;
        const Run& run = runs[shortest];
        const double left = shortest > 0
            ? connection(W, runs[shortest - 1].begin, runs[shortest - 1].end, run.begin, run.end) : -1.0;
        const double right = shortest + 1 < runs.size()
            ? connection(W, run.begin, run.end, runs[shortest + 1].begin, runs[shortest + 1].end) : -1.0;
        const std::size_t into = left >= right ? shortest - 1 : shortest + 1;
        runs[shortest].label = runs[into].label;
        // Re-join every neighbouring pair that now shares a label.
        std::vector<Run> joined;
        joined.reserve(runs.size());
        for (const Run& r : runs) {
            if (!joined.empty() && joined.back().label == r.label)
                joined.back().end = r.end;
            else
                joined.push_back(r);
        }
        runs.swap(joined);
    }

    std::map<int, int> renumber;
    for (const Run& r : runs) {
        const auto it = renumber.emplace(r.label, int(renumber.size())).first;
        out.labels.push_back(it->second);
        if (r.begin > 0)
            out.cuts.push_back(r.begin);
    }
    return out;
}

} // namespace motioncuts
