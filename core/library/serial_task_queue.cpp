// SPDX-License-Identifier: MIT
#include "core/library/serial_task_queue.h"

#include <utility>

namespace motioncuts {

SerialTaskQueue::SerialTaskQueue()
    : m_thread([this] { run(); })
{
}

SerialTaskQueue::~SerialTaskQueue()
{
    {
        std::lock_guard lock(m_mutex);
        m_stopping = true;
    }
    m_changed.notify_all();
    m_thread.join();
}

void SerialTaskQueue::post(std::function<void()> task)
{
    {
        std::lock_guard lock(m_mutex);
        m_tasks.push_back(std::move(task));
    }
    m_changed.notify_all();
}

void SerialTaskQueue::drain()
{
    std::unique_lock lock(m_mutex);
    m_changed.wait(lock, [this] { return m_tasks.empty() && !m_busy; });
}

void SerialTaskQueue::run()
{
    std::unique_lock lock(m_mutex);
    for (;;) {
        m_changed.wait(lock, [this] { return !m_tasks.empty() || m_stopping; });
        if (m_tasks.empty())
            return; // stopping, and nothing left to run
        std::function<void()> task = std::move(m_tasks.front());
        m_tasks.pop_front();
        m_busy = true;
        lock.unlock();
        task();
        task = nullptr; // whatever it owned goes before the queue reports idle
        lock.lock();
        m_busy = false;
        m_changed.notify_all();
    }
}

} // namespace motioncuts
