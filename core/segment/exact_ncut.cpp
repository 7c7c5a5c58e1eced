// SPDX-License-Identifier: MIT
#include "core/segment/exact_ncut.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace motioncuts {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kBlock = 64;
// Guards 0 / 0 for runs of isolated zero-degree frames (cut and volume both 0 -> cost 0).
constexpr double kTinyVolume = 1e-300;

void validate(int n, int k, const ExactNcutParams& p)
{
    if (k < 1)
        throw std::invalid_argument("ExactNcut: K must be >= 1, got " + std::to_string(k));
    if (p.minSegmentFrames < 1)
        throw std::invalid_argument("ExactNcut: minSegmentFrames must be >= 1, got " + std::to_string(p.minSegmentFrames));
    if (p.maxSegmentFrames < 0 || (p.maxSegmentFrames > 0 && p.maxSegmentFrames < p.minSegmentFrames))
        throw std::invalid_argument("ExactNcut: maxSegmentFrames must be 0 (unlimited) or >= minSegmentFrames");
    if (std::int64_t(k) * p.minSegmentFrames > n)
        throw std::invalid_argument("ExactNcut: K = " + std::to_string(k) + " segments of at least "
                                    + std::to_string(p.minSegmentFrames) + " frames do not fit in N = "
                                    + std::to_string(n) + " frames (K must be <= N / minSegmentFrames)");
    if (p.maxSegmentFrames > 0 && std::int64_t(k) * p.maxSegmentFrames < n)
        throw std::invalid_argument("ExactNcut: K = " + std::to_string(k) + " segments of at most "
                                    + std::to_string(p.maxSegmentFrames) + " frames cannot cover N = "
                                    + std::to_string(n) + " frames");
}

} // namespace

Segmentation ExactNcut::segment(const BandedMatrix& W, int k, const ExactNcutParams& params,
                                const ProgressCallback& progress)
{
    return solve(W, k, params, progress).segmentation;
}

ExactNcutSolution ExactNcut::solve(const BandedMatrix& W, int K, const ExactNcutParams& params,
                                   const ProgressCallback& progress)
{
    const int n = W.size();
    const int b = W.bandwidth();
    validate(n, K, params);
    const int minSeg = params.minSegmentFrames;
    const int maxSeg = params.maxSegmentFrames;

    ExactNcutSolution solution;
    auto cancelled = [&] {
        ExactNcutSolution c;
        c.segmentation.labels.clear();
        c.segmentation.status = SegmentationStatus::Cancelled;
        return c;
    };
    if (!reportProgress(progress, 0.0))
        return cancelled();

    // 1-D tables: prefix degrees D, prefix diagonal, boundary crossing weight cross(c).
    std::vector<double> D(std::size_t(n) + 1, 0.0), diagPrefix(std::size_t(n) + 1, 0.0), cross(std::size_t(n) + 1, 0.0);
    {
        std::vector<double> right(std::size_t(n), 0.0), left(std::size_t(n), 0.0);
        for (int i = 0; i < n; ++i) {
            const float* row = W.upperRow(i);
            const int last = std::min(b, n - 1 - i);
            for (int o = 1; o <= last; ++o) {
                right[std::size_t(i)] += row[o];
                left[std::size_t(i + o)] += row[o];
            }
        }
        for (int i = 0; i < n; ++i) {
            const double diag = W.upperRow(i)[0];
            D[std::size_t(i) + 1] = D[std::size_t(i)] + diag + right[std::size_t(i)] + left[std::size_t(i)];
            diagPrefix[std::size_t(i) + 1] = diagPrefix[std::size_t(i)] + diag;
            cross[std::size_t(i) + 1] = std::max(0.0, cross[std::size_t(i)] + right[std::size_t(i)] - left[std::size_t(i)]);
        }
        cross[std::size_t(n)] = 0.0;
    }
    const std::size_t blocks = std::size_t(n) / kBlock + 1;
    std::vector<double> crossBlockMin(blocks, kInf);
    for (int s = 0; s <= n; ++s)
        crossBlockMin[std::size_t(s / kBlock)] = std::min(crossBlockMin[std::size_t(s / kBlock)], cross[std::size_t(s)]);

    // F[k][e]: optimal cost of k segments covering [0, e); arg = start of the last one.
    const std::size_t stride = std::size_t(n) + 1;
    std::vector<double> F((std::size_t(K) + 1) * stride, kInf);
    std::vector<int> arg((std::size_t(K) + 1) * stride, -1);
    std::vector<double> fBlockMin((std::size_t(K) + 1) * blocks, kInf);
    auto layer = [&](int k) { return F.data() + std::size_t(k) * stride; };

    // X[s] = sum of W(i, j) over s <= i < j < e, for the current e and e - s < b.
    std::vector<double> X(std::size_t(n) + 1, 0.0);
    std::vector<double> shortCost(std::size_t(std::max(b, 1)) + 1, 0.0);

    for (int e = 1; e <= n; ++e) {
        // Move the window from e - 1 to e: add column e - 1 above the diagonal.
        {
            double acc = 0.0;
            const int lowest = std::max(0, e - b + 1);
            for (int s = e - 2; s >= lowest; --s) {
                acc += W.upperRow(s)[e - 1 - s];
                X[std::size_t(s)] += acc;
            }
        }
        if ((e & 63) == 0 && !reportProgress(progress, double(e) / double(n)))
            return cancelled();

        const int sMax = e - minSeg;
        if (sMax < 0)
            continue;
        const int sMin = maxSeg > 0 ? std::max(0, e - maxSeg) : 0;
        if (sMin > sMax)
            continue;
        const double De = D[std::size_t(e)];
        const double crossE = cross[std::size_t(e)];
        const int shortLo = std::max(sMin, e - b + 1);
        for (int s = shortLo; s <= sMax; ++s) {
            const double vol = De - D[std::size_t(s)];
            const double within = 2.0 * X[std::size_t(s)] + (diagPrefix[std::size_t(e)] - diagPrefix[std::size_t(s)]);
            shortCost[std::size_t(s - shortLo)] = vol > 0.0 ? std::max(0.0, vol - within) / vol : 0.0;
        }
        const int longHi = std::min(sMax, e - b);
        auto cost = [&](int s) {
            if (s >= shortLo)
                return shortCost[std::size_t(s - shortLo)];
            return (cross[std::size_t(s)] + crossE) / std::max(De - D[std::size_t(s)], kTinyVolume);
        };

        // k = 1: a single segment [0, e).
        if (sMin == 0) {
            layer(1)[e] = cost(0);
            arg[stride + std::size_t(e)] = 0;
        }
        for (int k = 2; k <= K; ++k) {
            const int lo = std::max(sMin, (k - 1) * minSeg);
            if (lo > sMax)
                break; // larger k need even later starts
            const double* prev = layer(k - 1);
            double best = kInf;
            int bestS = -1;
            {
                // Minimum over four independent chains (the loop is latency-bound on min),
                // then the first index reaching it.
                const int from = std::max(lo, shortLo);
                const double* sc = shortCost.data();
                double m0 = kInf, m1 = kInf, m2 = kInf, m3 = kInf;
                int s = from;
                for (; s + 3 <= sMax; s += 4) {
                    const std::size_t o = std::size_t(s - shortLo);
                    m0 = std::min(m0, prev[s] + sc[o]);
                    m1 = std::min(m1, prev[s + 1] + sc[o + 1]);
                    m2 = std::min(m2, prev[s + 2] + sc[o + 2]);
                    m3 = std::min(m3, prev[s + 3] + sc[o + 3]);
                }
                for (; s <= sMax; ++s)
                    m0 = std::min(m0, prev[s] + sc[std::size_t(s - shortLo)]);
                const double m = std::min(std::min(m0, m1), std::min(m2, m3));
                if (m < best)
                    for (s = from; s <= sMax; ++s)
                        if (prev[s] + sc[std::size_t(s - shortLo)] == m) { best = m; bestS = s; break; }
            }
            if (lo <= longHi) {
                // Warm start from the previous end's choice: a good bound prunes more blocks.
                const int hint = arg[std::size_t(k) * stride + std::size_t(e - 1)];
                if (hint >= lo && hint <= longHi) {
                    const double c = prev[hint] + cost(hint);
                    if (c < best) { best = c; bestS = hint; }
                }
                const double* prevBlockMin = fBlockMin.data() + std::size_t(k - 1) * blocks;
                for (int block = longHi / kBlock; block >= lo / kBlock; --block) {
                    const int bs = std::max(block * kBlock, lo);
                    const int be = std::min(block * kBlock + kBlock - 1, longHi);
                    // Lower bound over the block: F >= block min, cross(s) >= block min and
                    // vol(s, e) <= vol(bs, e).
                    const double bound = prevBlockMin[block]
                        + (crossBlockMin[std::size_t(block)] + crossE) / std::max(De - D[std::size_t(bs)], kTinyVolume);
                    if (!(bound < best))
                        continue;
                    double blockBest = kInf;
                    for (int s = bs; s <= be; ++s)
                        blockBest = std::min(blockBest, prev[s] + (cross[std::size_t(s)] + crossE)
                                                                 / std::max(De - D[std::size_t(s)], kTinyVolume));
                    if (blockBest < best) {
                        for (int s = bs; s <= be; ++s)
                            if (prev[s] + (cross[std::size_t(s)] + crossE) / std::max(De - D[std::size_t(s)], kTinyVolume)
                                == blockBest) {
                                best = blockBest;
                                bestS = s;
                                break;
                            }
                    }
                }
            }
            layer(k)[e] = best;
            arg[std::size_t(k) * stride + std::size_t(e)] = bestS;
        }
        for (int k = 1; k <= K; ++k) {
            double& m = fBlockMin[std::size_t(k) * blocks + std::size_t(e / kBlock)];
            m = std::min(m, layer(k)[e]);
        }
    }

    solution.optimalNcutPerK.resize(std::size_t(K));
    solution.cutsPerK.resize(std::size_t(K));
    for (int k = 1; k <= K; ++k) {
        const double value = layer(k)[n];
        solution.optimalNcutPerK[std::size_t(k - 1)] = value;
        if (!std::isfinite(value))
            continue;
        std::vector<int> cuts;
        int e = n;
        for (int layerIndex = k; layerIndex >= 2; --layerIndex) {
            e = arg[std::size_t(layerIndex) * stride + std::size_t(e)];
            cuts.push_back(e);
        }
        std::reverse(cuts.begin(), cuts.end());
        solution.cutsPerK[std::size_t(k - 1)] = std::move(cuts);
    }
    Segmentation& seg = solution.segmentation;
    seg.cuts = solution.cutsPerK[std::size_t(K - 1)];
    seg.labels.resize(seg.cuts.size() + 1);
    for (std::size_t i = 0; i < seg.labels.size(); ++i)
        seg.labels[i] = int(i);
    seg.ncutValue = solution.optimalNcutPerK[std::size_t(K - 1)];
    if (!reportProgress(progress, 1.0))
        return cancelled();
    return solution;
}

} // namespace motioncuts
