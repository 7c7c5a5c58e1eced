// SPDX-License-Identifier: MIT
#include "ui/library/library_document.h"

#include "core/io/clip_loader.h"
#include "core/io/parse_error.h"
#include "core/library/clip_library.h"
#include "core/library/library_file.h"
#include "core/library/library_updater.h"
#include "core/progress.h"
#include "ui/session/cut_state.h"
#include "ui/session/project_file.h"
#include "ui/workers/background_pool.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>
#include <QUndoCommand>
#include <QUndoStack>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <set>
#include <thread>

namespace motioncuts {

namespace {

std::filesystem::path fsPath(const QString& path)
{
    return std::filesystem::path(path.toStdString());
}

/// A library state before and after an edit: undo puts the state before back.
class LibraryStateCommand : public QUndoCommand {
public:
    LibraryStateCommand(LibraryDocument* library, LibraryState after, const QString& text)
        : m_library(library)
        , m_before(library->state())
        , m_after(std::move(after))
    {
        setText(text);
    }
    void redo() override { m_library->setState(m_after); }
    void undo() override { m_library->setState(m_before); }

private:
    LibraryDocument* m_library;
    LibraryState m_before;
    LibraryState m_after;
};

} // namespace

/// What one background update produced.
struct LibraryDocument::Update {
    LibraryState state;
    LibraryUpdateSummary summary;
    QString error;
    bool cancelled = false;
};

/// What one background export produced.
struct LibraryDocument::ExportOutcome {
    QStringList files;
    QString error;
    bool cancelled = false;
    bool exists = false;
};

LibraryDocument::LibraryDocument(QObject* parent)
    : QObject(parent)
    , m_undo(new QUndoStack(this))
{
    // Library-wide defaults: a library's clips differ, so sigma and K are chosen per clip.
    m_params.autoSigma = true;
    m_params.autoK = true;
    connect(&m_watcher, &QFutureWatcher<std::shared_ptr<Update>>::finished, this, &LibraryDocument::onUpdateFinished);
    connect(&m_exportWatcher, &QFutureWatcher<std::shared_ptr<ExportOutcome>>::finished, this, [this] {
        const std::shared_ptr<ExportOutcome> outcome = m_exportWatcher.result();
        emit exportFinished(outcome->files, outcome->error, outcome->cancelled, outcome->exists);
    });
}

LibraryDocument::~LibraryDocument()
{
    cancelUpdate();
    cancelExport();
    m_watcher.waitForFinished();
    m_exportWatcher.waitForFinished();
}

bool LibraryDocument::startExport(const LibraryExportOptions& options)
{
    if (isUpdating() || isExporting() || !isOpen())
        return false;
    m_cancelExport = std::make_shared<std::atomic<bool>>(false);
    auto cancel = m_cancelExport;
    const LibraryState state = m_state;
    m_exportWatcher.setFuture(QtConcurrent::run(backgroundPool(), [this, state, options, cancel] {
        auto outcome = std::make_shared<ExportOutcome>();
        try {
            const auto entries = LibraryExporter::exportLibrary(state, options, [this, cancel](double fraction) {
                QMetaObject::invokeMethod(this, [this, fraction] { emit exportProgress(fraction); }, Qt::QueuedConnection);
                return !cancel->load();
            });
            for (const LibraryExportEntry& entry : entries)
                for (const auto& file : entry.files)
                    outcome->files << QString::fromStdString((options.outFolder / file).string());
            outcome->files << QString::fromStdString((options.outFolder / "manifest.csv").string())
                           << QString::fromStdString((options.outFolder / "manifest.json").string());
        } catch (const OperationCancelled&) {
            outcome->cancelled = true;
        } catch (const std::exception& error) {
            outcome->error = QString::fromStdString(error.what());
            outcome->exists = !options.overwrite && outcome->error.contains(QLatin1String(" exists"));
        }
        return outcome;
    }));
    return true;
}

void LibraryDocument::cancelExport()
{
    if (m_cancelExport)
        m_cancelExport->store(true);
}

QString LibraryDocument::libraryFileFor(const QString& folder, bool inFolder)
{
    const QString absolute = QDir(folder).absolutePath();
    if (inFolder)
        return QDir(absolute).filePath(QStringLiteral("library.mclib"));
    const QByteArray hash = QCryptographicHash::hash(absolute.toUtf8(), QCryptographicHash::Sha1).toHex().left(12);
    const QString data = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    return QDir(data).filePath(QStringLiteral("libraries/%1-%2.mclib").arg(QFileInfo(absolute).fileName(), QString::fromLatin1(hash)));
}

bool LibraryDocument::open(const QString& folder, const QString& libraryFile)
{
    const QFileInfo info(folder);
    if (!info.isDir() || !info.isReadable()) {
        emit failed(tr("%1 is not a folder that can be read.").arg(QDir::toNativeSeparators(folder)));
        return false;
    }
    cancelUpdate();
    m_watcher.waitForFinished();
    m_folder = info.absoluteFilePath();
    m_libraryFile = libraryFile;
    m_undo->clear();
    m_state = LibraryState{};
    m_state.folder = m_folder.toStdString();
    if (QFileInfo::exists(libraryFile)) {
        try {
            m_state = LibraryFile::read(fsPath(libraryFile));
            m_state.folder = m_folder.toStdString(); // the folder may have moved with its file
        } catch (const ParseError& error) {
            emit failed(tr("The library file cannot be read and will be rebuilt: %1").arg(QString::fromStdString(error.what())));
        }
    }
    emit stateChanged();
    update();
    return true;
}

void LibraryDocument::update()
{
    if (!isOpen())
        return;
    cancelUpdate();
    m_watcher.waitForFinished();
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    LibraryUpdateOptions options;
    options.params = m_params;
    options.behaviours.behaviours = m_behaviourCount;
    options.jobs = m_jobs > 0 ? m_jobs : int(std::max(1u, std::thread::hardware_concurrency()));
    auto cancel = m_cancel;
    options.progress = [cancel](double) { return !cancel->load(); };
    // The worker scans the folder (a large library is a long walk) and says how many clips
    // it found; reports are numbered against that.
    auto done = std::make_shared<std::atomic<int>>(0);
    auto total = std::make_shared<std::atomic<int>>(0);
    options.report = [this, cancel, done, total](const std::string& clip, const std::string& outcome, const std::string& detail) {
        const int count = ++*done;
        // Queued to the GUI thread; dropped if this update was cancelled meanwhile.
        QMetaObject::invokeMethod(this, [this, cancel, clip, outcome, detail, count, clips = total->load()] {
            if (!cancel->load())
                emit clipReported(QString::fromStdString(clip), QString::fromStdString(outcome), QString::fromStdString(detail), count, clips);
        }, Qt::QueuedConnection);
    };
    const LibraryState previous = m_state;
    m_watcher.setFuture(QtConcurrent::run(backgroundPool(), [this, folder = fsPath(m_folder), previous, options, total] {
        auto update = std::make_shared<Update>();
        try {
            const ClipLibrary scanned = ClipLibrary::scan(folder);
            *total = int(scanned.clips().size());
            QMetaObject::invokeMethod(this, [this, clips = total->load()] { emit updateStarted(clips); }, Qt::QueuedConnection);
            update->state = LibraryUpdater::update(scanned, previous, options, &update->summary);
        } catch (const OperationCancelled&) {
            update->state = previous; // nothing of a cancelled update is kept
            update->cancelled = true;
        } catch (const std::exception& error) {
            update->state = previous;
            update->error = QString::fromStdString(error.what());
        }
        return update;
    }));
}

void LibraryDocument::cancelUpdate()
{
    if (m_cancel)
        m_cancel->store(true);
}

void LibraryDocument::waitForIdle()
{
    m_watcher.waitForFinished();
    QCoreApplication::sendPostedEvents(this); // the finished signal is queued
}

void LibraryDocument::onUpdateFinished()
{
    const std::shared_ptr<Update> update = m_watcher.result();
    if (!update->error.isEmpty()) {
        emit failed(update->error);
        return;
    }
    // Edits made while the update ran (renames, hand edits) win over its result.
    LibraryState next = update->state;
    for (LibraryClipState& clip : next.clips)
        if (const LibraryClipState* now = m_state.find(clip.relativePath); now && now->status == LibraryClipStatus::HandEdited)
            clip = *now;
    for (const auto& [label, name] : m_state.behaviours)
        if (next.behaviours.count(label))
            next.behaviours[label] = name;
    m_state = std::move(next);
    save();
    emit stateChanged();
    if (update->cancelled) {
        emit updateFinished(tr("Cancelled: the library is as it was; Update segments it again."));
        return;
    }
    const LibraryUpdateSummary& s = update->summary;
    emit updateFinished(tr("%1 segmented, %2 unchanged, %3 hand-edited, %4 failed")
                            .arg(s.segmented)
                            .arg(s.unchanged)
                            .arg(s.handEdited)
                            .arg(s.failed));
}

void LibraryDocument::save()
{
    if (m_libraryFile.isEmpty())
        return;
    try {
        QDir().mkpath(QFileInfo(m_libraryFile).absolutePath());
        WriteOptions options;
        options.overwrite = true;
        LibraryFile::write(fsPath(m_libraryFile), m_state, options);
    } catch (const std::exception& error) {
        emit failed(QString::fromStdString(error.what()));
    }
}

void LibraryDocument::setState(LibraryState state)
{
    m_state = std::move(state);
    save();
    emit stateChanged();
}

QString LibraryDocument::clipName(int clip) const
{
    return QFileInfo(QString::fromStdString(m_state.clips[size_t(clip)].relativePath)).completeBaseName();
}

QString LibraryDocument::absolutePath(int clip) const
{
    return QDir(m_folder).filePath(QString::fromStdString(m_state.clips[size_t(clip)].relativePath));
}

int LibraryDocument::clipIndexOf(const QString& path) const
{
    const QString relative = QDir(m_folder).relativeFilePath(QFileInfo(path).absoluteFilePath());
    for (size_t i = 0; i < m_state.clips.size(); ++i)
        if (QString::fromStdString(m_state.clips[i].relativePath) == relative)
            return int(i);
    return -1;
}

QString LibraryDocument::behaviourName(int label) const
{
    const auto found = m_state.behaviours.find(label);
    if (found != m_state.behaviours.end() && !found->second.empty())
        return QString::fromStdString(found->second);
    return QStringLiteral("behaviour%1").arg(label);
}

ProjectFile LibraryDocument::projectFor(int clip) const
{
    const LibraryClipState& state = m_state.clips[size_t(clip)];
    ProjectFile project;
    project.clipPath = absolutePath(clip);
    if (state.params)
        project.params = *state.params;
    project.cuts.cuts = state.cuts;
    project.cuts.labels = state.labels;
    for (int s = 0; s < state.segmentCount(); ++s)
        project.cuts.names << (s < int(state.names.size()) && !state.names[size_t(s)].empty()
                                   ? QString::fromStdString(state.names[size_t(s)])
                                   : behaviourName(s < int(state.labels.size()) ? state.labels[size_t(s)] : -1));
    project.handEdited = state.status == LibraryClipStatus::HandEdited;
    return project;
}

std::vector<LibraryDocument::Behaviour> LibraryDocument::behaviours() const
{
    std::map<int, Behaviour> byLabel;
    for (const LibraryClipState& clip : m_state.clips) {
        std::set<int> inClip;
        for (int s = 0; s < clip.segmentCount() && s < int(clip.labels.size()); ++s) {
            const int label = clip.labels[size_t(s)];
            Behaviour& b = byLabel[label];
            b.label = label;
            ++b.segments;
            if (clip.fps > 0)
                b.seconds += (clip.segmentLastFrame(s) - clip.segmentFirstFrame(s) + 1) / clip.fps;
            inClip.insert(label);
        }
        for (int label : inClip)
            ++byLabel[label].clips;
    }
    std::vector<Behaviour> list;
    for (auto& [label, b] : byLabel) {
        b.name = behaviourName(label);
        list.push_back(b);
    }
    return list;
}

bool LibraryDocument::renameBehaviour(int label, const QString& name)
{
    const QString trimmed = name.trimmed();
    if (trimmed.isEmpty() || trimmed == behaviourName(label))
        return false;
    LibraryState after = m_state;
    after.behaviours[label] = trimmed.toStdString();
    int renamed = 0;
    for (LibraryClipState& clip : after.clips) {
        if (clip.labels.empty())
            continue;
        clip.names.resize(size_t(clip.segmentCount()));
        for (int s = 0; s < clip.segmentCount() && s < int(clip.labels.size()); ++s)
            if (clip.labels[size_t(s)] == label) {
                clip.names[size_t(s)] = trimmed.toStdString();
                ++renamed;
            }
    }
    m_undo->push(new LibraryStateCommand(this, std::move(after),
                                         tr("Rename behaviour %1 to \"%2\" (%n segment(s))", nullptr, renamed).arg(behaviourName(label), trimmed)));
    return true;
}

bool LibraryDocument::setHandEdits(const QString& path, const CutState& cuts, const SegmentationParams& params)
{
    const int index = clipIndexOf(path);
    if (index < 0)
        return false;
    LibraryClipState& clip = m_state.clips[size_t(index)];
    clip.cuts = cuts.cuts;
    clip.labels = cuts.labels;
    clip.labels.resize(size_t(clip.segmentCount()), clip.labels.empty() ? 0 : clip.labels.back());
    clip.names.clear();
    for (int s = 0; s < clip.segmentCount(); ++s)
        clip.names.push_back(cuts.names.value(s).toStdString());
    clip.params = params;
    clip.status = LibraryClipStatus::HandEdited;
    save();
    emit stateChanged();
    return true;
}

} // namespace motioncuts
