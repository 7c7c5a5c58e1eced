// SPDX-License-Identifier: MIT
#pragma once

#include "ui/views/segment_overlay.h"

#include <QMainWindow>
#include <QString>

#include <memory>
#include <vector>

class QDockWidget;
class QUndoGroup;
class QLabel;
class QProgressBar;

namespace motioncuts {

class CutDragController;
class EditorActions;
class EditorSession;
class GroundTruthPanel;
class LibraryDocument;
class LibraryLink;
class LibraryPane;
class LibraryWorkflow;
class MsgHeatmap;
class ParameterPanel;
class PlaybackController;
class RecentFiles;
class SegmentCountLabel;
class SegmentListModel;
class SegmentListView;
class SessionRecovery;
class SimilarityPlot;
class SkeletonView;
class TimelineWidget;
class TransportBar;
class UserDialogs;

/// The MotionCuts editor window (the paper's Fig. 8 grown into an editor): a view of one
/// EditorSession. It lays out the panes, maps actions and view gestures onto session
/// operations and keeps only view state of its own (playhead, current segment, layout).
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    struct Options {
        bool restoreSettings = true;    ///< restore window layout and view settings
        UserDialogs* dialogs = nullptr; ///< message boxes and file pickers; not owned (null: real dialogs)
        /// Where crash-recovery copies go (RecoveryStore::defaultFolder() for the editor);
        /// empty: no crash recovery.
        QString recoveryFolder;
    };

    explicit MainWindow(QWidget* parent = nullptr);
    explicit MainWindow(const Options& options, QWidget* parent = nullptr);
    ~MainWindow() override;

    EditorSession* session() const { return m_session; }
    /// Offers the unsaved sessions of editors that crashed and restores the one chosen.
    /// Returns whether one is being restored (false without crash recovery).
    bool offerRecovery();
    SessionRecovery* recovery() const { return m_recovery; }
    /// Opens `folder` as the clip library (its pane appears; clips segment in the background).
    bool openLibrary(const QString& folder);
    LibraryDocument* library() const { return m_library; }
    LibraryPane* libraryPane() const { return m_libraryPane; }
    LibraryWorkflow* libraryWorkflow() const { return m_libraryWorkflow; }
    QDockWidget* libraryDock() const { return m_libraryDock; }
    /// Undo and Redo act on its active stack: the library's while its pane has the focus.
    QUndoGroup* undoGroup() const { return m_undoGroup; }

    /// Puts every pane back where a fresh install has it.
    void resetLayout();
    /// The segments the list has selected (an export of "only the selected segments").
    std::vector<int> selectedSegments() const;
    /// The segment under the playhead.
    int currentSegment() const { return m_currentSegment; }

    // The parts, for tests, the screenshot mode and the benchmark.
    EditorActions* editorActions() const { return m_actions; }
    ParameterPanel* parameterPanel() const { return m_parameters; }
    GroundTruthPanel* groundTruthPanel() const { return m_groundTruth; }
    SimilarityPlot* similarityPlot() const { return m_plot; }
    MsgHeatmap* heatmap() const { return m_heatmap; }
    SkeletonView* skeletonView() const { return m_skeleton; }
    TimelineWidget* timeline() const { return m_timeline; }
    TransportBar* transport() const { return m_transport; }
    SegmentListModel* segmentModel() const { return m_segmentModel; }
    SegmentListView* segmentList() const { return m_segmentList; }
    PlaybackController* playback() const { return m_playback; }
    RecentFiles* recentFiles() const { return m_recent; }
    QDockWidget* playbackDock() const { return m_playbackDock; }
    QDockWidget* similarityDock() const { return m_plotDock; }
    QDockWidget* heatmapDock() const { return m_heatmapDock; }
    QDockWidget* parametersDock() const { return m_parametersDock; }
    QDockWidget* segmentsDock() const { return m_segmentsDock; }
    QDockWidget* groundTruthDock() const { return m_groundTruthDock; }
    const SegmentOverlay& overlay() const { return m_overlay; }

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void buildDocks();
    void applyDefaultLayout();
    void buildStatusBar();
    void connectSession();
    void connectActions();
    void connectViews();
    void connectLibrary();
    void restoreSettings();
    void saveSettings();

    void onClipChanged();
    void showRun();
    void updateOverlay();
    void updateActions();
    void updateWindowTitle();
    void onFrameChanged(int frame);
    void selectSegment(int segment);
    void seekToPreviousCut();
    void seekToNextCut();
    void deleteCurrentCut();
    void mergeSelected();
    void renameCurrent();
    void nudgeCurrentCut(int frames);
    void updateLoopRange();
    void openClipDialog();
    void openProjectDialog();
    void openGroundTruthDialog();
    void exportDialog();
    void showShortcuts();
    void showAbout();
    void showStatus(const QString& text);

    Options m_options;
    std::unique_ptr<UserDialogs> m_defaultDialogs;
    UserDialogs* m_dialogs = nullptr;
    EditorSession* m_session = nullptr;
    EditorActions* m_actions = nullptr;
    SessionRecovery* m_recovery = nullptr;
    QUndoGroup* m_undoGroup = nullptr;
    LibraryDocument* m_library = nullptr;
    LibraryPane* m_libraryPane = nullptr;
    LibraryLink* m_libraryLink = nullptr;
    LibraryWorkflow* m_libraryWorkflow = nullptr;
    QDockWidget* m_libraryDock = nullptr;
    int m_currentSegment = 0;

    CutDragController* m_drags = nullptr;
    PlaybackController* m_playback = nullptr;
    SegmentOverlay m_overlay;

    ParameterPanel* m_parameters = nullptr;
    SimilarityPlot* m_plot = nullptr;
    MsgHeatmap* m_heatmap = nullptr;
    SkeletonView* m_skeleton = nullptr;
    TimelineWidget* m_timeline = nullptr;
    TransportBar* m_transport = nullptr;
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

    SegmentCountLabel* m_jobLabel = nullptr;
    QProgressBar* m_progress = nullptr;
    QLabel* m_loadLabel = nullptr;
    QProgressBar* m_loadBusy = nullptr;
};

} // namespace motioncuts
