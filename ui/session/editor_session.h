// SPDX-License-Identifier: MIT
#pragma once

#include "core/engine/segmentation_params.h"
#include "core/eval/cut_evaluation.h"
#include "core/io/ground_truth.h"
#include "ui/session/cut_state.h"
#include "ui/workers/export_request.h"

#include <QObject>
#include <QString>

#include <cstdint>
#include <memory>
#include <optional>

class QUndoStack;
class QWidget;

namespace motioncuts {

struct Clip;
struct ProjectFile;
struct SegmentationOutput;
class ClipLoadWorker;
class CutDocument;
class SegmentationWorker;
class SegmentExporter;
class UserDialogs;

/// One editing session, the document the editor window is a view of (as Tiled's
/// MapDocument): the clip and its paths, the cuts and behaviour labels (CutDocument), the
/// undo stack, the segmentation parameters, the ground truth with its tolerance and scores,
/// and the automatic run behind the cuts. Every user operation is a method here that pushes
/// an undoable command or starts a background job; panels and views only show its state
/// and call these methods, so the editing rules are tested without a window.
///
/// Questions (replace hand edits? save changes? which skeleton?) and error messages go
/// through UserDialogs, parented to dialogParent(). Frames are source frame numbers.
class EditorSession : public QObject {
    Q_OBJECT
public:
    /// `dialogs` is not owned and must outlive the session.
    explicit EditorSession(UserDialogs* dialogs, QObject* parent = nullptr);
    ~EditorSession() override; ///< cancels and waits for the workers

    void setDialogParent(QWidget* parent) { m_dialogParent = parent; }

    // --- Files -------------------------------------------------------------------------
    /// Starts reading a clip (an AMC finds its ASF beside it or asks for one). The current
    /// clip stays open and editable until the new one is ready (clipOpened), then the
    /// segmentation starts; on a reader error it is shown (file and line), clipOpenFailed()
    /// is emitted and the current clip stays. A newer request supersedes an older one still
    /// reading. Returns whether a read started (false: the user kept unsaved edits or chose
    /// no skeleton).
    bool openClip(const QString& clipPath, const QString& skeletonPath = {});
    /// Reads the project now and opens its clip; its parameters, ground truth and cuts are
    /// applied when the clip is ready.
    bool openProject(const QString& path);
    /// Loads a ground-truth table or cuts CSV for the open clip's trial (kept for the clip
    /// being opened, if any).
    bool openGroundTruth(const QString& path);
    /// Opens whatever `path` is (clip, project, ground truth), by extension.
    bool openAny(const QString& path);
    /// Several files at once (a drop): clips and projects first, so a clip and its ground
    /// truth dropped together are matched.
    void openAll(QStringList paths);
    /// Whether openAny() knows the kind of `path` (by extension).
    static bool canOpen(const QString& path);
    /// A project held elsewhere (a crash-recovery copy, a library's clip): opened like
    /// openProject(), with `projectPath` (may be empty) as its save location; `unsaved`
    /// (recovery) counts it as modified until saved.
    bool openSnapshot(const ProjectFile& project, const QString& projectPath, bool unsaved);
    /// openSnapshot(project, projectPath, true).
    bool restoreProject(const ProjectFile& project, const QString& projectPath) { return openSnapshot(project, projectPath, true); }
    bool saveProject(const QString& path);
    /// Save to the project's path, or ask for one.
    bool save();
    bool saveAs();
    /// Asks to save unsaved edits; false when the user cancels.
    bool maybeSave();
    /// The session as a project (what save writes; what crash recovery keeps).
    ProjectFile snapshot() const;

    bool hasClip() const { return m_clip != nullptr; }
    std::shared_ptr<const Clip> clip() const { return m_clip; }
    QString clipPath() const { return m_clipPath; }
    QString projectPath() const { return m_projectPath; }
    /// "86_01" for .../86_01.amc: the trial a ground-truth table is keyed by.
    QString trialName() const;
    /// True while a clip (or a project's clip) is being read.
    bool isOpeningClip() const { return m_pending != nullptr; }
    bool isModified() const;

    // --- Cuts --------------------------------------------------------------------------
    CutDocument* cuts() const { return m_document; }
    QUndoStack* undoStack() const { return m_undo; }
    /// Each returns false, with a statusMessage() saying why, when the edit is not possible.
    bool addCut(int frame);
    bool removeCut(int cutIndex);
    bool mergeSegments(int firstSegment, int lastSegment);
    bool renameSegment(int segment, const QString& name);
    /// Moves a cut as part of gesture `gesture` (non-zero: steps of one drag merge into one
    /// undo entry; 0: a separate step). `frame` is clamped between the neighbours.
    void moveCut(int cutIndex, int frame, int gesture = 0);

    // --- Segmentation ------------------------------------------------------------------
    SegmentationParams params() const { return m_params; }
    /// New parameters from the user: re-runs the segmentation; its cuts replace the current
    /// ones through one undo step (after asking when there are hand edits).
    void setParams(const SegmentationParams& params);
    /// Like setParams, from a K typed by the user: from then on the ground truth's K is no
    /// longer offered.
    void setParamsByUser(const SegmentationParams& params, bool kChanged);
    bool kSetByHand() const { return m_kSetByHand; }
    /// K = the ground truth's segment count, re-run (undoable). False without ground truth.
    bool useGroundTruthK();
    /// The K offered from the ground truth (0: none).
    int suggestedK() const { return m_suggestedK; }
    void rerun();
    /// The automatic run behind the cuts shown (null before the first); a declined run is
    /// never it, and undo brings back the run of the cuts it restores.
    std::shared_ptr<const SegmentationOutput> lastOutput() const;
    SegmentationWorker* worker() const { return m_worker; }
    ClipLoadWorker* clipLoader() const { return m_loader; }

    // --- Ground truth ------------------------------------------------------------------
    const std::optional<GroundTruth>& groundTruth() const { return m_truth; }
    QString groundTruthPath() const { return m_truthPath; }
    std::vector<int> groundTruthCuts() const;
    /// Behaviours in the ground truth (its cuts + 1); 0 without one.
    int groundTruthSegmentCount() const;
    double toleranceSeconds() const { return m_toleranceSeconds; }
    void setToleranceSeconds(double seconds);
    /// The cuts scored against the ground truth (empty without one).
    const std::optional<CutEvaluation>& evaluation() const { return m_evaluation; }

    // --- Export ------------------------------------------------------------------------
    /// What an export of these segments (all when `selected` is empty) writes, with the
    /// run's metadata for the JSON cut list.
    ExportRequest exportRequest(const QString& folder, const std::vector<int>& selected = {}) const;
    /// Starts an export on the worker; asks before overwriting. False when nothing started.
    bool startExport(ExportRequest request);
    SegmentExporter* exporter() const { return m_exporter; }

signals:
    /// A new clip is installed (cuts reset; views re-read the clip, rate and range).
    void clipChanged();
    void clipOpened(const QString& path);
    void clipOpenFailed(const QString& path, const QString& message);
    /// A read started (true, with the file name) or ended (false).
    void openingChanged(bool opening, const QString& fileName);
    void paramsChanged(const motioncuts::SegmentationParams& params);
    void suggestedKChanged(int k);
    void groundTruthChanged();
    void toleranceChanged(double seconds);
    void evaluationChanged();
    /// The run shown changed (its curve, graph and summary).
    void runChanged();
    void segmentationStarted();
    void segmentationProgress(double fraction);
    /// A result reached the document (after any question about hand edits).
    void segmentationApplied(quint64 jobId);
    void segmentationFailed(quint64 jobId, const QString& message);
    /// The background job recomputing a shown run's W (see CutStateCommand) finished: the run
    /// has it back if it is still the one shown. Ends what segmentationStarted began.
    void graphRestored();
    /// Title, modified flag or project path changed.
    void titleChanged();
    /// Anything that a saved project or a recovery file holds changed.
    void contentChanged();
    void exportFinished(const motioncuts::ExportReport& report);
    /// A short message for the status bar.
    void statusMessage(const QString& text);

private:
    struct PendingOpen;
    bool startOpen(const QString& clipPath, const QString& skeletonPath, std::unique_ptr<PendingOpen> pending);
    void onClipLoaded(quint64 jobId, const QString& path, std::shared_ptr<const Clip> clip);
    void onClipLoadFailed(quint64 jobId, const QString& path, const QString& text, const QString& details);
    void installClip(std::shared_ptr<const Clip> clip, const QString& path);
    void applyProject(const PendingOpen& pending);
    bool loadGroundTruthNow(const QString& path);
    void applyOutput(const SegmentationOutput& output);
    void onRunChanged();
    void applyGraph(const SegmentationOutput& output);
    void evaluate();
    void updateSuggestedK();
    void requestSegmentation();
    void showError(const QString& title, const QString& text, const QString& details = {});

    UserDialogs* m_dialogs;
    QWidget* m_dialogParent = nullptr;

    std::shared_ptr<const Clip> m_clip;
    QString m_clipPath;
    QString m_projectPath;
    std::unique_ptr<PendingOpen> m_pending; ///< the newest open request still reading
    bool m_firstResultForClip = true;
    bool m_keepDocumentOnNextResult = false; ///< a project's saved cuts win over the next run
    bool m_unsavedRestore = false;           ///< restored from recovery: modified until saved
    std::uint64_t m_graphRequest = 0;        ///< the worker job recomputing the shown run's W
    std::weak_ptr<const SegmentationOutput> m_graphFor; ///< the run it is for

    SegmentationParams m_params;
    bool m_kSetByHand = false;
    int m_suggestedK = 0;

    std::optional<GroundTruth> m_truth;
    QString m_truthPath;
    double m_toleranceSeconds = 1.0;
    std::optional<CutEvaluation> m_evaluation;

    SegmentationWorker* m_worker = nullptr;
    ClipLoadWorker* m_loader = nullptr;
    SegmentExporter* m_exporter = nullptr;
    CutDocument* m_document = nullptr;
    QUndoStack* m_undo = nullptr;
};

} // namespace motioncuts
