// SPDX-License-Identifier: MIT
#pragma once

#include "ui/workers/newest_job.h"

#include <QFuture>
#include <QObject>
#include <QString>

#include <cstdint>
#include <memory>

namespace motioncuts {

struct Clip;

/// Reads AMC + ASF clips off the GUI thread (QtConcurrent), newest request wins.
///
/// Every load() gets a job id; a later load() supersedes an earlier one, whose result is
/// dropped when it arrives (the readers cannot be interrupted, so a stale read runs to its
/// end on the pool but is never reported). Signals arrive on the thread owning this object.
class ClipLoadWorker : public QObject {
    Q_OBJECT
public:
    explicit ClipLoadWorker(QObject* parent = nullptr);
    ~ClipLoadWorker() override; ///< waits for reads still running (they touch no GUI state)

    /// Starts reading `amcPath` against `asfPath` (found beside the AMC when empty).
    /// Returns the job id (strictly increasing).
    std::uint64_t load(const QString& amcPath, const QString& asfPath = {});
    /// Makes the pending load stale (nothing will be reported for it).
    void cancel();

    std::uint64_t latestJobId() const { return m_jobs.current(); }
    /// True while the newest job has not reported yet.
    bool isBusy() const { return m_busy; }
    /// Blocks until every started read has returned (tests and shutdown).
    void waitForIdle();

signals:
    /// The newest job read its clip; `clip` has at least two frames.
    void loaded(quint64 jobId, const QString& amcPath, std::shared_ptr<const motioncuts::Clip> clip);
    /// The newest job failed. For a ParseError `text` names file and line
    /// (ErrorDialog::describe) and `details` gives the full location.
    void failed(quint64 jobId, const QString& amcPath, const QString& text, const QString& details);
    void busyChanged(bool busy);

private:
    void setBusy(bool busy);

    NewestJob m_jobs;
    bool m_busy = false;
    QList<QFuture<void>> m_running;
};

} // namespace motioncuts
