// SPDX-License-Identifier: MIT
#pragma once

#include "core/engine/segmentation_params.h"
#include "core/library/library_exporter.h"
#include "core/library/library_state.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <atomic>
#include <memory>
#include <vector>

class QUndoStack;

namespace motioncuts {

struct CutState;
struct ProjectFile;

/// A clip library, the editor's second document beside the open clip's session: the clips
/// of a folder with their cuts, status and library-wide behaviour labels (LibraryState).
///
/// Opening reads the library file (instant when the folder was opened before), then brings
/// it up to date in the background on all cores (LibraryUpdater: new and changed clips are
/// segmented, hand-edited ones never replaced, behaviours regrouped), with progress and
/// cancel; the GUI thread only receives results. The library file is written atomically
/// inside the folder when the user agreed and it is writable, otherwise in the
/// application's data folder keyed by the folder's path (shared data is read-only).
/// Behaviour renames are undoable (undoStack()); hand edits made in the editor come back
/// through setHandEdits().
class LibraryDocument : public QObject {
    Q_OBJECT
public:
    /// One behaviour across the library.
    struct Behaviour {
        int label = -1;
        QString name;
        int segments = 0;
        int clips = 0;
        double seconds = 0.0;
    };

    explicit LibraryDocument(QObject* parent = nullptr);
    ~LibraryDocument() override; ///< cancels the update and waits for it

    /// Where the library of `folder` is kept: `<folder>/library.mclib` when `inFolder`, else
    /// `<data folder>/libraries/<folder name>-<hash of its path>.mclib`.
    static QString libraryFileFor(const QString& folder, bool inFolder);

    /// Opens `folder` with its library file `libraryFile` (read when it exists; a broken one
    /// is reported and replaced), then starts update(). Throws nothing: problems go to
    /// failed(). Returns false when `folder` is not a readable folder.
    bool open(const QString& folder, const QString& libraryFile);
    bool isOpen() const { return !m_folder.isEmpty(); }
    QString folder() const { return m_folder; }
    QString libraryFile() const { return m_libraryFile; }

    /// Segments what is new or changed, in the background (a running update is cancelled).
    void update();
    void cancelUpdate();
    bool isUpdating() const { return m_watcher.isRunning(); }
    void waitForIdle();
    void setParams(const SegmentationParams& params) { m_params = params; }
    void setJobs(int jobs) { m_jobs = jobs; }
    /// Behaviours the library's segments are grouped into (0: chosen from the data), e.g.
    /// the number of distinct behaviours a ground truth names; applies from the next update.
    void setBehaviourCount(int behaviours) { m_behaviourCount = behaviours; }

    const LibraryState& state() const { return m_state; }
    QString clipName(int clip) const;
    QString absolutePath(int clip) const;
    /// Index in state().clips of the clip at `absolutePath`, or -1.
    int clipIndexOf(const QString& absolutePath) const;
    /// The clip as a project to open in the editor: its cuts, labels, names and parameters.
    ProjectFile projectFor(int clip) const;
    /// A behaviour's name: the library table's, else "behaviour<label>".
    QString behaviourName(int label) const;
    std::vector<Behaviour> behaviours() const;

    QUndoStack* undoStack() const { return m_undo; }
    /// Renames behaviour `label` in every segment of every clip (one undo step).
    bool renameBehaviour(int label, const QString& name);
    /// The editor's hand edits of the clip at `absolutePath`: kept as hand-edited (never
    /// replaced by a run) and saved with the library. False when the clip is not in it.
    bool setHandEdits(const QString& absolutePath, const CutState& cuts, const SegmentationParams& params);

    /// Exports the library's segments on a worker thread (all or nothing; exportFinished).
    /// False while an update or another export runs.
    bool startExport(const LibraryExportOptions& options);
    void cancelExport();
    bool isExporting() const { return m_exportWatcher.isRunning(); }

    /// Replaces the state (undo of a rename; tests) and saves it.
    void setState(LibraryState state);

signals:
    void stateChanged();
    void updateStarted(int clips);
    /// A clip was done: outcome "segmented", "unchanged", "hand-edited", "error", "removed".
    void clipReported(const QString& clip, const QString& outcome, const QString& detail, int done, int total);
    void updateFinished(const QString& summary);
    void exportProgress(double fraction);
    /// `error` empty: every file of `entries` was written (motion files and the manifest).
    /// `exists`: nothing was written because files exist (ask, then export with overwrite).
    void exportFinished(const QStringList& files, const QString& error, bool cancelled, bool exists);
    /// Something went wrong that the user should read (file and reason).
    void failed(const QString& message);

private:
    struct Update;
    void onUpdateFinished();
    void save();

    QString m_folder;
    QString m_libraryFile;
    LibraryState m_state;
    SegmentationParams m_params;
    int m_jobs = 0; ///< 0: every core
    int m_behaviourCount = 0;
    QUndoStack* m_undo = nullptr;
    std::shared_ptr<std::atomic<bool>> m_cancel;
    QFutureWatcher<std::shared_ptr<Update>> m_watcher;
    struct ExportOutcome;
    std::shared_ptr<std::atomic<bool>> m_cancelExport;
    QFutureWatcher<std::shared_ptr<ExportOutcome>> m_exportWatcher;
};

} // namespace motioncuts
