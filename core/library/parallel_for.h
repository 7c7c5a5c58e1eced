// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <functional>

namespace motioncuts {

/// Runs work(i) once for every i in [0, count) on min(jobs, count) threads (jobs < 1 counts
/// as 1), handing out indices in increasing order, so long libraries keep every thread busy
/// whatever each clip costs. Returns when all have run. `work` is called concurrently and
/// must synchronise what it shares. An exception escaping work stops the remaining indices
/// from starting and is rethrown (the first one) once the threads have joined.
void parallelFor(std::size_t count, int jobs, const std::function<void(std::size_t index)>& work);

} // namespace motioncuts
