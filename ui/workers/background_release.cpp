// SPDX-License-Identifier: MIT
#include "ui/workers/background_release.h"

#include "ui/workers/background_pool.h"

#include <QThreadPool>

namespace motioncuts {

void releaseInBackground(std::shared_ptr<const void> owned)
{
    QThreadPool* pool = backgroundPool();
    if (!owned || !pool) // no pool once static destruction has begun: free it here
        return;
    pool->start([owned = std::move(owned)]() mutable { owned.reset(); });
}

} // namespace motioncuts
