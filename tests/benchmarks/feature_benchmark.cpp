// SPDX-License-Identifier: MIT
// Speed of the feature stage on a real CMU clip (86_01, windowed features): the whole
// extraction, and the PCA (FeatureExtractor::reduceDimension) alone, at 30 and 120 working
// fps (1,145 and 4,579 frames), e.g. ./feature_benchmark --benchmark_min_time=1
#include "core/features/feature_extractor.h"
#include "tests/benchmarks/benchmark_clip.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace {

using namespace motioncuts;

const Clip* sharedClip() { return bench::clip8601(); }

// The engine's options for the windowed set (see SegmentationEngine): 99% energy, <= 48 axes.
FeatureOptions engineOptions(double fps, bool reduce)
{
    FeatureOptions options;
    options.workingFps = fps;
    options.windowSeconds = 2.0;
    if (reduce) {
        options.reducedEnergy = 0.99;
        options.maxReducedDimension = 48;
    }
    return options;
}

void BM_WindowedFeatures(benchmark::State& state)
{
    if (!sharedClip())
        return state.SkipWithError("shared CMU data missing");
    const FeatureOptions options = engineOptions(double(state.range(0)), state.range(1) != 0);
    for (auto _ : state)
        benchmark::DoNotOptimize(FeatureExtractor::extract(*sharedClip(), FeatureSet::Windowed, options));
}
BENCHMARK(BM_WindowedFeatures)->ArgsProduct({{30, 120}, {0, 1}})->Unit(benchmark::kMillisecond);

void BM_ReduceDimension(benchmark::State& state)
{
    if (!sharedClip())
        return state.SkipWithError("shared CMU data missing");
    static std::map<long, FeatureMatrix> unreduced;
    auto& full = unreduced[state.range(0)];
    if (full.values.size() == 0)
        full = FeatureExtractor::extract(*sharedClip(), FeatureSet::Windowed, engineOptions(double(state.range(0)), false));
    for (auto _ : state) {
        FeatureMatrix f = full;
        FeatureExtractor::reduceDimension(f, 0.99, 48);
        benchmark::DoNotOptimize(f.values.data());
    }
    state.counters["rows"] = double(full.values.rows());
    state.counters["cols"] = double(full.values.cols());
}
BENCHMARK(BM_ReduceDimension)->Arg(30)->Arg(120)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
