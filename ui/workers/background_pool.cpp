// SPDX-License-Identifier: MIT
#include "ui/workers/background_pool.h"

#include <QGlobalStatic>
#include <QThreadPool>

namespace motioncuts {

namespace {
Q_GLOBAL_STATIC(QThreadPool, g_backgroundPool)
} // namespace

QThreadPool* backgroundPool()
{
    return g_backgroundPool.isDestroyed() ? nullptr : g_backgroundPool();
}

} // namespace motioncuts
