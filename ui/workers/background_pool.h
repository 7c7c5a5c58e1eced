// SPDX-License-Identifier: MIT
#pragma once

class QThreadPool;

namespace motioncuts {

/// The pool for the editor's own work off the GUI thread: reading clips, heatmap images,
/// exports, library runs, freeing big blocks. Not QThreadPool::globalInstance(): Qt's raster
/// paint engine splits big fills into tasks on that pool and the GUI thread waits for them in
/// the middle of a paint, so a job of ours queued there held every paint behind it (on an
/// hour of capture the first repaint after each sigma change took 33-66 ms instead of 9-16,
/// waiting for the heatmap's image and the old graph's release). Null once static
/// destruction has begun.
QThreadPool* backgroundPool();

} // namespace motioncuts
