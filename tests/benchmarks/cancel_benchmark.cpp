// SPDX-License-Identifier: MIT
// Cancel latency: how long a running segmentation takes to return after its progress
// callback starts answering "stop". The editor relies on this to drop stale jobs when the
// user drags sigma or K (target: under 50 ms).
#include "core/engine/segmentation_engine.h"
#include "core/io/clip_loader.h"

#include <benchmark/benchmark.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <future>
#include <memory>
#include <thread>

namespace {

using Clock = std::chrono::steady_clock;

std::shared_ptr<const motioncuts::Clip> clip8601()
{
    static const auto clip = [] {
        const std::string path = std::string(MOTIONCUTS_SHARED_DATA_DIR) + "/cmu/86/86_01.amc";
        return std::filesystem::exists(path) ? std::make_shared<const motioncuts::Clip>(motioncuts::loadClip(path)) : nullptr;
    }();
    return clip;
}

/// A fresh engine (nothing cached, so the run lasts long enough), cancelled `delay` after it
/// starts; reports the time from the cancel request to run() returning.
void BM_CancelLatency(benchmark::State& state)
{
    const auto clip = clip8601();
    if (!clip) {
        state.SkipWithError("86_01.amc not found under MOTIONCUTS_SHARED_DATA");
        return;
    }
    motioncuts::SegmentationParams params;
    params.workingFps = double(state.range(0));
    params.sigmaFrames = 5.0 * params.workingFps;
    const auto delay = std::chrono::milliseconds(state.range(1));
    for (auto _ : state) {
        motioncuts::SegmentationEngine engine(clip);
        std::atomic<bool> stop{false};
        auto run = std::async(std::launch::async, [&] { return engine.run(params, [&](double) { return !stop.load(); }); });
        std::this_thread::sleep_for(delay);
        const auto requested = Clock::now();
        stop = true;
        const motioncuts::SegmentationResult result = run.get();
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - requested).count();
        state.SetIterationTime(ms / 1000.0);
        if (result.status != motioncuts::SegmentationStatus::Cancelled)
            state.counters["finished_before_cancel"] += 1;
    }
}

} // namespace

// Working rate (30 = the paper's, 120 = full rate) and the delay before cancelling (ms).
BENCHMARK(BM_CancelLatency)->Args({30, 10})->Args({120, 20})->Args({120, 100})->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(9);
BENCHMARK_MAIN();
