// SPDX-License-Identifier: MIT
#include "ui/workers/background_pool.h"

#include <QGlobalStatic>
#include <QThread>
#include <QThreadPool>

#include <algorithm>

namespace motioncuts {

namespace {
/// A few threads beyond the cores, made only when needed: a long job (a library run, an
/// export) must not keep a short one (a heatmap image, a release) waiting behind it.
struct BackgroundPool : QThreadPool {
    BackgroundPool() { setMaxThreadCount(std::max(4, QThread::idealThreadCount() + 2)); }
};
Q_GLOBAL_STATIC(BackgroundPool, g_backgroundPool)
} // namespace

QThreadPool* backgroundPool()
{
    return g_backgroundPool.isDestroyed() ? nullptr : g_backgroundPool();
}

} // namespace motioncuts
