// SPDX-License-Identifier: MIT
#include "ui/workers/segmentation_worker.h"

#include "core/engine/segmentation_engine.h"
#include "core/io/parse_error.h"
#include "ui/metatypes.h"
#include "ui/workers/background_release.h"

#include <QElapsedTimer>
#include <QMetaObject>

#include <exception>
#include <stdexcept>
#include <utility>

namespace motioncuts {

SegmentationWorker::SegmentationWorker(QObject* parent)
    : QObject(parent)
{
    registerMetatypes();
    // One thread: jobs run in order and share the engine's stage caches.
    m_pool.setMaxThreadCount(1);
    m_pool.setExpiryTimeout(-1);
}

SegmentationWorker::~SegmentationWorker()
{
    cancel();
    m_pool.waitForDone();
}

void SegmentationWorker::setClip(std::shared_ptr<const Clip> clip)
{
    cancel();
    // The old engine's caches (features, graphs) may be the biggest thing the editor holds.
    releaseInBackground(std::exchange(m_engine, clip ? std::make_shared<SegmentationEngine>(std::move(clip)) : nullptr));
}

std::uint64_t SegmentationWorker::request(const SegmentationParams& params)
{
    return enqueue(Job::Segmentation, params);
}

std::uint64_t SegmentationWorker::requestGraph(const SegmentationParams& params)
{
    return enqueue(Job::Graph, params);
}

std::uint64_t SegmentationWorker::enqueue(Job job, const SegmentationParams& params)
{
    const std::uint64_t jobId = m_jobs.start();
    if (!m_engine) {
        emit failed(jobId, tr("No clip is open."));
        return jobId;
    }
    ++m_running;
    auto engine = m_engine;
    m_pool.start([this, engine, jobId, job, params] { execute(engine, jobId, job, params); });
    return jobId;
}

void SegmentationWorker::cancel()
{
    m_jobs.cancel();
}

void SegmentationWorker::waitForIdle()
{
    m_pool.waitForDone();
}

void SegmentationWorker::reportFailure(std::uint64_t jobId, const QString& message)
{
    QMetaObject::invokeMethod(this, [this, jobId, message] {
        if (isCurrent(jobId))
            emit failed(jobId, message);
    }, Qt::QueuedConnection);
}

void SegmentationWorker::execute(std::shared_ptr<SegmentationEngine> engine, std::uint64_t jobId, Job job,
                                 SegmentationParams params)
{
    // Runs on the pool thread. Signals emitted here are queued to the GUI thread; `this`
    // outlives the job because the destructor waits for the pool.
    struct RunningGuard {
        std::atomic<int>& count;
        ~RunningGuard() { --count; }
    } guard{m_running};

    if (!isCurrent(jobId)) { // superseded while queued: skip without touching the engine
        QMetaObject::invokeMethod(this, [this, jobId] { emit jobCancelled(jobId); }, Qt::QueuedConnection);
        return;
    }
    QMetaObject::invokeMethod(this, [this, jobId] { emit started(jobId); }, Qt::QueuedConnection);
    QElapsedTimer throttle;
    throttle.start();
    auto callback = [&](double fraction) {
        if (!isCurrent(jobId))
            return false;
        if (throttle.elapsed() >= 50) { // a few updates per second is plenty for a bar
            throttle.restart();
            QMetaObject::invokeMethod(this, [this, jobId, fraction] {
                if (isCurrent(jobId))
                    emit progress(jobId, fraction);
            }, Qt::QueuedConnection);
        }
        return true;
    };

    try {
        SegmentationOutput output;
        output.jobId = jobId;
        if (job == Job::Graph) {
            output.result.params = params;
            output.graph = engine->graph(params, callback);
            QMetaObject::invokeMethod(this, [this, output = std::move(output)] {
                if (isCurrent(output.jobId))
                    emit graphReady(output);
            }, Qt::QueuedConnection);
            return;
        }
        output.result = engine->run(params, callback);
        if (output.result.status == SegmentationStatus::Cancelled || !isCurrent(jobId)) {
            QMetaObject::invokeMethod(this, [this, jobId] { emit jobCancelled(jobId); }, Qt::QueuedConnection);
            return;
        }
        // The views show W for the sigma actually used (automatic sigma filled in).
        output.graph = engine->graph(output.result.params, callback);
        output.neighbourSimilarity = engine->neighbourSimilarity(output.result.params);
        output.workingFrameNumbers = engine->workingFrameNumbers(output.result.params);
        if (!isCurrent(jobId)) {
            QMetaObject::invokeMethod(this, [this, jobId] { emit jobCancelled(jobId); }, Qt::QueuedConnection);
            return;
        }
        // Re-checked on the GUI thread: a request may arrive while this result is queued.
        QMetaObject::invokeMethod(this, [this, output = std::move(output)] {
            if (isCurrent(output.jobId))
                emit resultReady(output);
        }, Qt::QueuedConnection);
    } catch (const OperationCancelled&) {
        QMetaObject::invokeMethod(this, [this, jobId] { emit jobCancelled(jobId); }, Qt::QueuedConnection);
    } catch (const std::invalid_argument& error) {
        reportFailure(jobId, tr("These parameters cannot be used: %1").arg(QString::fromStdString(error.what())));
    } catch (const std::exception& error) {
        reportFailure(jobId, tr("Segmentation failed: %1").arg(QString::fromStdString(error.what())));
    } catch (...) {
        reportFailure(jobId, tr("Segmentation failed with an unknown error."));
    }
}

} // namespace motioncuts
