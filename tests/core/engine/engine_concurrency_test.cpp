// SPDX-License-Identifier: MIT
// SegmentationEngine under real concurrency, for the ThreadSanitizer pass (CMakePresets.json
// "tsan"): engines on several std::threads at once, one engine shared by several threads,
// a cancel from another thread in every stage of a run, and 1,000 rapid parameter changes
// through a plain-C++ "newest job wins" driver, as the editor drives the engine.
#include "core/engine/segmentation_engine.h"

#include "core/io/clip_loader.h"
#include "core/skeleton/resampled_motion.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <thread>
#include <vector>

namespace motioncuts {
namespace {

/// The demo's first 15 s (walk, jump, punch): long enough for every stage to report
/// progress many times, short enough for ThreadSanitizer's ~10x slowdown.
std::shared_ptr<const Clip> demoClip()
{
    static const std::shared_ptr<const Clip> clip = [] {
        Clip demo = loadClip((test::demoDataDir() / "demo.amc").string(), (test::demoDataDir() / "demo.asf").string());
        demo.motion = resampledMotion(demo.motion, 0, 15 * 120 - 1, demo.motion.fps);
        return std::make_shared<const Clip>(std::move(demo));
    }();
    return clip;
}

SegmentationParams paramsFor(Method method, double sigma, int k)
{
    SegmentationParams p;
    p.method = method;
    p.sigmaFrames = sigma;
    p.k = k;
    return p;
}

/// A fresh engine's result: what any run with these params must give.
SegmentationResult reference(const SegmentationParams& params)
{
    SegmentationEngine engine(demoClip(), SegmentationEngine::Caching::OneShot);
    return engine.run(params);
}

void expectSameResult(const SegmentationResult& a, const SegmentationResult& b, const std::string& what)
{
    EXPECT_EQ(a.status, b.status) << what;
    EXPECT_EQ(a.cuts, b.cuts) << what;
    EXPECT_EQ(a.labels, b.labels) << what;
    EXPECT_DOUBLE_EQ(a.ncutValue, b.ncutValue) << what;
}

const std::vector<SegmentationParams>& someParams()
{
    static const std::vector<SegmentationParams> all{
        paramsFor(Method::Exact, 150, 6), paramsFor(Method::Spectral, 90, 5), paramsFor(Method::Exact, 60, 4),
        paramsFor(Method::Gmm, 150, 3),
    };
    return all;
}

TEST(EngineConcurrency, EnginesOnSeveralThreadsShareOneClip)
{
    std::vector<SegmentationResult> expected;
    for (const SegmentationParams& p : someParams())
        expected.push_back(reference(p));
    std::vector<SegmentationResult> got(someParams().size());
    std::vector<std::thread> threads;
    for (size_t i = 0; i < someParams().size(); ++i)
        threads.emplace_back([&, i] {
            SegmentationEngine engine(demoClip()); // Interactive caching: every stage's cache is live
            got[i] = engine.run(someParams()[i]);
        });
    for (std::thread& t : threads)
        t.join();
    for (size_t i = 0; i < got.size(); ++i)
        expectSameResult(got[i], expected[i], "params " + std::to_string(i));
}

TEST(EngineConcurrency, OneEngineCalledFromSeveralThreadsAtOnce)
{
    std::vector<SegmentationResult> expected;
    for (const SegmentationParams& p : someParams())
        expected.push_back(reference(p));
    SegmentationEngine engine(demoClip());
    std::vector<SegmentationResult> got(someParams().size());
    std::vector<std::size_t> curveSizes(someParams().size());
    std::vector<std::thread> threads;
    for (size_t i = 0; i < someParams().size(); ++i)
        threads.emplace_back([&, i] {
            got[i] = engine.run(someParams()[i]);
            // The views read the same engine's caches meanwhile.
            curveSizes[i] = engine.neighbourSimilarity(someParams()[i]).size();
        });
    for (std::thread& t : threads)
        t.join();
    for (size_t i = 0; i < got.size(); ++i) {
        expectSameResult(got[i], expected[i], "params " + std::to_string(i));
        EXPECT_EQ(curveSizes[i], engine.workingFrameNumbers(someParams()[i]).size() - 1);
    }
}

/// Pauses a run on its worker thread once its progress reaches `at`, so another thread
/// cancels it in exactly that stage.
class StageCanceller {
public:
    explicit StageCanceller(double at)
        : m_at(at)
    {
    }
    /// The run's progress callback (worker thread).
    bool progress(double fraction)
    {
        std::unique_lock lock(m_mutex);
        if (m_stopped) {
            ++m_callsAfterStop;
            return false;
        }
        if (fraction >= m_at && !m_reached) {
            m_reached = true;
            m_reachedAt = fraction;
            m_changed.notify_all();
            m_changed.wait(lock, [&] { return m_stopped; });
            return false;
        }
        return true;
    }
    /// Waits for the run to reach the stage and cancels it; false when the run never got there.
    bool cancelWhenReached(const std::atomic<bool>& runFinished)
    {
        std::unique_lock lock(m_mutex);
        while (!m_reached && !runFinished)
            m_changed.wait_for(lock, std::chrono::milliseconds(5));
        m_stopped = true;
        m_changed.notify_all();
        return m_reached;
    }
    /// The progress at which the run was paused and cancelled.
    double cancelledAt() const
    {
        std::lock_guard lock(m_mutex);
        return m_reachedAt;
    }
    int callsAfterStop() const
    {
        std::lock_guard lock(m_mutex);
        return m_callsAfterStop;
    }

private:
    const double m_at;
    mutable std::mutex m_mutex;
    std::condition_variable m_changed;
    bool m_reached = false;
    double m_reachedAt = -1.0;
    bool m_stopped = false;
    int m_callsAfterStop = 0;
};

// SegmentationEngine::run's stages share [0, 1]: features [0, 0.3), the graph (frame
// similarities, W) up to 0.8, the refinement graph up to 0.9, then the solver; with automatic
// sigma and K the suggestion comes after the features. The run is cancelled at the first
// progress it reports in each tenth of that range, so every stage that reports is hit.
TEST(EngineConcurrency, ACancelFromAnotherThreadInEveryStageLeavesTheEngineUsable)
{
    SegmentationParams automatic = paramsFor(Method::Exact, 150, 6);
    automatic.autoSigma = automatic.autoK = true;
    for (const SegmentationParams& params : {paramsFor(Method::Spectral, 90, 5), automatic}) {
        const SegmentationResult expected = reference(params);
        std::vector<double> cancelPoints;
        {
            SegmentationEngine engine(demoClip(), SegmentationEngine::Caching::OneShot);
            engine.run(params, [&](double f) {
                if (cancelPoints.empty() || int(f * 10) > int(cancelPoints.back() * 10))
                    cancelPoints.push_back(f);
                return true;
            });
        }
        EXPECT_GE(cancelPoints.size(), 5u) << "too few stages report progress";
        std::printf("%s%s: cancelled at", std::string(methodName(params.method)).c_str(), params.autoK ? " auto" : "");
        for (const double at : cancelPoints)
            std::printf(" %.3f", at);
        std::printf("\n");
        for (const double at : cancelPoints) {
            const std::string what = std::string(methodName(params.method)) + (params.autoK ? " auto" : "") + " at "
                                     + std::to_string(at);
            // A fresh engine: nothing cached, so every stage before `at` runs and reports.
            SegmentationEngine engine(demoClip());
            StageCanceller canceller(at);
            std::atomic<bool> finished{false};
            SegmentationResult cancelled;
            std::thread worker([&] {
                cancelled = engine.run(params, [&](double f) { return canceller.progress(f); });
                finished = true;
            });
            ASSERT_TRUE(canceller.cancelWhenReached(finished)) << what << ": the run never got there";
            worker.join();
            EXPECT_EQ(cancelled.status, SegmentationStatus::Cancelled) << what;
            EXPECT_TRUE(cancelled.cuts.empty()) << what;
            EXPECT_DOUBLE_EQ(canceller.cancelledAt(), at) << what << ": cancelled elsewhere";
            EXPECT_EQ(canceller.callsAfterStop(), 0) << what;
            // The next run on the same engine, from yet another thread, is the full result.
            SegmentationResult again;
            std::thread([&] { again = engine.run(params); }).join();
            expectSameResult(again, expected, what + " then again");
        }
    }
}

/// The editor's scheme in plain C++: one worker thread owns an engine; every request gets a
/// new job id and cancels the running job (its progress callback sees a newer id); only the
/// newest job's result is delivered (a finished job that is no longer the newest is dropped).
class NewestJobDriver {
public:
    struct Delivered {
        std::uint64_t job = 0;
        SegmentationParams params;
        SegmentationResult result;
    };

    explicit NewestJobDriver(std::shared_ptr<const Clip> clip)
        : m_engine(std::move(clip))
        , m_worker([this] { loop(); })
    {
    }
    ~NewestJobDriver()
    {
        {
            std::lock_guard lock(m_mutex);
            m_quit = true;
        }
        m_wake.notify_all();
        m_worker.join();
    }

    void request(const SegmentationParams& params)
    {
        {
            std::lock_guard lock(m_mutex);
            m_pending = params;
            ++m_latest;
        }
        m_wake.notify_all();
    }
    /// Blocks until the newest request's result is delivered.
    Delivered waitForNewest()
    {
        std::unique_lock lock(m_mutex);
        m_delivery.wait(lock, [&] { return m_delivered && m_delivered->job == m_latest; });
        return *m_delivered;
    }
    int cancelledRuns() const { return m_cancelled; }
    int deliveredRuns() const { return m_deliveries; }

private:
    void loop()
    {
        for (;;) {
            SegmentationParams params;
            std::uint64_t job = 0;
            {
                std::unique_lock lock(m_mutex);
                m_wake.wait(lock, [&] { return m_quit || m_pending; });
                if (m_quit)
                    return;
                params = *m_pending;
                m_pending.reset();
                job = m_latest;
            }
            const SegmentationResult result
                = m_engine.run(params, [&](double) { return m_latest.load() == job && !m_quitting(); });
            std::lock_guard lock(m_mutex);
            if (result.status == SegmentationStatus::Cancelled) {
                ++m_cancelled;
            } else if (job == m_latest) {
                m_delivered = Delivered{job, params, result};
                ++m_deliveries;
                m_delivery.notify_all();
            }
        }
    }
    bool m_quitting()
    {
        std::lock_guard lock(m_mutex);
        return m_quit;
    }

    SegmentationEngine m_engine;
    std::mutex m_mutex;
    std::condition_variable m_wake, m_delivery;
    std::optional<SegmentationParams> m_pending;
    std::atomic<std::uint64_t> m_latest{0};
    std::optional<Delivered> m_delivered;
    std::atomic<int> m_cancelled{0}, m_deliveries{0};
    bool m_quit = false;
    std::thread m_worker; // last: starts once everything above exists
};

TEST(EngineConcurrency, AThousandRapidParameterChangesEndWithTheNewestResult)
{
    std::mt19937 random(20261217);
    std::uniform_int_distribution<int> sigma(30, 240), k(2, 7), pauseMicroseconds(0, 1500), method(0, 9);
    SegmentationParams last;
    NewestJobDriver driver(demoClip());
    for (int change = 0; change < 1000; ++change) {
        // Mostly sigma and K (the editor's sliders), sometimes the method.
        last = paramsFor(method(random) == 0 ? Method::Spectral : Method::Exact, sigma(random), k(random));
        driver.request(last);
        std::this_thread::sleep_for(std::chrono::microseconds(pauseMicroseconds(random)));
    }
    const NewestJobDriver::Delivered newest = driver.waitForNewest();
    EXPECT_EQ(newest.job, 1000u);
    EXPECT_EQ(newest.params, last);
    expectSameResult(newest.result, reference(last), "the newest result");
    EXPECT_GT(driver.cancelledRuns(), 0) << "no run was ever cancelled: the changes were not concurrent";
    std::printf("1000 changes: %d runs cancelled mid-way, %d delivered\n", driver.cancelledRuns(), driver.deliveredRuns());
}

} // namespace
} // namespace motioncuts
