// SPDX-License-Identifier: MIT
#pragma once

#include "core/engine/segmentation_params.h"
#include "ui/export_request.h"
#include "ui/segment_overlay.h"
#include "ui/segmentation_output.h"

#include <QMainWindow>
#include <QString>

#include <memory>
#include <optional>

class QAction;
class QComboBox;
class QDockWidget;
class QLabel;
class QProgressBar;
class QToolButton;
class QUndoStack;

namespace motioncuts {

struct Clip;
class ClipLoadWorker;
class CutDocument;
class CutDragController;
class GroundTruthPanel;
class MsgHeatmap;
class ParameterPanel;
class PlaybackController;
class RecentFiles;
class SegmentCountLabel;
class SegmentExporter;
class SegmentListModel;
class SegmentListView;
class SegmentationWorker;
class SimilarityPlot;
class SkeletonView;
class TimelineWidget;
class UserDialogs;

/// The MotionCuts editor window (the paper's Fig. 8 grown into an editor). It wires the
/// parts together and owns none of their logic: SegmentationWorker computes, CutDocument
/// holds the cuts (all views are refreshed from it), undo commands edit it,
/// PlaybackController plays, GroundTruthPanel scores, SegmentExporter writes.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    struct Options {
        bool restoreSettings = true;       ///< restore window layout and last parameters
        UserDialogs* dialogs = nullptr;    ///< message boxes and file pickers; not owned (null: real dialogs)
    };

    explicit MainWindow(QWidget* parent = nullptr);
    explicit MainWindow(const Options& options, QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Starts opening an AMC (finding its ASF beside it, or asking for one). The clip is read
    /// on a worker thread; the current clip stays open and editable until the new one is
    /// ready, then clipOpened() is emitted and the segmentation starts. On a reader error the
    /// error (file and line) is shown, clipOpenFailed() is emitted and the current clip stays.
    /// A newer open request supersedes an older one still reading. Returns whether a read was
    /// started (false: the user kept unsaved edits or chose no skeleton).
    bool openClip(const QString& amcPath, const QString& asfPath = {});
    /// Loads a ground-truth table or plain cuts CSV for the open clip's trial. While a clip
    /// is being opened, the table is kept and loaded for the new clip once it is ready.
    bool openGroundTruth(const QString& path);
    /// Reads the project file now and opens its clip as openClip() does; the project's
    /// parameters, ground truth and cuts are applied when the clip is ready.
    bool openProject(const QString& path);
    bool saveProject(const QString& path);
    /// Opens whatever `path` is (clip, project, ground truth), by extension.
    bool openAny(const QString& path);

    /// Changes the parameters as if typed into the panel (re-runs the segmentation).
    void setParams(const SegmentationParams& params);
    SegmentationParams params() const;
    /// Sets K to the loaded ground truth's segment count and re-runs, like a K change
    /// (undoable; asks before replacing hand edits). False when no ground truth is loaded.
    bool useGroundTruthK();
    /// Whether the user changed K (or automatic K) in the parameter panel this session;
    /// from then on the ground truth's K is no longer offered.
    bool kSetByHand() const { return m_kSetByHand; }

    /// Puts every pane back where a fresh install has it.
    void resetLayout();

    /// The export the dialog would start with these choices (for tests and scripting).
    ExportRequest exportRequest(const QString& folder, bool selectedOnly) const;
    /// Starts an export; asks before overwriting. Returns false when nothing was started.
    bool startExport(ExportRequest request);

    // Accessors for tests, the screenshot mode and the benchmark.
    std::shared_ptr<const Clip> clip() const { return m_clip; }
    QString clipPath() const { return m_clipPath; }
    CutDocument* document() const { return m_document; }
    QUndoStack* undoStack() const { return m_undo; }
    SegmentationWorker* worker() const { return m_worker; }
    ParameterPanel* parameterPanel() const { return m_parameters; }
    SimilarityPlot* similarityPlot() const { return m_plot; }
    MsgHeatmap* heatmap() const { return m_heatmap; }
    SkeletonView* skeletonView() const { return m_skeleton; }
    TimelineWidget* timeline() const { return m_timeline; }
    SegmentListModel* segmentModel() const { return m_segmentModel; }
    SegmentListView* segmentList() const { return m_segmentList; }
    GroundTruthPanel* groundTruthPanel() const { return m_groundTruth; }
    PlaybackController* playback() const { return m_playback; }
    SegmentExporter* exporter() const { return m_exporter; }
    ClipLoadWorker* clipLoader() const { return m_loader; }
    /// True while a clip (or a project's clip) is being read.
    bool isOpeningClip() const;
    RecentFiles* recentFiles() const { return m_recent; }
    QMenu* recentMenu() const { return m_recentMenu; }
    QDockWidget* playbackDock() const { return m_playbackDock; }
    QDockWidget* similarityDock() const { return m_plotDock; }
    QDockWidget* heatmapDock() const { return m_heatmapDock; }
    QDockWidget* parametersDock() const { return m_parametersDock; }
    QDockWidget* segmentsDock() const { return m_segmentsDock; }
    QDockWidget* groundTruthDock() const { return m_groundTruthDock; }
    const SegmentOverlay& overlay() const { return m_overlay; }
    /// The automatic run behind the cuts shown (null before the first); a declined run is
    /// never it, and undo brings back the run of the cuts it restores.
    std::shared_ptr<const SegmentationOutput> lastOutput() const;
    bool isModified() const;

signals:
    /// A segmentation result reached the document and every view (after the user answered
    /// any question about hand edits).
    void segmentationApplied(quint64 jobId);
    void segmentationFailed(quint64 jobId, const QString& message);
    void exportFinished(const motioncuts::ExportReport& report);
    void clipOpened(const QString& path);
    /// Opening `path` failed; `message` names file and line for reader errors.
    void clipOpenFailed(const QString& path, const QString& message);

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void buildActions();
    void buildMenus();
    void buildDocks();
    void applyDefaultLayout();
    QWidget* buildTransport();
    void connectParts();
    void restoreSettings();
    void saveSettings();

    struct PendingOpen;
    bool startOpen(const QString& amcPath, const QString& asfPath, std::unique_ptr<PendingOpen> pending);
    void onClipLoaded(quint64 jobId, const QString& amcPath, std::shared_ptr<const Clip> clip);
    void onClipLoadFailed(quint64 jobId, const QString& amcPath, const QString& text, const QString& details);
    void installClip(std::shared_ptr<const Clip> clip, const QString& amcPath);
    void applyProject(const PendingOpen& pending);
    void loadGroundTruthNow(const QString& path);
    void updateKSuggestion();

    void requestSegmentation();
    void applyOutput(const SegmentationOutput& output);
    void showRun();
    void onDocumentChanged();
    void updateOverlay();
    void updateActions();
    void updateWindowTitle();
    void onFrameChanged(int frame);
    void selectSegment(int segment);
    int currentSegment() const;
    void seekToPreviousCut();
    void seekToNextCut();
    void addCutAtPlayhead();
    void deleteCurrentCut();
    void mergeSelected();
    void renameCurrent();
    void updateLoopRange();
    bool maybeSave();
    void openClipDialog();
    void openProjectDialog();
    void openGroundTruthDialog();
    bool saveProjectDialog();
    void exportDialog();
    void showShortcuts();
    void showAbout();
    void showError(const QString& title, const QString& text, const QString& details = {});

    Options m_options;
    std::unique_ptr<UserDialogs> m_defaultDialogs;
    UserDialogs* m_dialogs = nullptr;

    std::shared_ptr<const Clip> m_clip;
    QString m_clipPath;
    QString m_projectPath;
    std::unique_ptr<PendingOpen> m_pending; ///< the newest open request still reading
    bool m_kSetByHand = false;
    bool m_firstResultForClip = true;
    bool m_keepDocumentOnNextResult = false; ///< a project's saved cuts win over the next run
    int m_currentSegment = 0;

    SegmentationWorker* m_worker = nullptr;
    ClipLoadWorker* m_loader = nullptr;
    CutDocument* m_document = nullptr;
    QUndoStack* m_undo = nullptr;
    CutDragController* m_drags = nullptr;
    PlaybackController* m_playback = nullptr;
    SegmentExporter* m_exporter = nullptr;
    SegmentOverlay m_overlay;

    ParameterPanel* m_parameters = nullptr;
    SimilarityPlot* m_plot = nullptr;
    MsgHeatmap* m_heatmap = nullptr;
    SkeletonView* m_skeleton = nullptr;
    TimelineWidget* m_timeline = nullptr;
    SegmentListModel* m_segmentModel = nullptr;
    SegmentListView* m_segmentList = nullptr;
    GroundTruthPanel* m_groundTruth = nullptr;
    RecentFiles* m_recent = nullptr;

    QWidget* m_playbackPane = nullptr; ///< skeleton, transport bar and timeline
    QDockWidget* m_playbackDock = nullptr;
    QDockWidget* m_plotDock = nullptr;
    QDockWidget* m_heatmapDock = nullptr;
    QDockWidget* m_parametersDock = nullptr;
    QDockWidget* m_segmentsDock = nullptr;
    QDockWidget* m_groundTruthDock = nullptr;

    QLabel* m_frameLabel = nullptr;
    SegmentCountLabel* m_jobLabel = nullptr;
    QProgressBar* m_progress = nullptr;
    QLabel* m_loadLabel = nullptr;
    QProgressBar* m_loadBusy = nullptr;
    QComboBox* m_speed = nullptr;
    QToolButton* m_playButton = nullptr;

    QAction* m_openAction = nullptr;
    QAction* m_openProjectAction = nullptr;
    QAction* m_saveAction = nullptr;
    QAction* m_saveAsAction = nullptr;
    QAction* m_groundTruthAction = nullptr;
    QAction* m_exportAction = nullptr;
    QAction* m_quitAction = nullptr;
    QAction* m_undoAction = nullptr;
    QAction* m_redoAction = nullptr;
    QAction* m_addCutAction = nullptr;
    QAction* m_deleteCutAction = nullptr;
    QAction* m_mergeAction = nullptr;
    QAction* m_renameAction = nullptr;
    QAction* m_rerunAction = nullptr;
    QAction* m_playAction = nullptr;
    QAction* m_stepBackAction = nullptr;
    QAction* m_stepForwardAction = nullptr;
    QAction* m_previousCutAction = nullptr;
    QAction* m_nextCutAction = nullptr;
    QAction* m_loopAction = nullptr;
    QAction* m_fasterAction = nullptr;
    QAction* m_slowerAction = nullptr;
    QAction* m_logScaleAction = nullptr;
    QAction* m_followRootAction = nullptr;
    QAction* m_resetLayoutAction = nullptr;
    QMenu* m_recentMenu = nullptr;
    QMenu* m_viewMenu = nullptr;
};

} // namespace motioncuts
