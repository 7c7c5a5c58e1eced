// SPDX-License-Identifier: MIT
#pragma once

#include <memory>

namespace motioncuts {

/// Drops `owned` on a backgroundPool() thread instead of the caller's (the GUI thread). When
/// it is the last reference to a long clip's graph, freeing it unmaps hundreds of MB page by
/// page: an hour of capture held the GUI thread 50-60 ms in free() every time a new W
/// replaced the one on screen. Memory is freed as soon as the pool runs the task (at once
/// when idle).
void releaseInBackground(std::shared_ptr<const void> owned);

} // namespace motioncuts
