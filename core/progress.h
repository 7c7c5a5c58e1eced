// SPDX-License-Identifier: MIT
#pragma once

#include <functional>

namespace motioncuts {

/// Reports progress in [0, 1] of a long computation; returning false asks it to stop
/// (it then returns with a Cancelled status, or throws OperationCancelled where it has no
/// status to return). An empty callback means "never cancel".
using ProgressCallback = std::function<bool(double fraction)>;

/// Thrown by long core operations that were cancelled through their ProgressCallback.
struct OperationCancelled {};

inline bool reportProgress(const ProgressCallback& progress, double fraction)
{
    return !progress || progress(fraction);
}

} // namespace motioncuts
