// SPDX-License-Identifier: MIT
// Big buffers handed to releaseInBackground are freed on a pool thread, never the caller's,
// only when their last reference is gone, and never on the pool Qt's painting needs.
#include "ui/workers/background_release.h"

#include "ui/workers/background_pool.h"

#include <QSemaphore>
#include <QThreadPool>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <memory>
#include <thread>

using namespace motioncuts;

namespace {

/// A buffer that records the thread it was freed on.
struct Freed {
    std::atomic<int> count{0};
    std::thread::id thread;
};

std::shared_ptr<const std::vector<float>> tracked(Freed& freed)
{
    return {new std::vector<float>(1 << 20, 1.0f), [&freed](const std::vector<float>* p) {
                freed.thread = std::this_thread::get_id();
                delete p;
                ++freed.count;
            }};
}

} // namespace

TEST(BackgroundRelease, TheLastReferenceIsFreedOnAPoolThread)
{
    Freed freed;
    releaseInBackground(tracked(freed));
    backgroundPool()->waitForDone();
    ASSERT_EQ(freed.count, 1);
    EXPECT_NE(freed.thread, std::this_thread::get_id());
}

TEST(BackgroundRelease, ASharedBufferStaysAliveForItsOtherOwners)
{
    Freed freed;
    auto kept = tracked(freed);
    releaseInBackground(kept);
    backgroundPool()->waitForDone();
    EXPECT_EQ(freed.count, 0);
    ASSERT_EQ(kept->size(), std::size_t(1) << 20);
    EXPECT_EQ((*kept)[12345], 1.0f);
    kept.reset(); // the last owner here frees it here
    EXPECT_EQ(freed.count, 1);
    EXPECT_EQ(freed.thread, std::this_thread::get_id());
}

TEST(BackgroundRelease, NothingToReleaseIsNoTask)
{
    releaseInBackground(nullptr);
    EXPECT_EQ(backgroundPool()->activeThreadCount(), 0);
}

// Qt's raster engine runs parts of big fills on QThreadPool::globalInstance() and waits for
// them mid-paint: releases that take every thread of their pool must leave that one free.
TEST(BackgroundRelease, BusyReleasesLeaveQtsOwnPoolFree)
{
    QSemaphore unblock, released;
    const int threads = std::max(2, backgroundPool()->maxThreadCount());
    for (int i = 0; i < threads; ++i)
        releaseInBackground(std::shared_ptr<const int>(new int(i), [&](const int* p) {
            unblock.acquire();
            delete p;
            released.release();
        }));
    QSemaphore ran;
    QThreadPool::globalInstance()->start([&ran] { ran.release(); });
    EXPECT_TRUE(ran.tryAcquire(1, 10'000)) << "a task on Qt's pool waited for the releases";
    unblock.release(threads);
    EXPECT_TRUE(released.tryAcquire(threads, 10'000));
    backgroundPool()->waitForDone();
}
