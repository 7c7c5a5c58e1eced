// SPDX-License-Identifier: MIT
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>

namespace motioncuts {

/// Runs the tasks posted to it one at a time, in the order posted, on a thread of its own.
///
/// Why: a batch's workers used to write each result themselves, and an atomic write waits
/// for the disk twice (fsync of the file, then of its folder). On two cores that left about
/// 15 % of the CPU idle (`batch` over the shared clips: 176 % of 200 on ext4, 195 % when the
/// output is on tmpfs). Handed to this queue, the writes wait while the workers compute.
///
/// Tasks must not throw (each catches and records its own failures); one that does ends the
/// program (std::terminate), as an exception escaping a thread would.
class SerialTaskQueue {
public:
    SerialTaskQueue();
    /// Runs every task already posted, then joins the thread.
    ~SerialTaskQueue();

    SerialTaskQueue(const SerialTaskQueue&) = delete;
    SerialTaskQueue& operator=(const SerialTaskQueue&) = delete;

    /// Queues `task` behind the others; returns at once. Thread-safe.
    void post(std::function<void()> task);
    /// Returns once every task posted before the call has run.
    void drain();

private:
    void run();

    std::mutex m_mutex;
    std::condition_variable m_changed;
    std::deque<std::function<void()>> m_tasks;
    bool m_busy = false;
    bool m_stopping = false;
    std::thread m_thread; // last: started once the members above exist
};

} // namespace motioncuts
