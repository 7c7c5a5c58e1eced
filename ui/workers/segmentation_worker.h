// SPDX-License-Identifier: MIT
#pragma once

#include "core/engine/segmentation_params.h"
#include "ui/workers/newest_job.h"
#include "ui/workers/segmentation_output.h"

#include <QObject>
#include <QString>
#include <QThreadPool>

#include <atomic>
#include <cstdint>
#include <memory>

namespace motioncuts {

class SegmentationEngine;
struct Clip;

/// Runs segmentations of one clip in the background, newest request wins.
///
/// Every request() gets a job id; all jobs run one after another on a single pool thread
/// (the engine caches per stage, so running them in order is what makes sigma changes cheap).
/// Everything is signalled through the GUI thread's event loop, and resultReady/failed/progress
/// are only emitted when the job is still the newest at the moment of delivery.
/// A job's progress callback returns false as soon as a newer job exists, so a stale job
/// stops early, and results of stale jobs are never emitted. Signals arrive on the thread
/// that owns this object (the GUI thread).
class SegmentationWorker : public QObject {
    Q_OBJECT
public:
    explicit SegmentationWorker(QObject* parent = nullptr);
    ~SegmentationWorker() override; ///< cancels the running job and waits for it

    /// Replaces the clip (a new engine, empty caches). Cancels any running job.
    void setClip(std::shared_ptr<const Clip> clip);
    bool hasClip() const { return m_engine != nullptr; }

    /// Queues a segmentation with these params; returns its job id (strictly increasing).
    std::uint64_t request(const SegmentationParams& params);
    /// Queues W alone for `params` (a run brought back by undo whose graph was freed): a job
    /// like request()'s (started, progress, newest wins), delivered by graphReady.
    std::uint64_t requestGraph(const SegmentationParams& params);
    /// Makes every queued or running job stale.
    void cancel();

    std::uint64_t latestJobId() const { return m_jobs.current(); }
    bool isBusy() const { return m_running.load() > 0; }

    /// Blocks until every queued job has finished (tests and shutdown).
    void waitForIdle();

signals:
    void started(quint64 jobId);
    /// Fraction in [0, 1] of the newest job.
    void progress(quint64 jobId, double fraction);
    /// The newest job finished (status Ok, NotConverged or Degenerate).
    void resultReady(const motioncuts::SegmentationOutput& output);
    /// The newest job was a requestGraph(): output.result.params and output.graph are set.
    void graphReady(const motioncuts::SegmentationOutput& output);
    /// The newest job threw; `message` says why in words a user can act on.
    void failed(quint64 jobId, const QString& message);
    /// A job stopped because a newer one exists (for diagnostics and benchmarks).
    void jobCancelled(quint64 jobId);

private:
    enum class Job { Segmentation, Graph };
    std::uint64_t enqueue(Job job, const SegmentationParams& params);
    void execute(std::shared_ptr<SegmentationEngine> engine, std::uint64_t jobId, Job job, SegmentationParams params);
    void reportFailure(std::uint64_t jobId, const QString& message);
    bool isCurrent(std::uint64_t jobId) const { return m_jobs.isCurrent(jobId); }

    QThreadPool m_pool;
    std::shared_ptr<SegmentationEngine> m_engine;
    NewestJob m_jobs;
    std::atomic<int> m_running{0};
};

} // namespace motioncuts
