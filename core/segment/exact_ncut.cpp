// SPDX-License-Identifier: MIT
#include "core/segment/exact_ncut.h"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace motioncuts {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kBlock = 64;
// Blocks per super-block: the long runs' scan first bounds 4,096 starts at once, so that on
// long clips (an hour: 1,700 blocks per end and layer) it does not visit every block.
constexpr int kSuper = 64;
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
    if (!p.cutWindows.empty()) {
        if (p.cutWindows.size() != std::size_t(k - 1))
            throw std::invalid_argument("ExactNcut: " + std::to_string(p.cutWindows.size()) + " cut windows for K = "
                                        + std::to_string(k) + " (need K - 1)");
        for (const auto& [first, last] : p.cutWindows)
            if (first < 1 || last >= n || first > last)
                throw std::invalid_argument("ExactNcut: cut window [" + std::to_string(first) + ", " + std::to_string(last)
                                            + "] is empty or outside (0, " + std::to_string(n) + ")");
    }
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

// Minimum over i < count of a[i] + b[i] (min a + b), or of a[i] (b null). Min is exact, so
// the order of the reduction does not matter: the result is the one a scalar loop gives.
// Two SSE2 accumulators, not an `omp simd` reduction: the blocks are at most 64 long, and with
// AVX-512 the wide reduction's set-up and horizontal step made the DP at 1,145 frames 2.15 ms
// instead of 1.8.
inline double minOfSum(const double* a, const double* b, int count)
{
    int i = 0;
#if defined(__SSE2__)
    __m128d m0 = _mm_set1_pd(kInf), m1 = m0;
    for (; i + 4 <= count; i += 4) {
        m0 = _mm_min_pd(m0, _mm_add_pd(_mm_loadu_pd(a + i), _mm_loadu_pd(b + i)));
        m1 = _mm_min_pd(m1, _mm_add_pd(_mm_loadu_pd(a + i + 2), _mm_loadu_pd(b + i + 2)));
    }
    m0 = _mm_min_pd(m0, m1);
    double m = std::min(_mm_cvtsd_f64(m0), _mm_cvtsd_f64(_mm_unpackhi_pd(m0, m0)));
#else
    double m = kInf;
#endif
    for (; i < count; ++i)
        m = std::min(m, a[i] + b[i]);
    return m;
}

inline double minOf(const double* a, int count)
{
    int i = 0;
#if defined(__SSE2__)
    __m128d m0 = _mm_set1_pd(kInf), m1 = m0;
    for (; i + 4 <= count; i += 4) {
        m0 = _mm_min_pd(m0, _mm_loadu_pd(a + i));
        m1 = _mm_min_pd(m1, _mm_loadu_pd(a + i + 2));
    }
    m0 = _mm_min_pd(m0, m1);
    double m = std::min(_mm_cvtsd_f64(m0), _mm_cvtsd_f64(_mm_unpackhi_pd(m0, m0)));
#else
    double m = kInf;
#endif
    for (; i < count; ++i)
        m = std::min(m, a[i]);
    return m;
}

/// Columns of W's upper band (entries above the diagonal), a tile of kTile consecutive columns
/// at a time, copied row by row: reading W column by column costs a cache line (and often a
/// TLB entry) per entry, the copy one per kTile entries.
class ColumnTiles {
public:
    static constexpr int kTile = 64;

    /// Only lags 1..maxLag of each column are kept (the window never needs more).
    ColumnTiles(const BandedMatrix& W, int maxLag)
        : m_W(W)
        , m_maxLag(std::max(maxLag, 0))
        , m_values(std::size_t(m_maxLag + kTile) * kTile, 0.0f)
    {
    }

    /// Loads the tile holding column c (tiles start at multiples of kTile).
    void load(int c)
    {
        const int first = c - c % kTile;
        if (first == m_first)
            return;
        m_first = first;
        m_rowBase = std::max(0, first - m_maxLag);
        const int last = std::min(first + kTile, m_W.size()) - 1; // last column of the tile
        for (int s = m_rowBase; s < last; ++s) {
            const float* row = m_W.upperRow(s);
            // Columns c of the tile with 1 <= c - s <= maxLag.
            const int cLo = std::max(first, s + 1);
            const int cHi = std::min(last, s + m_maxLag);
            float* out = m_values.data() + std::size_t(s - m_rowBase) * kTile;
            for (int col = cLo; col <= cHi; ++col)
                out[col - first] = row[col - s];
        }
    }
    /// Row s of the loaded tile: element t is W(s, first + t), for the loaded columns with
    /// 1 <= first + t - s <= maxLag.
    const float* row(int s) const { return m_values.data() + std::size_t(s - m_rowBase) * kTile; }
    int first() const { return m_first; }

private:
    const BandedMatrix& m_W;
    int m_maxLag;
    std::vector<float> m_values;
    int m_first = -1;
    int m_rowBase = 0;
};

/// right[i] = sum of row i above the diagonal, left[j] = sum of column j above it, each in the
/// order of the plain row-by-row loop (so the sums are bit for bit that loop's), four rows at
/// a time: four independent chains for `right` instead of one latency-bound chain.
void bandSums(const BandedMatrix& W, int b, std::vector<double>& right, std::vector<double>& left)
{
    const int n = W.size();
    int i0 = 0;
    for (; i0 + 4 <= n; i0 += 4) {
        const float* r0 = W.upperRow(i0);
        const float* r1 = W.upperRow(i0 + 1);
        const float* r2 = W.upperRow(i0 + 2);
        const float* r3 = W.upperRow(i0 + 3);
        int last[4];
        for (int r = 0; r < 4; ++r)
            last[r] = std::min(b, n - 1 - (i0 + r));
        double a0 = right[std::size_t(i0)], a1 = right[std::size_t(i0) + 1], a2 = right[std::size_t(i0) + 2],
               a3 = right[std::size_t(i0) + 3];
        const int jEnd = std::max({i0 + last[0], i0 + 1 + last[1], i0 + 2 + last[2], i0 + 3 + last[3]}); // last column reached
        auto edge = [&](int j) {
            double l = left[std::size_t(j)];
            int o = j - i0;
            if (o >= 1 && o <= last[0]) { a0 += r0[o]; l += r0[o]; }
            o = j - i0 - 1;
            if (o >= 1 && o <= last[1]) { a1 += r1[o]; l += r1[o]; }
            o = j - i0 - 2;
            if (o >= 1 && o <= last[2]) { a2 += r2[o]; l += r2[o]; }
            o = j - i0 - 3;
            if (o >= 1 && o <= last[3]) { a3 += r3[o]; l += r3[o]; }
            left[std::size_t(j)] = l;
        };
        // Interior: every row has its column j (o from 1 to its last).
        const int interiorLo = i0 + 4;
        const int interiorHi = std::min({i0 + last[0], i0 + 1 + last[1], i0 + 2 + last[2], i0 + 3 + last[3]});
        int j = i0 + 1;
        for (; j < interiorLo && j <= jEnd; ++j)
            edge(j);
        for (; j <= interiorHi; ++j) {
            const double v0 = r0[j - i0], v1 = r1[j - i0 - 1], v2 = r2[j - i0 - 2], v3 = r3[j - i0 - 3];
            a0 += v0;
            a1 += v1;
            a2 += v2;
            a3 += v3;
            left[std::size_t(j)] = (((left[std::size_t(j)] + v0) + v1) + v2) + v3;
        }
        for (; j <= jEnd; ++j)
            edge(j);
        right[std::size_t(i0)] = a0;
        right[std::size_t(i0) + 1] = a1;
        right[std::size_t(i0) + 2] = a2;
        right[std::size_t(i0) + 3] = a3;
    }
    for (int i = i0; i < n; ++i) {
        const float* row = W.upperRow(i);
        const int last = std::min(b, n - 1 - i);
        for (int o = 1; o <= last; ++o) {
            right[std::size_t(i)] += row[o];
            left[std::size_t(i + o)] += row[o];
        }
    }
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
        bandSums(W, b, right, left);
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
    const std::size_t supers = blocks / kSuper + 1;
    std::vector<double> crossSuperMin(supers, kInf);
    for (std::size_t block = 0; block < blocks; ++block)
        crossSuperMin[block / kSuper] = std::min(crossSuperMin[block / kSuper], crossBlockMin[block]);
    // NullNormalizedCut: the null graph's tables, and per block the largest cross0 (the
    // pruning bound needs an upper bound on the denominator cut0 = cross0(s) + cross0(e)).
    NullTables null;
    std::vector<double> cross0BlockMax, excessBlockMin, cross0SuperMax, excessSuperMin;
    if constexpr (Obj == Objective::NullNormalizedCut || Obj == Objective::ExcessCut) {
        null = nullTables(W);
        excessBlockMin.assign(blocks, kInf);
        for (int s = 0; s <= n; ++s)
            excessBlockMin[std::size_t(s / kBlock)] = std::min(excessBlockMin[std::size_t(s / kBlock)],
                                                               cross[std::size_t(s)] - null.cross0[std::size_t(s)]);
        cross0BlockMax.assign(blocks, 0.0);
        for (int s = 0; s <= n; ++s)
            cross0BlockMax[std::size_t(s / kBlock)] = std::max(cross0BlockMax[std::size_t(s / kBlock)], null.cross0[std::size_t(s)]);
        excessSuperMin.assign(supers, kInf);
        cross0SuperMax.assign(supers, 0.0);
        for (std::size_t block = 0; block < blocks; ++block) {
            excessSuperMin[block / kSuper] = std::min(excessSuperMin[block / kSuper], excessBlockMin[block]);
            cross0SuperMax[block / kSuper] = std::max(cross0SuperMax[block / kSuper], cross0BlockMax[block]);
        }
    }

    // F[k][e]: optimal cost of k segments covering [0, e); arg = start of the last one.
    const std::size_t stride = std::size_t(n) + 1;
    std::vector<double> F((std::size_t(K) + 1) * stride, kInf);
    std::vector<int> arg((std::size_t(K) + 1) * stride, -1);
    std::vector<double> fBlockMin((std::size_t(K) + 1) * blocks, kInf);
    std::vector<double> fSuperMin((std::size_t(K) + 1) * supers, kInf);
    auto layer = [&](int k) { return F.data() + std::size_t(k) * stride; };

    // X[s] = sum of W(i, j) over s <= i < j < e, for the current e and e - s < b. It is moved
    // kGroup ends at a time, keeping a snapshot per end: the kGroup column sums are independent
    // chains (one alone is bound by the latency of an add), and each X[s] still receives the
    // same additions in the same order as one end at a time.
    constexpr int kGroup = 4;
    static_assert(ColumnTiles::kTile % kGroup == 0, "a group's columns must share a tile");
    std::vector<double> X(std::size_t(n) + 1, 0.0);
    std::vector<double> snapshots(std::size_t(kGroup) * (std::size_t(n) + 1), 0.0);
    // Costs of the short runs [s, e), indexed by s itself (only [shortLo, sMax] is valid), and
    // their minimum per block of kBlock starts: shared by all K layers of this e.
    std::vector<double> shortCost(std::size_t(n) + 1, 0.0);
    std::vector<double> shortBlockMin(blocks, kInf);
    ColumnTiles columns(W, std::max(b - 2, 0));
    std::vector<double> longCandidates(kBlock, 0.0);
    // A block's quotient bound for its aligned first start, made when a layer first needs it
    // at the current end and kept for the other layers (quotientEnd: the end it was made for).
    std::vector<double> longQuotient(blocks, 0.0);
    std::vector<int> quotientEnd(blocks, -1);

    // With cut windows, the ends any layer may take: the windows and N.
    std::vector<char> wanted;
    if (!params.cutWindows.empty()) {
        wanted.assign(std::size_t(n) + 1, 0);
        wanted[std::size_t(n)] = 1;
        for (const auto& [first, last] : params.cutWindows)
            std::fill(wanted.begin() + first, wanted.begin() + last + 1, char(1));
    }

    for (int e0 = 1; e0 <= n; e0 += kGroup) {
        const int count = std::min(kGroup, n - e0 + 1);
        {
            // End e0 + g adds column e0 - 1 + g over s in [lowest(g), e0 + g - 2], the sum
            // accumulated from the diagonal down.
            int lowest[kGroup];
            for (int g = 0; g < kGroup; ++g)
                lowest[g] = std::max(0, e0 + g - b + 1);
            const int top = e0 + count - 1; // the last end's sMax can reach e - 1
            const int bottom = lowest[0];
            if (b >= 3)
                columns.load(e0 - 1);
            const int t0 = e0 - 1 - columns.first();
            double acc[kGroup] = {0.0, 0.0, 0.0, 0.0};
            double* snap[kGroup];
            for (int g = 0; g < kGroup; ++g)
                snap[g] = snapshots.data() + std::size_t(g) * (std::size_t(n) + 1);
            auto general = [&](int s) {
                double v = X[std::size_t(s)];
                const float* r = b >= 3 ? columns.row(s) + t0 : nullptr;
                for (int g = 0; g < count; ++g) {
                    if (s <= e0 + g - 2 && s >= lowest[g]) {
                        acc[g] += r[g];
                        v += acc[g];
                    }
                    snap[g][s] = v;
                }
                X[std::size_t(s)] = v;
            };
            // Every column of the group covers s in [lowest[kGroup - 1], e0 - 2].
            const bool full = count == kGroup && b >= 3;
            const int fastHi = full ? e0 - 2 : -1;
            const int fastLo = full ? std::max(lowest[kGroup - 1], 0) : 0;
            int s = top;
            for (; s >= bottom && s > fastHi; --s)
                general(s);
            if (full) {
                double a0 = acc[0], a1 = acc[1], a2 = acc[2], a3 = acc[3];
                double* s0 = snap[0];
                double* s1 = snap[1];
                double* s2 = snap[2];
                double* s3 = snap[3];
                for (; s >= fastLo; --s) {
                    const float* r = columns.row(s) + t0;
                    a0 += r[0];
                    a1 += r[1];
                    a2 += r[2];
                    a3 += r[3];
                    const double v0 = X[std::size_t(s)] + a0;
                    const double v1 = v0 + a1;
                    const double v2 = v1 + a2;
                    const double v3 = v2 + a3;
                    s0[s] = v0;
                    s1[s] = v1;
                    s2[s] = v2;
                    s3[s] = v3;
                    X[std::size_t(s)] = v3;
                }
                acc[0] = a0; acc[1] = a1; acc[2] = a2; acc[3] = a3;
            }
            for (; s >= bottom; --s)
                general(s);
        }
    for (int g = 0; g < count; ++g) {
        const int e = e0 + g;
        const double* x = snapshots.data() + std::size_t(g) * (std::size_t(n) + 1);
        if ((e & 63) == 0 && !reportProgress(progress, double(e) / double(n)))
            return cancelled();

        if (!wanted.empty() && !wanted[std::size_t(e)])
            continue; // no layer may end here: leave them all +inf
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
        {
            // Vectorised at the build's SIMD width: the ternaries become masks and every start
            // gets the same IEEE operations as a scalar loop gives it (2 x is exact, so contracting
            // it into a fused multiply-add changes nothing).
            double* sc = shortCost.data();
            const double* Dp = D.data();
            const double* dp = diagPrefix.data();
            const double* D0 = null.D0.data();
            const double* assoc0 = null.assoc0.data();
            const double D0e = Obj == Objective::NullNormalizedCut || Obj == Objective::ExcessCut ? D0[e] : 0.0;
#pragma omp simd
            for (int s = shortLo; s <= sMax; ++s) {
                const double vol = De - Dp[s];
                const double diag = diagE - dp[s];
                const double within = 2.0 * x[s] + diag;
                double c;
                if constexpr (Obj == Objective::NormalizedCut) {
                    const double excess = vol - within;
                    const double num = 0.0 < excess ? excess : 0.0; // std::max(0.0, excess)
                    const double q = num / (vol > 0.0 ? vol : 1.0);
                    c = vol > 0.0 ? q : 0.0;
                } else if constexpr (Obj == Objective::NullNormalizedCut) {
                    const double cut0 = D0e - D0[s] - assoc0[e - s];
                    const double excess = vol - within;
                    const double num = 0.0 < excess ? excess : 0.0;
                    const double q = num / (cut0 > 0.0 ? cut0 : 1.0);
                    c = cut0 > 0.0 ? q : 0.0;
                } else if constexpr (Obj == Objective::ExcessCut) {
                    c = (vol - within) - (D0e - D0[s] - assoc0[e - s]);
                } else {
                    c = diag - within / double(e - s);
                }
                sc[s] = c;
            }
            for (int block = shortLo / kBlock; block <= sMax / kBlock; ++block) {
                const int bs = std::max(block * kBlock, shortLo);
                const int be = std::min(block * kBlock + kBlock - 1, sMax);
                shortBlockMin[std::size_t(block)] = minOf(sc + bs, be - bs + 1);
            }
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
        // The long-run bounds' second term, (min cross + cross(e)) / max denominator, over the
        // starts from bs on of a block or super-block with those minima and maxima.
        auto longBoundQuotient = [&](double crossMin, double cross0Max, int bs) {
            const double denominator = Obj == Objective::NormalizedCut ? De - D[std::size_t(bs)] : cross0Max + cross0E;
            return (crossMin + crossE) / std::max(denominator, kTinyVolume);
        };
        auto cost = [&](int s) {
            if (s >= shortLo)
                return shortCost[std::size_t(s)];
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
            const double* prevBlockMin = fBlockMin.data() + std::size_t(k - 1) * blocks;
            const double* prevSuperMin = fSuperMin.data() + std::size_t(k - 1) * supers;
            // The previous end's choice, a feasible candidate: its value bounds the optimum
            // from above, so that blocks which cannot reach it are skipped.
            const int hint = arg[std::size_t(k) * stride + std::size_t(e - 1)];
            const bool hintValid = hint >= lo && hint <= sMax;
            const double hintValue = hintValid ? prev[hint] + cost(hint) : kInf;
            double best = kInf;
            int bestS = -1;
            {
                // Short runs: the first s reaching the minimum over [from, sMax], exactly when
                // that minimum is <= hintValue (otherwise the hint beats it below, and what is
                // found here does not matter). A block is skipped only if its lower bound
                // (min F + min short cost; rounding is monotone) exceeds what it must reach.
                const int from = std::max(lo, shortLo);
                const double* sc = shortCost.data();
                for (int block = from / kBlock; block <= sMax / kBlock; ++block) {
                    const int bs = std::max(block * kBlock, from);
                    const int be = std::min(block * kBlock + kBlock - 1, sMax);
                    const double bound = prevBlockMin[block] + shortBlockMin[std::size_t(block)];
                    if (bound > std::min(best, hintValue))
                        continue;
                    const double m = minOfSum(prev + bs, sc + bs, be - bs + 1);
                    // A block whose minimum exceeds the hint's value cannot hold the answer:
                    // no need to find where in it the minimum is.
                    if (m < best && m <= hintValue) {
                        for (int s = bs; s <= be; ++s)
                            if (prev[s] + sc[s] == m) { best = m; bestS = s; break; }
                    }
                }
            }
            if (lo <= longHi) {
                // Warm start from the previous end's choice: a good bound prunes more blocks.
                if (hint >= lo && hint <= longHi) {
                    const double c = hintValue;
                    if (c < best) { best = c; bestS = hint; }
                }
                // Lower bound over the starts from bs on of a block (or super-block) whose F,
                // cross and excess minima and cross0 maximum are given: F >= its min, cross(s) >=
                // its min and the denominator <= its maximum (Ncut: vol(s, e) <= vol(bs, e); null
                // cut: cross0(s) <= the max). False when no start there can beat `best`. Kernel
                // k-means has no such bound: every block is scanned.
                auto mayBeat = [&](double fMin, double crossMin, double cross0Max, double excessMin, int bs) {
                    if constexpr (Obj == Objective::ExcessCut) {
                        // cost = (cross - cross0)(s) + const: bounded by the minimum.
                        return fMin + excessMin + (crossE - cross0E) < best;
                    } else if constexpr (Obj != Objective::KernelKMeans) {
                        // The quotient is >= 0, so F's minimum alone may rule the starts out.
                        return fMin < best && fMin + longBoundQuotient(crossMin, cross0Max, bs) < best;
                    } else {
                        return true;
                    }
                };
                for (int block = longHi / kBlock; block >= lo / kBlock; --block) {
                    const int bs = std::max(block * kBlock, lo);
                    const int be = std::min(block * kBlock + kBlock - 1, longHi);
                    // Entering a super-block (from its top, or from the block holding longHi):
                    // when none of its starts can beat `best`, skip to the one below it.
                    if (block % kSuper == kSuper - 1 || block == longHi / kBlock) {
                        const std::size_t sb = std::size_t(block / kSuper);
                        const int superFirst = std::max(int(sb) * kSuper * kBlock, lo);
                        const bool nullTerms = Obj == Objective::NullNormalizedCut || Obj == Objective::ExcessCut;
                        if (!mayBeat(prevSuperMin[sb], crossSuperMin[sb], nullTerms ? cross0SuperMax[sb] : 0.0,
                                     nullTerms ? excessSuperMin[sb] : 0.0, superFirst)) {
                            block = int(sb) * kSuper; // the loop's --block moves below the super-block
                            continue;
                        }
                    }
                    // The same bound over the block; the quotient of an aligned block is made once
                    // per end for all layers.
                    if constexpr (Obj == Objective::NormalizedCut || Obj == Objective::NullNormalizedCut) {
                        if (!(prevBlockMin[block] < best))
                            continue;
                        double quotient;
                        if (bs != block * kBlock) {
                            quotient = longBoundQuotient(crossBlockMin[std::size_t(block)],
                                                         cross0BlockMax.empty() ? 0.0 : cross0BlockMax[std::size_t(block)], bs);
                        } else {
                            if (quotientEnd[std::size_t(block)] != e) {
                                longQuotient[std::size_t(block)] = longBoundQuotient(
                                    crossBlockMin[std::size_t(block)],
                                    cross0BlockMax.empty() ? 0.0 : cross0BlockMax[std::size_t(block)], bs);
                                quotientEnd[std::size_t(block)] = e;
                            }
                            quotient = longQuotient[std::size_t(block)];
                        }
                        if (!(prevBlockMin[block] + quotient < best))
                            continue;
                    } else if constexpr (Obj == Objective::ExcessCut) {
                        if (!mayBeat(prevBlockMin[block], 0.0, 0.0, excessBlockMin[std::size_t(block)], bs))
                            continue;
                    }
                    double* candidate = longCandidates.data();
                    double blockBest = kInf;
                    for (int s = bs; s <= be; ++s) {
                        candidate[s - bs] = prev[s] + longCost(s);
                        blockBest = std::min(blockBest, candidate[s - bs]);
                    }
                    if (blockBest < best) {
                        for (int s = bs; s <= be; ++s)
                            if (candidate[s - bs] == blockBest) {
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
        if (!params.cutWindows.empty()) {
            // e as the end of k < K segments is cut k: only inside its window.
            for (int k = 1; k < K; ++k) {
                const auto& [first, last] = params.cutWindows[std::size_t(k - 1)];
                if (e < first || e > last)
                    layer(k)[e] = kInf;
            }
        }
        for (int k = 1; k <= K; ++k) {
            double& m = fBlockMin[std::size_t(k) * blocks + std::size_t(e / kBlock)];
            m = std::min(m, layer(k)[e]);
            double& superMin = fSuperMin[std::size_t(k) * supers + std::size_t(e / (kBlock * kSuper))];
            superMin = std::min(superMin, layer(k)[e]);
        }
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
