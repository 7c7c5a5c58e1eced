// SPDX-License-Identifier: MIT
#pragma once

// Seeded test graphs and an independent dense Ncut, shared by the Ncut solver tests.

#include "core/graph/banded_matrix.h"

#include <algorithm>
#include <functional>
#include <random>
#include <vector>

namespace motioncuts::test {

/// Random symmetric banded W: diagonal in [0.5, 1], off-diagonal in [0, 1) times a decay.
inline BandedMatrix randomBandedGraph(int n, int band, unsigned seed, double decay = 0.0)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    BandedMatrix w(n, band);
    for (int i = 0; i < n; ++i) {
        float* row = w.upperRow(i);
        row[0] = float(0.5 + 0.5 * u(rng));
        for (int o = 1; o <= std::min(w.bandwidth(), n - 1 - i); ++o)
            row[o] = float(u(rng) * std::exp(-decay * o));
    }
    return w;
}

/// Planted blocks: `blockOf[i]` gives frame i's block; weight `within` inside a block,
/// `across` between blocks, plus uniform noise in [0, noise), inside the band.
inline BandedMatrix blockGraph(const std::vector<int>& blockOf, int band, double within, double across,
                               double noise, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int n = int(blockOf.size());
    BandedMatrix w(n, band);
    for (int i = 0; i < n; ++i) {
        float* row = w.upperRow(i);
        for (int o = 0; o <= std::min(w.bandwidth(), n - 1 - i); ++o)
            row[o] = float((blockOf[std::size_t(i)] == blockOf[std::size_t(i + o)] ? within : across) + noise * u(rng));
    }
    return w;
}

/// Frame -> block for contiguous blocks of the given lengths.
inline std::vector<int> contiguousBlocks(const std::vector<int>& lengths)
{
    std::vector<int> blockOf;
    for (std::size_t b = 0; b < lengths.size(); ++b)
        blockOf.insert(blockOf.end(), std::size_t(lengths[b]), int(b));
    return blockOf;
}

/// Ncut from the definition, over all pairs (i, j) of the dense matrix.
inline double denseNcut(const BandedMatrix& w, const std::vector<int>& labels)
{
    const int n = w.size();
    const int classes = labels.empty() ? 0 : *std::max_element(labels.begin(), labels.end()) + 1;
    double total = 0.0;
    for (int k = 0; k < classes; ++k) {
        double cut = 0.0, assoc = 0.0;
        for (int i = 0; i < n; ++i) {
            if (labels[std::size_t(i)] != k)
                continue;
            for (int j = 0; j < n; ++j) {
                assoc += w(i, j);
                if (labels[std::size_t(j)] != k)
                    cut += w(i, j);
            }
        }
        if (assoc > 0.0)
            total += cut / assoc;
    }
    return total;
}

/// Every contiguous partition of n frames into k runs of length in [minLen, maxLen]
/// (maxLen 0 = unlimited), as cut lists.
inline void forEachContiguousPartition(int n, int k, int minLen, int maxLen,
                                       const std::function<void(const std::vector<int>&)>& visit)
{
    std::vector<int> cuts;
    std::function<void(int, int)> recurse = [&](int start, int remaining) {
        if (remaining == 1) {
            const int len = n - start;
            if (len >= minLen && (maxLen == 0 || len <= maxLen))
                visit(cuts);
            return;
        }
        for (int end = start + minLen; end <= n - minLen * (remaining - 1); ++end) {
            if (maxLen != 0 && end - start > maxLen)
                break;
            cuts.push_back(end);
            recurse(end, remaining - 1);
            cuts.pop_back();
        }
    };
    recurse(0, k);
}

inline std::vector<int> labelsOfCuts(int n, const std::vector<int>& cuts)
{
    std::vector<int> labels(static_cast<std::size_t>(n), 0);
    for (std::size_t c = 0; c < cuts.size(); ++c)
        for (int f = cuts[c]; f < n; ++f)
            labels[std::size_t(f)] = int(c) + 1;
    return labels;
}

} // namespace motioncuts::test
