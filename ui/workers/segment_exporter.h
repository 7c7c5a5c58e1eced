// SPDX-License-Identifier: MIT
#pragma once

#include "ui/workers/export_request.h"
#include "ui/workers/newest_job.h"

#include <QFutureWatcher>
#include <QObject>

#include <atomic>
#include <functional>

namespace motioncuts {

/// Writes segments and cut lists (ExportRequest) on a background thread with progress and
/// cancel. The export is all or nothing (AtomicFileSet): when a file fails, or the user
/// cancels, no file of it is left and the one error names the file and the reason. This is
/// the only place the UI calls the core writers.
class SegmentExporter : public QObject {
    Q_OBJECT
public:
    explicit SegmentExporter(QObject* parent = nullptr);
    ~SegmentExporter() override;

    /// File name for segment `index` (0-based): "<base>_<NN>_<label>.<extension>".
    static QString segmentFileName(const QString& baseName, int index, const QString& label, const QString& extension);
    /// Every path `request` will write, so the caller can ask before overwriting.
    static QStringList plannedFiles(const ExportRequest& request);
    /// Runs the export synchronously on the calling thread; `progress(done, total)` may
    /// return false to cancel.
    static ExportReport run(const ExportRequest& request, const std::function<bool(int, int)>& progress = {});

    /// Starts run() on a worker thread; finished() follows. Only one export at a time.
    void start(const ExportRequest& request);
    void cancel() { m_jobs.cancel(); }
    bool isRunning() const { return m_watcher.isRunning(); }

signals:
    void progress(int done, int total);
    void finished(const motioncuts::ExportReport& report);

private:
    QFutureWatcher<ExportReport> m_watcher;
    NewestJob m_jobs;
};

} // namespace motioncuts
