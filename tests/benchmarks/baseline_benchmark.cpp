// SPDX-License-Identifier: MIT
// Speed of the Barbic et al. baselines on a real CMU clip (86_01, quaternion features at
// 30 fps, 1145 x 116), e.g. ./baseline_benchmark --benchmark_min_time=1
#include "core/features/quaternion_features.h"
#include "tests/benchmarks/benchmark_clip.h"
#include "core/segment/gmm_segmenter.h"
#include "core/segment/pca_segmenter.h"
#include "core/segment/ppca_segmenter.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <optional>
#include <string>

namespace {

using namespace motioncuts;

const Clip* sharedClip() { return bench::clip8601(); }

const FeatureMatrix* features(double fps)
{
    static const std::optional<FeatureMatrix> at30 =
        sharedClip() ? std::optional<FeatureMatrix>(quaternionFeatures(*sharedClip(), 30.0)) : std::nullopt;
    static const std::optional<FeatureMatrix> at120 =
        sharedClip() ? std::optional<FeatureMatrix>(quaternionFeatures(*sharedClip(), 120.0)) : std::nullopt;
    const auto& chosen = fps == 30.0 ? at30 : at120;
    return chosen ? &*chosen : nullptr;
}

void BM_QuaternionFeatures(benchmark::State& state)
{
    if (!sharedClip())
        return state.SkipWithError("shared CMU data missing");
    for (auto _ : state)
        benchmark::DoNotOptimize(quaternionFeatures(*sharedClip(), double(state.range(0))));
}

template <typename Run>
void runOn(benchmark::State& state, Run run)
{
    const FeatureMatrix* f = features(double(state.range(0)));
    if (!f)
        return state.SkipWithError("shared CMU data missing");
    for (auto _ : state)
        benchmark::DoNotOptimize(run(*f));
    state.counters["frames"] = f->frameCount();
}

void BM_Pca(benchmark::State& state)
{
    runOn(state, [](const FeatureMatrix& f) { return PcaSegmenter::segment(f.values, f.fps); });
}

void BM_Ppca(benchmark::State& state)
{
    runOn(state, [](const FeatureMatrix& f) { return PpcaSegmenter::segment(f.values, f.fps); });
}

void BM_Gmm(benchmark::State& state)
{
    runOn(state, [](const FeatureMatrix& f) { return GmmSegmenter::segment(f.values, f.fps, 7); });
}

} // namespace

BENCHMARK(BM_QuaternionFeatures)->Arg(30)->Arg(120)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Pca)->Arg(30)->Arg(120)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Ppca)->Arg(30)->Arg(120)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Gmm)->Arg(30)->Arg(120)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
