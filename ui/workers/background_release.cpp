// SPDX-License-Identifier: MIT
#include "ui/workers/background_release.h"

#include <QThreadPool>

namespace motioncuts {

void releaseInBackground(std::shared_ptr<const void> owned)
{
    if (!owned)
        return;
    QThreadPool::globalInstance()->start([owned = std::move(owned)]() mutable { owned.reset(); });
}

} // namespace motioncuts
