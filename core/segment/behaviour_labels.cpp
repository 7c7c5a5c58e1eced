// SPDX-License-Identifier: MIT
#include "core/segment/behaviour_labels.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace motioncuts {

std::vector<int> behaviourLabels(const Eigen::MatrixXd& X, const std::vector<int>& cuts, const BehaviourLabelParams& params)
{
    const int n = int(X.rows());
    const int segments = int(cuts.size()) + 1;
    for (size_t c = 0; c < cuts.size(); ++c)
        if (cuts[c] <= (c ? cuts[c - 1] : 0) || cuts[c] >= n)
            throw std::invalid_argument("behaviourLabels: cut " + std::to_string(cuts[c]) + " is not inside " + std::to_string(n)
                                        + " frames after the previous cut");
    if (params.behaviours < 0 || params.framesPerSegment < 1 || !(params.mergeThreshold >= 0.0))
        throw std::invalid_argument("behaviourLabels: behaviours >= 0, framesPerSegment >= 1 and mergeThreshold >= 0");
    if (segments == 1)
        return {0};
    std::vector<SegmentRows> rows;
    for (int s = 0; s < segments; ++s)
        rows.push_back({&X, s ? cuts[size_t(s - 1)] : 0, s < segments - 1 ? cuts[size_t(s)] : n});
    return groupSegments(rows, params);
}

std::vector<int> groupSegments(const std::vector<SegmentRows>& segmentRows, const BehaviourLabelParams& params)
{
    if (params.behaviours < 0 || params.framesPerSegment < 1 || !(params.mergeThreshold >= 0.0))
        throw std::invalid_argument("groupSegments: behaviours >= 0, framesPerSegment >= 1 and mergeThreshold >= 0");
    const int segments = int(segmentRows.size());
    if (segments == 0)
        return {};
    for (const SegmentRows& r : segmentRows)
        if (!r.features || r.firstRow < 0 || r.endRow <= r.firstRow || r.endRow > r.features->rows()
            || r.features->cols() != segmentRows[0].features->cols())
            throw std::invalid_argument("groupSegments: every segment needs rows inside its feature matrix, and the "
                                        "matrices the same columns");
    if (segments == 1)
        return {0};

    // Evenly spaced sample rows of every segment.
    std::vector<std::vector<int>> rows(static_cast<size_t>(segments));
    for (int s = 0; s < segments; ++s) {
        const int first = segmentRows[size_t(s)].firstRow, end = segmentRows[size_t(s)].endRow;
        const int count = std::min(end - first, params.framesPerSegment);
        for (int i = 0; i < count; ++i)
            rows[size_t(s)].push_back(first + int((long long)(end - first) * i / count));
    }
    int m = 0;
    for (const auto& r : rows)
        m += int(r.size());
    Eigen::MatrixXd S(m, segmentRows[0].features->cols());
    for (int s = 0, i = 0; s < segments; ++s)
        for (int row : rows[size_t(s)])
            S.row(i++) = segmentRows[size_t(s)].features->row(row);
    // Squared distances between the samples, i > j only (the kernel is symmetric and exp(0)
    // = 1 on the diagonal), packed column by column; the Gram products come a panel of
    // columns at a time so that no m x m matrix is allocated.
    const Eigen::VectorXd norms = S.rowwise().squaredNorm();
    std::vector<double> pairs;
    pairs.reserve(size_t(m) * size_t(m - 1) / 2);
    constexpr int kPanel = 64;
    Eigen::MatrixXd panel;
    for (int j0 = 0; j0 < m; j0 += kPanel) {
        const int width = std::min(kPanel, m - j0);
        panel.noalias() = S.bottomRows(m - j0) * S.middleRows(j0, width).transpose();
        for (int c = 0; c < width; ++c) {
            const int j = j0 + c;
            for (int i = j + 1; i < m; ++i)
                pairs.push_back(std::max(0.0, norms[i] + norms[j] - 2.0 * panel(i - j0, c)));
        }
    }
    std::vector<double> selection = pairs;
    std::nth_element(selection.begin(), selection.begin() + std::ptrdiff_t(selection.size() / 2), selection.end());
    const double h2 = std::max(selection[selection.size() / 2], 1e-12);
    Eigen::Map<Eigen::ArrayXd> kernel(pairs.data(), Eigen::Index(pairs.size()));
    kernel = (kernel * (-1.0 / (2.0 * h2))).exp();

    // Mean kernel value between the samples of two segments; MMD^2 = kss + ktt - 2 kst.
    std::vector<int> start(size_t(segments) + 1, 0), segmentOf(static_cast<size_t>(m));
    for (int s = 0; s < segments; ++s) {
        start[size_t(s) + 1] = start[size_t(s)] + int(rows[size_t(s)].size());
        std::fill(segmentOf.begin() + start[size_t(s)], segmentOf.begin() + start[size_t(s) + 1], s);
    }
    // Column j of the packed triangle holds rows j+1..m-1: each segment's rows are one run.
    Eigen::MatrixXd sumK = Eigen::MatrixXd::Zero(segments, segments); // lower triangle: a >= b
    Eigen::Index offset = 0; // of column j in `kernel` (m^2 / 2 may pass INT_MAX in a library)
    for (int j = 0; j < m; offset += m - 1 - j, ++j) {
        const int b = segmentOf[size_t(j)];
        for (int a = b; a < segments; ++a) {
            const int first = std::max(start[size_t(a)], j + 1), end = start[size_t(a) + 1];
            if (end > first)
                sumK(a, b) += kernel.segment(offset + first - (j + 1), end - first).sum();
        }
    }
    Eigen::MatrixXd meanK(segments, segments);
    for (int a = 0; a < segments; ++a) {
        const double na = start[size_t(a) + 1] - start[size_t(a)];
        meanK(a, a) = (2.0 * sumK(a, a) + na) / (na * na);
        for (int b = 0; b < a; ++b) {
            const double nb = start[size_t(b) + 1] - start[size_t(b)];
            meanK(a, b) = meanK(b, a) = sumK(a, b) / (na * nb);
        }
    }
    Eigen::MatrixXd distance(segments, segments);
    for (int a = 0; a < segments; ++a)
        for (int b = 0; b < segments; ++b)
            distance(a, b) = std::max(0.0, meanK(a, a) + meanK(b, b) - 2.0 * meanK(a, b));

    // Average linkage (UPGMA) over groups of segments.
    std::vector<std::vector<int>> groups(static_cast<size_t>(segments));
    for (int s = 0; s < segments; ++s)
        groups[size_t(s)] = {s};
    auto linkage = [&](const std::vector<int>& a, const std::vector<int>& b) {
        double sum = 0.0;
        for (int i : a)
            for (int j : b)
                sum += distance(i, j);
        return sum / double(a.size() * b.size());
    };
    while (groups.size() > 1) {
        if (params.behaviours > 0 && int(groups.size()) <= params.behaviours)
            break;
        double best = std::numeric_limits<double>::infinity();
        size_t bi = 0, bj = 1;
        for (size_t i = 0; i < groups.size(); ++i)
            for (size_t j = i + 1; j < groups.size(); ++j)
                if (const double d = linkage(groups[i], groups[j]); d < best) {
                    best = d;
                    bi = i;
                    bj = j;
                }
        if (params.behaviours == 0 && best > params.mergeThreshold)
            break;
        groups[bi].insert(groups[bi].end(), groups[bj].begin(), groups[bj].end());
        groups.erase(groups.begin() + std::ptrdiff_t(bj));
    }

    std::vector<int> group(size_t(segments), 0);
    for (size_t g = 0; g < groups.size(); ++g)
        for (int s : groups[g])
            group[size_t(s)] = int(g);
    // Renumber in order of first appearance.
    std::vector<int> renumber(groups.size(), -1);
    std::vector<int> labels(static_cast<size_t>(segments));
    int next = 0;
    for (int s = 0; s < segments; ++s) {
        int& r = renumber[size_t(group[size_t(s)])];
        if (r < 0)
            r = next++;
        labels[size_t(s)] = r;
    }
    return labels;
}

} // namespace motioncuts
