// SPDX-License-Identifier: MIT
#pragma once

#include <atomic>
#include <cstdint>

namespace motioncuts {

/// The one "newest job wins" rule of the background workers (segmentation, clip reading,
/// export): every start takes a new id, cancel() makes every id stale, and only the current
/// id may report or go on. Thread-safe: workers ask isCurrent() from their pool threads.
class NewestJob {
public:
    /// A new current id (strictly increasing, never 0).
    std::uint64_t start() { return ++m_current; }
    /// Makes every id handed out so far stale.
    void cancel() { ++m_current; }
    bool isCurrent(std::uint64_t id) const { return id == m_current.load(); }
    std::uint64_t current() const { return m_current.load(); }

private:
    std::atomic<std::uint64_t> m_current{0};
};

} // namespace motioncuts
