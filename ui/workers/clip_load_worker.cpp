// SPDX-License-Identifier: MIT
#include "ui/workers/clip_load_worker.h"

#include "core/io/clip_loader.h"
#include "core/io/parse_error.h"
#include "core/skeleton/clip.h"
#include "ui/dialogs/error_dialog.h"
#include "ui/workers/background_pool.h"

#include <QFutureWatcher>
#include <QtConcurrent/QtConcurrentRun>

namespace motioncuts {

namespace {

/// What one read produced: a clip, or the words for the error dialog.
struct LoadOutcome {
    std::shared_ptr<const Clip> clip;
    QString text;
    QString details;
};

ClipLoadOptions clipOptions(const QString& asfPath)
{
    ClipLoadOptions options;
    options.skeletonPath = asfPath.toStdString();
    return options;
}

LoadOutcome readClip(const QString& amcPath, const QString& asfPath)
{
    LoadOutcome outcome;
    try {
        auto clip = std::make_shared<const Clip>(loadClip(amcPath.toStdString(), clipOptions(asfPath)));
        if (clip->motion.frameCount() < 2)
            throw ParseError(amcPath.toStdString(), 0, 0, "the clip has fewer than two frames");
        outcome.clip = std::move(clip);
    } catch (const ParseError& error) {
        outcome.text = ErrorDialog::describe(error);
        outcome.details = ErrorDialog::details(error);
    } catch (const std::exception& error) {
        // The worker reports everything; a bad_alloc on a huge file must not end the editor.
        outcome.text = QString::fromStdString(error.what());
    }
    return outcome;
}

} // namespace

ClipLoadWorker::ClipLoadWorker(QObject* parent)
    : QObject(parent)
{
}

ClipLoadWorker::~ClipLoadWorker()
{
    waitForIdle();
}

std::uint64_t ClipLoadWorker::load(const QString& amcPath, const QString& asfPath)
{
    const std::uint64_t jobId = m_jobs.start();
    QFuture<LoadOutcome> future = QtConcurrent::run(backgroundPool(), readClip, amcPath, asfPath);
    auto* watcher = new QFutureWatcher<LoadOutcome>(this);
    connect(watcher, &QFutureWatcher<LoadOutcome>::finished, this, [this, watcher, jobId, amcPath] {
        watcher->deleteLater();
        const LoadOutcome outcome = watcher->result();
        if (!m_jobs.isCurrent(jobId))
            return; // superseded by a newer open request
        setBusy(false);
        if (outcome.clip)
            emit loaded(jobId, amcPath, outcome.clip);
        else
            emit failed(jobId, amcPath, outcome.text, outcome.details);
    });
    watcher->setFuture(future);
    m_running.removeIf([](const QFuture<void>& f) { return f.isFinished(); });
    m_running.append(QFuture<void>(future));
    setBusy(true);
    return jobId;
}

void ClipLoadWorker::cancel()
{
    m_jobs.cancel();
    setBusy(false);
}

void ClipLoadWorker::waitForIdle()
{
    for (QFuture<void>& future : m_running)
        future.waitForFinished();
    m_running.clear();
}

void ClipLoadWorker::setBusy(bool busy)
{
    if (busy == m_busy)
        return;
    m_busy = busy;
    emit busyChanged(busy);
}

} // namespace motioncuts
