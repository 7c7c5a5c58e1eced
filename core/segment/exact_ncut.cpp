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

using Objective = ExactNcutParams::Objective;

/// The stationary null graph of Objective::NullNormalizedCut, W0(i, j) = m(|i - j|), as the
/// 1-D tables its cuts need: cut0([s, e)) = D0[e] - D0[s] - assoc0[e - s], which for
/// e - s >= bandwidth equals cross0[s] + cross0[e].
struct NullTables {
    std::vector<double> D0, cross0, assoc0;
};

NullTables nullTables(const BandedMatrix& W)
{
    const int n = W.size();
    const int b = std::min(W.bandwidth(), std::max(n - 1, 0));
    // m(d): mean of the d-th diagonal; S1(t) = sum_{d=1..t} m(d), S2(t) = sum_{d=1..t} d m(d).
    std::vector<double> m(std::size_t(b) + 1, 0.0), S1(std::size_t(b) + 1, 0.0), S2(std::size_t(b) + 1, 0.0);
    for (int i = 0; i < n; ++i) {
        const float* row = W.upperRow(i);
        const int last = std::min(b, n - 1 - i);
        for (int o = 0; o <= last; ++o)
            m[std::size_t(o)] += row[o];
    }
    for (int d = 0; d <= b; ++d)
        m[std::size_t(d)] /= double(n - d);
    for (int d = 1; d <= b; ++d) {
        S1[std::size_t(d)] = S1[std::size_t(d - 1)] + m[std::size_t(d)];
        S2[std::size_t(d)] = S2[std::size_t(d - 1)] + double(d) * m[std::size_t(d)];
    }
    NullTables t;
    t.D0.assign(std::size_t(n) + 1, 0.0);
    t.cross0.assign(std::size_t(n) + 1, 0.0);
    t.assoc0.assign(std::size_t(n) + 1, 0.0);
    for (int i = 0; i < n; ++i) {
        const double right = S1[std::size_t(std::min(b, n - 1 - i))];
        const double left = S1[std::size_t(std::min(b, i))];
        t.D0[std::size_t(i) + 1] = t.D0[std::size_t(i)] + m[0] + right + left;
        t.cross0[std::size_t(i) + 1] = std::max(0.0, t.cross0[std::size_t(i)] + right - left);
    }
    t.cross0[std::size_t(n)] = 0.0;
    for (int L = 1; L <= n; ++L) {
        const std::size_t top = std::size_t(std::min(L - 1, b));
        t.assoc0[std::size_t(L)] = double(L) * m[0] + 2.0 * (double(L) * S1[top] - S2[top]);
    }
    return t;
}

template <Objective Obj>
ExactNcutSolution solveWith(const BandedMatrix& W, int K, const ExactNcutParams& params, const ProgressCallback& progress)
{
    const int n = W.size();
    const int b = W.bandwidth();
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
    // NullNormalizedCut: the null graph's tables, and per block the largest cross0 (the
    // pruning bound needs an upper bound on the denominator cut0 = cross0(s) + cross0(e)).
    NullTables null;
    std::vector<double> cross0BlockMax, excessBlockMin;
    if constexpr (Obj == Objective::NullNormalizedCut || Obj == Objective::ExcessCut) {
        null = nullTables(W);
        excessBlockMin.assign(blocks, kInf);
        for (int s = 0; s <= n; ++s)
            excessBlockMin[std::size_t(s / kBlock)] = std::min(excessBlockMin[std::size_t(s / kBlock)],
                                                               cross[std::size_t(s)] - null.cross0[std::size_t(s)]);
        cross0BlockMax.assign(blocks, 0.0);
        for (int s = 0; s <= n; ++s)
            cross0BlockMax[std::size_t(s / kBlock)] = std::max(cross0BlockMax[std::size_t(s / kBlock)], null.cross0[std::size_t(s)]);
    }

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
        const double diagE = diagPrefix[std::size_t(e)];
        for (int s = shortLo; s <= sMax; ++s) {
            const double vol = De - D[std::size_t(s)];
            const double diag = diagE - diagPrefix[std::size_t(s)];
            const double within = 2.0 * X[std::size_t(s)] + diag;
            double c;
            if constexpr (Obj == Objective::NormalizedCut) {
                c = vol > 0.0 ? std::max(0.0, vol - within) / vol : 0.0;
            } else if constexpr (Obj == Objective::NullNormalizedCut) {
                const double cut0 = null.D0[std::size_t(e)] - null.D0[std::size_t(s)] - null.assoc0[std::size_t(e - s)];
                c = cut0 > 0.0 ? std::max(0.0, vol - within) / cut0 : 0.0;
            } else if constexpr (Obj == Objective::ExcessCut) {
                c = (vol - within) - (null.D0[std::size_t(e)] - null.D0[std::size_t(s)] - null.assoc0[std::size_t(e - s)]);
            } else {
                c = diag - within / double(e - s);
            }
            shortCost[std::size_t(s - shortLo)] = c;
        }
        const int longHi = std::min(sMax, e - b);
        // A long run [s, e) (e - s >= bandwidth): cut = cross(s) + cross(e) exactly.
        const double cross0E = Obj == Objective::NullNormalizedCut || Obj == Objective::ExcessCut ? null.cross0[std::size_t(e)] : 0.0;
        auto longCost = [&](int s) {
            const double cut = cross[std::size_t(s)] + crossE;
            if constexpr (Obj == Objective::NormalizedCut)
                return cut / std::max(De - D[std::size_t(s)], kTinyVolume);
            else if constexpr (Obj == Objective::NullNormalizedCut)
                return cut / std::max(null.cross0[std::size_t(s)] + cross0E, kTinyVolume);
            else if constexpr (Obj == Objective::ExcessCut)
                return (cross[std::size_t(s)] - null.cross0[std::size_t(s)]) + (crossE - cross0E);
            else
                return (diagE - diagPrefix[std::size_t(s)]) - (De - D[std::size_t(s)] - cut) / double(e - s);
        };
        auto cost = [&](int s) {
            if (s >= shortLo)
                return shortCost[std::size_t(s - shortLo)];
            return longCost(s);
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
                    // Lower bound over the block: F >= block min, cross(s) >= block min and the
                    // denominator <= its block maximum (Ncut: vol(s, e) <= vol(bs, e); null cut:
                    // cross0(s) <= block max). Kernel k-means has no such bound: scan every block.
                    if constexpr (Obj == Objective::ExcessCut) {
                        // cost = (cross - cross0)(s) + const: bounded by the block minimum.
                        if (!(prevBlockMin[block] + excessBlockMin[std::size_t(block)] + (crossE - cross0E) < best))
                            continue;
                    } else if constexpr (Obj != Objective::KernelKMeans) {
                        const double denominator = Obj == Objective::NormalizedCut
                            ? De - D[std::size_t(bs)]
                            : cross0BlockMax[std::size_t(block)] + cross0E;
                        const double bound = prevBlockMin[block]
                            + (crossBlockMin[std::size_t(block)] + crossE) / std::max(denominator, kTinyVolume);
                        if (!(bound < best))
                            continue;
                    }
                    double blockBest = kInf;
                    for (int s = bs; s <= be; ++s)
                        blockBest = std::min(blockBest, prev[s] + longCost(s));
                    if (blockBest < best) {
                        for (int s = bs; s <= be; ++s)
                            if (prev[s] + longCost(s) == blockBest) {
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

} // namespace

Segmentation ExactNcut::segment(const BandedMatrix& W, int k, const ExactNcutParams& params,
                                const ProgressCallback& progress)
{
    return solve(W, k, params, progress).segmentation;
}

ExactNcutSolution ExactNcut::solve(const BandedMatrix& W, int k, const ExactNcutParams& params,
                                   const ProgressCallback& progress)
{
    validate(W.size(), k, params);
    switch (params.objective) {
    case Objective::NormalizedCut:
        return solveWith<Objective::NormalizedCut>(W, k, params, progress);
    case Objective::NullNormalizedCut:
        return solveWith<Objective::NullNormalizedCut>(W, k, params, progress);
    case Objective::ExcessCut:
        return solveWith<Objective::ExcessCut>(W, k, params, progress);
    case Objective::KernelKMeans:
        return solveWith<Objective::KernelKMeans>(W, k, params, progress);
    }
    throw std::invalid_argument("ExactNcut: unknown objective");
}

} // namespace motioncuts
