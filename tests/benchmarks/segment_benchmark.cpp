// SPDX-License-Identifier: MIT
// Speed of the graph and Ncut stages on synthetic clips shaped like CMU 86_01 (N = 1,145
// working frames at 30 fps, 4,579 at 120 fps; 7 behaviours) and a long 15,000-frame clip.
// Run: ./segment_benchmark --benchmark_min_time=0.5
#include "core/engine/heap_reuse.h"
#include "core/graph/frame_similarity.h"
#include "core/graph/motion_similarity_graph.h"
#include "core/segment/behaviour_labels.h"
#include "core/segment/exact_ncut.h"
#include "core/segment/spectral_ncut.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <vector>

namespace motioncuts {
namespace {

// Behaviours as periodic feature patterns (a gait-like cycle per behaviour) plus noise.
Eigen::MatrixXd syntheticClip(int n, int behaviours, int d, unsigned seed)
{
    std::mt19937 rng(seed);
    std::normal_distribution<double> g(0.0, 1.0);
    std::uniform_real_distribution<double> u(0.5, 2.0);
    Eigen::MatrixXd x(n, d);
    const int length = n / behaviours;
    for (int b = 0; b < behaviours; ++b) {
        Eigen::VectorXd mean(d), amplitude(d), phase(d);
        for (int j = 0; j < d; ++j) { mean[j] = g(rng); amplitude[j] = u(rng) * 0.5; phase[j] = 6.28 * u(rng); }
        const double period = 20.0 + 20.0 * u(rng);
        for (int i = b * length; i < (b + 1 == behaviours ? n : (b + 1) * length); ++i)
            for (int j = 0; j < d; ++j)
                x(i, j) = mean[j] + amplitude[j] * std::sin(6.283 * i / period + phase[j]) + 0.1 * g(rng);
    }
    return x;
}

constexpr double kSigma = 150.0;
constexpr double kTolerance = 1e-4;

struct Fixture {
    Eigen::MatrixXd features;
    FrameSimilarity similarity;
    BandedMatrix W;
};

const Fixture& fixture(int n)
{
    static std::map<int, std::unique_ptr<Fixture>> cache;
    auto& slot = cache[n];
    if (!slot) {
        slot = std::make_unique<Fixture>();
        slot->features = syntheticClip(n, n > 5000 ? 10 : 7, 30, 42);
        slot->similarity = FrameSimilarity::compute(slot->features, MotionSimilarityGraph::bandFor(kSigma, kTolerance, n));
        slot->W = MotionSimilarityGraph::build(slot->similarity, kSigma, kTolerance);
    }
    return *slot;
}

void BM_FrameSimilarity(benchmark::State& state)
{
    const int n = int(state.range(0));
    const Fixture& f = fixture(n);
    const int offset = MotionSimilarityGraph::bandFor(kSigma, kTolerance, n);
    for (auto _ : state)
        benchmark::DoNotOptimize(FrameSimilarity::compute(f.features, offset));
    state.counters["band"] = offset;
}

void BM_BuildW(benchmark::State& state)
{
    const Fixture& f = fixture(int(state.range(0)));
    for (auto _ : state)
        benchmark::DoNotOptimize(MotionSimilarityGraph::build(f.similarity, kSigma, kTolerance));
    state.counters["band"] = f.W.bandwidth();
    state.counters["MB"] = double(f.W.memoryBytes()) / 1e6;
}

// One product y = W x, the Lanczos solver's unit of work; bytes = the float band it streams.
void BM_Multiply(benchmark::State& state)
{
    const Fixture& f = fixture(int(state.range(0)));
    std::vector<double> x(size_t(f.W.size()), 1.0), y(x.size());
    for (auto _ : state) {
        f.W.multiply(x.data(), y.data());
        benchmark::DoNotOptimize(y.data());
    }
    state.counters["band"] = f.W.bandwidth();
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(f.W.memoryBytes()));
}

// The bound for BM_Multiply: one vectorised pass reading the same bytes (W's band).
void BM_ReadBand(benchmark::State& state)
{
    const Fixture& f = fixture(int(state.range(0)));
    const Eigen::Map<const Eigen::VectorXf> band(f.W.upperRow(0), Eigen::Index(f.W.memoryBytes() / sizeof(float)));
    for (auto _ : state)
        benchmark::DoNotOptimize(band.sum());
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(f.W.memoryBytes()));
}

// Behaviour labels of K equal segments (what every run ends with).
void BM_BehaviourLabels(benchmark::State& state)
{
    const Fixture& f = fixture(int(state.range(0)));
    const int k = int(state.range(1));
    std::vector<int> cuts;
    for (int s = 1; s < k; ++s)
        cuts.push_back(int(f.features.rows()) * s / k);
    for (auto _ : state)
        benchmark::DoNotOptimize(behaviourLabels(f.features, cuts));
}

void BM_Spectral(benchmark::State& state)
{
    const Fixture& f = fixture(int(state.range(0)));
    const int k = int(state.range(1));
    SpectralNcutParams params;
    params.minSegmentFrames = 30;
    for (auto _ : state)
        benchmark::DoNotOptimize(SpectralNcut::segment(f.W, k, params));
    state.counters["band"] = f.W.bandwidth();
}

void BM_Exact(benchmark::State& state)
{
    const Fixture& f = fixture(int(state.range(0)));
    const int k = int(state.range(1));
    ExactNcutParams params;
    params.minSegmentFrames = 30;
    for (auto _ : state)
        benchmark::DoNotOptimize(ExactNcut::segment(f.W, k, params));
    state.counters["band"] = f.W.bandwidth();
}

// The refinement's solve: the same K with every cut held within a window around the optimum's
// (radius 30 frames = the default 1 s window at 30 fps, 120 at 120 fps).
void BM_ExactInWindows(benchmark::State& state)
{
    const Fixture& f = fixture(int(state.range(0)));
    const int k = int(state.range(1));
    const int radius = int(state.range(2));
    ExactNcutParams params;
    params.minSegmentFrames = 30;
    const Segmentation free = ExactNcut::segment(f.W, k, params);
    for (int cut : free.cuts)
        params.cutWindows.emplace_back(std::max(1, cut - radius), std::min(f.W.size() - 1, cut + radius));
    for (auto _ : state)
        benchmark::DoNotOptimize(ExactNcut::segment(f.W, k, params));
    state.counters["band"] = f.W.bandwidth();
}

BENCHMARK(BM_FrameSimilarity)->Arg(1145)->Arg(4579)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildW)->Arg(1145)->Arg(4579)->Arg(15000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Multiply)->Arg(1145)->Arg(4579)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReadBand)->Arg(1145)->Arg(4579)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BehaviourLabels)->Args({1145, 7})->Args({4579, 14})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Spectral)->Args({1145, 7})->Args({4579, 7})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Exact)->Args({1145, 7})->Args({4579, 7})->Args({15000, 10})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExactInWindows)->Args({1145, 7, 30})->Args({4579, 7, 120})->Unit(benchmark::kMillisecond);

} // namespace
} // namespace motioncuts

// Like the programs that run many segmentations, keep freed blocks in the heap: otherwise
// every iteration pays the kernel for fresh pages and that, not the code, is timed.
int main(int argc, char** argv)
{
    motioncuts::reuseFreedHeapMemory();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
