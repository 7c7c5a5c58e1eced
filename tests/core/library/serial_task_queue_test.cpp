// SPDX-License-Identifier: MIT
#include "core/library/serial_task_queue.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

namespace motioncuts {
namespace {

TEST(SerialTaskQueue, RunsTasksOneAtATimeInTheOrderPostedOffTheCallersThread)
{
    std::vector<int> order;
    std::set<std::thread::id> threads;
    std::atomic<int> running{0}, mostAtOnce{0};
    SerialTaskQueue queue;
    for (int t = 0; t < 50; ++t)
        queue.post([&, t] {
            mostAtOnce = std::max(mostAtOnce.load(), ++running);
            std::this_thread::sleep_for(std::chrono::microseconds(100));
            order.push_back(t); // unsynchronised on purpose: one task at a time (TSan checks it)
            threads.insert(std::this_thread::get_id());
            --running;
        });
    queue.drain();
    ASSERT_EQ(order.size(), 50u);
    for (int t = 0; t < 50; ++t)
        EXPECT_EQ(order[std::size_t(t)], t);
    EXPECT_EQ(mostAtOnce.load(), 1);
    ASSERT_EQ(threads.size(), 1u);
    EXPECT_NE(*threads.begin(), std::this_thread::get_id());
}

TEST(SerialTaskQueue, DrainWaitsForTheTaskThatIsRunning)
{
    std::atomic<bool> done{false};
    SerialTaskQueue queue;
    queue.post([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        done = true;
    });
    queue.drain();
    EXPECT_TRUE(done);
    queue.drain(); // nothing posted: returns at once
}

TEST(SerialTaskQueue, TasksPostedFromSeveralThreadsAllRunAndTheDestructorRunsWhatIsLeft)
{
    std::atomic<int> runs{0};
    {
        SerialTaskQueue queue;
        std::vector<std::thread> posters;
        for (int p = 0; p < 4; ++p)
            posters.emplace_back([&] {
                for (int t = 0; t < 100; ++t)
                    queue.post([&] { ++runs; });
            });
        for (auto& poster : posters)
            poster.join();
        // No drain: destroying the queue still runs every posted task.
    }
    EXPECT_EQ(runs.load(), 400);
}

} // namespace
} // namespace motioncuts
