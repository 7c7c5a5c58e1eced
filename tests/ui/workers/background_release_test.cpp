// SPDX-License-Identifier: MIT
// Big buffers handed to releaseInBackground are freed on a pool thread, never the caller's,
// and only when their last reference is gone.
#include "ui/workers/background_release.h"

#include <QThreadPool>

#include <gtest/gtest.h>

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
    QThreadPool::globalInstance()->waitForDone();
    ASSERT_EQ(freed.count, 1);
    EXPECT_NE(freed.thread, std::this_thread::get_id());
}

TEST(BackgroundRelease, ASharedBufferStaysAliveForItsOtherOwners)
{
    Freed freed;
    auto kept = tracked(freed);
    releaseInBackground(kept);
    QThreadPool::globalInstance()->waitForDone();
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
    EXPECT_EQ(QThreadPool::globalInstance()->activeThreadCount(), 0);
}
