// SPDX-License-Identifier: MIT
#include "core/library/parallel_for.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace motioncuts {
namespace {

TEST(ParallelFor, RunsEveryIndexOnceOnSeveralThreads)
{
    std::vector<std::atomic<int>> runs(200);
    std::mutex mutex;
    std::set<std::thread::id> threads;
    parallelFor(runs.size(), 4, [&](std::size_t i) {
        ++runs[i];
        std::lock_guard lock(mutex);
        threads.insert(std::this_thread::get_id());
        std::this_thread::sleep_for(std::chrono::microseconds(200));
    });
    for (const auto& r : runs)
        EXPECT_EQ(r.load(), 1);
    EXPECT_GE(threads.size(), 2u);
    EXPECT_LE(threads.size(), 4u);
}

TEST(ParallelFor, NothingToDoAndNonPositiveJobs)
{
    int calls = 0;
    parallelFor(0, 4, [&](std::size_t) { ++calls; });
    EXPECT_EQ(calls, 0);
    parallelFor(3, 0, [&](std::size_t) { ++calls; }); // one thread: no race on calls
    EXPECT_EQ(calls, 3);
}

TEST(ParallelFor, RethrowsTheFirstFailureAfterJoining)
{
    std::atomic<int> started{0};
    EXPECT_THROW(parallelFor(1000, 1,
                             [&](std::size_t i) {
                                 ++started;
                                 if (i == 3)
                                     throw std::runtime_error("clip 3 is broken");
                             }),
                 std::runtime_error);
    EXPECT_EQ(started.load(), 4); // on one thread nothing after the failure starts
}

TEST(ParallelFor, AFailureOnOneThreadStopsTheOthers)
{
    // Each index takes a millisecond, so the other thread would need a second to finish the
    // range; unwinding and catching the failure takes far less than that.
    std::atomic<int> started{0};
    EXPECT_THROW(parallelFor(1000, 2,
                             [&](std::size_t i) {
                                 ++started;
                                 if (i == 3)
                                     throw std::runtime_error("clip 3 is broken");
                                 std::this_thread::sleep_for(std::chrono::milliseconds(1));
                             }),
                 std::runtime_error);
    EXPECT_LT(started.load(), 1000);
}

} // namespace
} // namespace motioncuts
