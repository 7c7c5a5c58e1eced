// SPDX-License-Identifier: MIT
#include "ui/main_window.h"

#include "core/engine/result_export.h"
#include "core/io/clip_loader.h"
#include "core/io/parse_error.h"
#include "ui/add_cut_command.h"
#include "ui/clip_load_worker.h"
#include "ui/cut_document.h"
#include "ui/cut_drag_controller.h"
#include "ui/error_dialog.h"
#include "ui/export_dialog.h"
#include "ui/export_folder.h"
#include "ui/ground_truth_panel.h"
#include "ui/merge_segments_command.h"
#include "ui/metatypes.h"
#include "ui/msg_heatmap.h"
#include "ui/pane_scroll_area.h"
#include "ui/parameter_panel.h"
#include "ui/playback_controller.h"
#include "ui/project_file.h"
#include "ui/recent_files.h"
#include "ui/remove_cut_command.h"
#include "ui/rename_segment_command.h"
#include "ui/replace_cuts_command.h"
#include "ui/segment_exporter.h"
#include "ui/segment_list_model.h"
#include "ui/segment_count_label.h"
#include "ui/segment_list_view.h"
#include "ui/segmentation_worker.h"
#include "ui/similarity_plot.h"
#include "ui/skeleton_view.h"
#include "ui/spin_box_focus_guard.h"
#include "ui/timeline_widget.h"
#include "ui/user_dialogs.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QFontDatabase>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QProgressDialog>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QTableView>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>
#include <climits>
#include <cmath>

namespace motioncuts {

namespace {

constexpr int StatusTimeout = 6000;
/// Version of the saved dock layout; bumped when the set of panes changes (2: playback
/// became a dock; 3: all panes nested in one area), so an older layout is ignored instead of
/// leaving a pane nowhere.
constexpr int LayoutVersion = 3;

QString frameTime(int frame, int firstFrame, double fps)
{
    const double seconds = (frame - firstFrame) / fps;
    const int minutes = int(seconds / 60.0);
    return QStringLiteral("%1:%2").arg(minutes).arg(seconds - minutes * 60.0, 5, 'f', 2, QLatin1Char('0'));
}

/// Trial name as used by the CMU ground-truth tables: the clip file's stem ("86_01").
QString trialOf(const QString& clipPath)
{
    return QFileInfo(clipPath).completeBaseName();
}

CutState stateFromResult(const SegmentationResult& result)
{
    CutState state;
    state.cuts = result.cuts;
    state.labels = result.labels;
    state.labels.resize(size_t(state.segmentCount()), 0);
    for (int label : state.labels)
        state.names.append(CutDocument::defaultName(label));
    return state;
}

} // namespace

/// An open request whose clip is still being read, and what to apply once it is ready.
struct MainWindow::PendingOpen {
    quint64 jobId = 0;
    int undoIndex = 0;              ///< undo position of the old clip when the request was made
    QStringList groundTruthPaths;   ///< asked for while reading; they belong to the new clip
    std::optional<ProjectFile> project;
    QString projectPath;
};

MainWindow::MainWindow(QWidget* parent)
    : MainWindow(Options{}, parent)
{
}

MainWindow::MainWindow(const Options& options, QWidget* parent)
    : QMainWindow(parent)
    , m_options(options)
{
    registerMetatypes();
    if (!m_options.dialogs)
        m_defaultDialogs = std::make_unique<UserDialogs>();
    m_dialogs = m_options.dialogs ? m_options.dialogs : m_defaultDialogs.get();

    setObjectName(QStringLiteral("MainWindow"));
    setWindowIcon(QIcon(QStringLiteral(":/motioncuts/icons/motioncuts.svg")));
    setAcceptDrops(true);
    setDockNestingEnabled(true);

    m_worker = new SegmentationWorker(this);
    m_loader = new ClipLoadWorker(this);
    m_document = new CutDocument(this);
    m_undo = new QUndoStack(this);
    m_drags = new CutDragController(m_document, m_undo, this);
    m_playback = new PlaybackController(this);
    m_exporter = new SegmentExporter(this);

    m_parameters = new ParameterPanel;
    m_plot = new SimilarityPlot;
    m_heatmap = new MsgHeatmap;
    m_skeleton = new SkeletonView;
    m_skeleton->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding); // takes the window's extra room
    m_timeline = new TimelineWidget;
    m_segmentModel = new SegmentListModel(m_document, this);
    m_segmentModel->setRenameHandler([this](int segment, const QString& name) {
        m_undo->push(new RenameSegmentCommand(m_document, segment, name));
    });
    m_segmentList = new SegmentListView(m_segmentModel);
    m_groundTruth = new GroundTruthPanel;

    buildActions();
    buildMenus();

    // Playback is a dock like every other pane, so there is no central widget: the docks
    // share the whole window and any of them can be moved, floated or closed.
    m_playbackPane = new QWidget;
    auto* playbackLayout = new QVBoxLayout(m_playbackPane);
    playbackLayout->setContentsMargins(0, 0, 0, 0);
    playbackLayout->setSpacing(0);
    playbackLayout->addWidget(m_skeleton, 1);
    playbackLayout->addWidget(buildTransport());
    playbackLayout->addWidget(m_timeline);
    buildDocks();

    m_progress = new QProgressBar;
    m_progress->setRange(0, 100);
    m_progress->setMaximumWidth(160);
    m_progress->setMaximumHeight(14);
    m_progress->setTextVisible(false);
    m_progress->hide();
    m_jobLabel = new SegmentCountLabel(m_document);
    m_loadLabel = new QLabel;
    m_loadLabel->hide();
    m_loadBusy = new QProgressBar;
    m_loadBusy->setRange(0, 0); // busy: the readers report no progress
    m_loadBusy->setMaximumWidth(100);
    m_loadBusy->setMaximumHeight(14);
    m_loadBusy->setTextVisible(false);
    m_loadBusy->hide();
    statusBar()->addPermanentWidget(m_loadLabel);
    statusBar()->addPermanentWidget(m_loadBusy);
    statusBar()->addPermanentWidget(m_jobLabel);
    statusBar()->addPermanentWidget(m_progress);

    connectParts();
    m_parameters->setParams(SegmentationParams{});
    if (m_options.restoreSettings)
        restoreSettings();
    onDocumentChanged();
    updateActions();
    updateWindowTitle();
    statusBar()->showMessage(tr("Open an AMC or BVH clip (Ctrl+O) or drop one on the window."));
}

MainWindow::~MainWindow()
{
    m_loader->cancel();
    m_loader->waitForIdle();
    m_worker->cancel();
    m_worker->waitForIdle();
    // QObject deletes children after ~MainWindow has run; the undo stack's clear() then
    // emits indexChanged into slots of a window that no longer exists (UBSan caught it).
    m_undo->disconnect(this);
}

// ---------------------------------------------------------------------------------------
// Construction

void MainWindow::buildActions()
{
    auto make = [this](const QString& text, const QKeySequence& key, const QString& tip) {
        auto* action = new QAction(text, this);
        if (!key.isEmpty())
            action->setShortcut(key);
        action->setStatusTip(tip);
        action->setToolTip(key.isEmpty() ? tip : QStringLiteral("%1 (%2)").arg(tip, key.toString(QKeySequence::NativeText)));
        addAction(action); // shortcuts work even while the menu bar is hidden
        return action;
    };
    m_openAction = make(tr("&Open Clip…"), QKeySequence::Open, tr("Open an Acclaim AMC motion (its ASF is found beside it) or a BVH file"));
    m_openProjectAction = make(tr("Open &Project…"), QKeySequence(tr("Ctrl+Shift+O")), tr("Open a saved MotionCuts project"));
    m_saveAction = make(tr("&Save Project"), QKeySequence::Save, tr("Save clip, parameters and edited cuts as a project"));
    m_saveAsAction = make(tr("Save Project &As…"), QKeySequence::SaveAs, tr("Save the project under a new name"));
    m_groundTruthAction = make(tr("Load &Ground Truth…"), QKeySequence(tr("Ctrl+G")), tr("Load a human segmentation to score the cuts against"));
    m_exportAction = make(tr("&Export Segments…"), QKeySequence(tr("Ctrl+E")), tr("Write segments as AMC/BVH and the cut list as CSV/JSON/Audacity labels"));
    m_quitAction = make(tr("&Quit"), QKeySequence::Quit, tr("Quit MotionCuts"));

    m_undoAction = m_undo->createUndoAction(this, tr("&Undo"));
    m_undoAction->setShortcut(QKeySequence::Undo);
    m_redoAction = m_undo->createRedoAction(this, tr("&Redo"));
    // The platform's Redo keys, plus Ctrl+Shift+Z and Ctrl+Y where it lacks them: each key
    // once (Linux's Redo already is Ctrl+Shift+Z; listing it twice makes the shortcut
    // ambiguous, and Qt then triggers nothing).
    QList<QKeySequence> redoKeys = QKeySequence::keyBindings(QKeySequence::Redo);
    for (const QKeySequence& key : {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)})
        if (!redoKeys.contains(key))
            redoKeys << key;
    m_redoAction->setShortcuts(redoKeys);
    addAction(m_undoAction);
    addAction(m_redoAction);
    m_addCutAction = make(tr("&Add Cut at Playhead"), QKeySequence(tr("C")), tr("Split the segment under the playhead"));
    m_deleteCutAction = make(tr("&Delete Cut"), QKeySequence::Delete, tr("Remove the cut that starts the current segment"));
    m_mergeAction = make(tr("&Merge Segments"), QKeySequence(tr("M")), tr("Merge the selected segments (or the current one with the next)"));
    m_renameAction = make(tr("Re&name Segment"), QKeySequence(tr("F2")), tr("Edit the current segment's label"));
    m_rerunAction = make(tr("Re-run &Segmentation"), QKeySequence(tr("F5")), tr("Segment again with the current parameters"));

    m_playAction = make(tr("&Play"), QKeySequence(tr("Space")), tr("Play or pause"));
    m_stepBackAction = make(tr("Step &Back"), QKeySequence(tr("Left")), tr("One frame back"));
    m_stepForwardAction = make(tr("Step &Forward"), QKeySequence(tr("Right")), tr("One frame forward"));
    m_previousCutAction = make(tr("P&revious Cut"), QKeySequence(tr("[")), tr("Jump to the previous cut"));
    m_nextCutAction = make(tr("&Next Cut"), QKeySequence(tr("]")), tr("Jump to the next cut"));
    m_loopAction = make(tr("&Loop Segment"), QKeySequence(tr("L")), tr("Loop playback inside the current segment"));
    m_loopAction->setCheckable(true);
    m_fasterAction = make(tr("Fas&ter"), QKeySequence(tr("Ctrl+Up")), tr("Double the playback speed (up to 4x)"));
    m_slowerAction = make(tr("Slo&wer"), QKeySequence(tr("Ctrl+Down")), tr("Halve the playback speed (down to 0.25x)"));

    m_logScaleAction = make(tr("&Logarithmic Heatmap"), {}, tr("Show the MSG weights on a log scale"));
    m_logScaleAction->setCheckable(true);
    m_followRootAction = make(tr("&Follow Root"), QKeySequence(tr("F")), tr("Keep the camera on the skeleton's root"));
    m_followRootAction->setCheckable(true);
    m_followRootAction->setChecked(true);
    m_resetLayoutAction = make(tr("&Reset Layout"), {}, tr("Put every pane back where it starts"));
}

void MainWindow::buildMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(m_openAction);
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    m_recent = new RecentFiles(m_recentMenu, this);
    file->addAction(m_openProjectAction);
    file->addSeparator();
    file->addAction(m_saveAction);
    file->addAction(m_saveAsAction);
    file->addSeparator();
    file->addAction(m_groundTruthAction);
    file->addAction(m_exportAction);
    file->addSeparator();
    file->addAction(m_quitAction);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->addAction(m_undoAction);
    edit->addAction(m_redoAction);
    edit->addSeparator();
    edit->addAction(m_addCutAction);
    edit->addAction(m_deleteCutAction);
    edit->addAction(m_mergeAction);
    edit->addAction(m_renameAction);
    edit->addSeparator();
    edit->addAction(m_rerunAction);

    QMenu* playback = menuBar()->addMenu(tr("&Playback"));
    playback->addAction(m_playAction);
    playback->addAction(m_stepBackAction);
    playback->addAction(m_stepForwardAction);
    playback->addAction(m_previousCutAction);
    playback->addAction(m_nextCutAction);
    playback->addSeparator();
    playback->addAction(m_loopAction);
    playback->addAction(m_fasterAction);
    playback->addAction(m_slowerAction);

    m_viewMenu = menuBar()->addMenu(tr("&View"));
    m_viewMenu->addAction(m_logScaleAction);
    m_viewMenu->addAction(m_followRootAction);
    m_viewMenu->addSeparator();
    m_viewMenu->addAction(m_resetLayoutAction);
    m_viewMenu->addSeparator();

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&Keyboard Shortcuts"), this, &MainWindow::showShortcuts);
    help->addAction(tr("&About MotionCuts"), this, &MainWindow::showAbout);

    QToolBar* tools = addToolBar(tr("Main"));
    tools->setObjectName(QStringLiteral("MainToolBar"));
    tools->setMovable(false);
    tools->setToolButtonStyle(Qt::ToolButtonTextOnly);
    tools->addAction(m_openAction);
    tools->addAction(m_groundTruthAction);
    tools->addAction(m_saveAction);
    tools->addAction(m_exportAction);
    tools->addSeparator();
    tools->addAction(m_undoAction);
    tools->addAction(m_redoAction);
    tools->addSeparator();
    tools->addAction(m_addCutAction);
    tools->addAction(m_mergeAction);
    tools->addAction(m_deleteCutAction);
    tools->addSeparator();
    tools->addAction(m_rerunAction);
    m_openAction->setIconText(tr("Open"));
    m_groundTruthAction->setIconText(tr("Ground Truth"));
    m_saveAction->setIconText(tr("Save"));
    m_exportAction->setIconText(tr("Export"));
    m_addCutAction->setIconText(tr("Add Cut"));
    m_mergeAction->setIconText(tr("Merge"));
    m_deleteCutAction->setIconText(tr("Delete Cut"));
    m_rerunAction->setIconText(tr("Re-run"));
}

void MainWindow::buildDocks()
{
    // Typing a value into a pane must not keep Space and the arrows from the transport.
    auto* focusGuard = new SpinBoxFocusGuard(m_timeline, this);
    auto dock = [this, focusGuard](const QString& title, const QString& name, QWidget* widget) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name); // saveState() keys the layout by object name
        d->setWidget(widget);
        focusGuard->watch(d);
        d->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable | QDockWidget::DockWidgetClosable);
        m_viewMenu->addAction(d->toggleViewAction());
        return d;
    };
    m_playbackDock = dock(tr("Skeleton Playback"), QStringLiteral("PlaybackDock"), m_playbackPane);
    m_plotDock = dock(tr("Neighbour Similarity"), QStringLiteral("SimilarityDock"), m_plot);
    m_parametersDock = dock(tr("Parameters"), QStringLiteral("ParametersDock"), new PaneScrollArea(m_parameters));
    m_groundTruthDock = dock(tr("Ground Truth"), QStringLiteral("GroundTruthDock"), new PaneScrollArea(m_groundTruth));
    m_heatmapDock = dock(tr("Motion Similarity Graph"), QStringLiteral("HeatmapDock"), m_heatmap);
    m_segmentsDock = dock(tr("Segments"), QStringLiteral("SegmentsDock"), m_segmentList);
    applyDefaultLayout();

    m_segmentList->addToolActions({m_addCutAction, m_mergeAction, m_deleteCutAction, m_renameAction});
}

void MainWindow::applyDefaultLayout()
{
    // The plot spans the top; below it: parameters and ground truth | playback | heatmap and
    // segments. All of it is one nested dock area: with no central widget, QMainWindow gives
    // a window's extra height to its top area (the plot), while inside an area it goes to
    // the pane that expands, the skeleton view.
    const QList<QDockWidget*> docks{m_plotDock, m_parametersDock, m_groundTruthDock, m_playbackDock, m_heatmapDock, m_segmentsDock};
    for (QDockWidget* d : docks) {
        d->setFloating(false);
        removeDockWidget(d);
    }
    addDockWidget(Qt::LeftDockWidgetArea, m_plotDock);
    splitDockWidget(m_plotDock, m_parametersDock, Qt::Vertical);
    splitDockWidget(m_parametersDock, m_playbackDock, Qt::Horizontal);
    splitDockWidget(m_playbackDock, m_heatmapDock, Qt::Horizontal);
    splitDockWidget(m_parametersDock, m_groundTruthDock, Qt::Vertical);
    splitDockWidget(m_heatmapDock, m_segmentsDock, Qt::Vertical);
    for (QDockWidget* d : docks)
        d->show();
    const int side = 330, heatmap = 440;
    const int playback = std::max(400, width() - side - heatmap);
    resizeDocks({m_parametersDock, m_playbackDock, m_heatmapDock}, {side, playback, heatmap}, Qt::Horizontal);
    resizeDocks({m_plotDock, m_playbackDock}, {230, std::max(300, height() - 230)}, Qt::Vertical);
    resizeDocks({m_heatmapDock, m_segmentsDock}, {420, 260}, Qt::Vertical);
    resizeDocks({m_parametersDock, m_groundTruthDock}, {420, 260}, Qt::Vertical);
}

void MainWindow::resetLayout()
{
    applyDefaultLayout();
}

QWidget* MainWindow::buildTransport()
{
    auto* bar = new QWidget;
    bar->setAutoFillBackground(true);
    auto* layout = new QHBoxLayout(bar);
    layout->setContentsMargins(8, 4, 8, 0);
    auto button = [layout, bar](QAction* action, QStyle::StandardPixmap icon) {
        auto* b = new QToolButton;
        if (icon != QStyle::SP_CustomBase)
            action->setIcon(bar->style()->standardIcon(icon));
        b->setDefaultAction(action);
        b->setToolButtonStyle(icon != QStyle::SP_CustomBase ? Qt::ToolButtonIconOnly : Qt::ToolButtonTextOnly);
        b->setAutoRaise(true);
        b->setMinimumWidth(32);
        layout->addWidget(b);
        return b;
    };
    button(m_previousCutAction, QStyle::SP_MediaSkipBackward);
    button(m_stepBackAction, QStyle::SP_MediaSeekBackward);
    m_playButton = button(m_playAction, QStyle::SP_MediaPlay);
    button(m_stepForwardAction, QStyle::SP_MediaSeekForward);
    button(m_nextCutAction, QStyle::SP_MediaSkipForward);
    m_loopAction->setIconText(tr("Loop"));
    button(m_loopAction, QStyle::SP_CustomBase);
    layout->addSpacing(8);
    // No "Speed:" label: the "1×" says what it is, and the bar must fit beside 1024-pixel-wide
    // side panes with the frame counter in full.
    m_speed = new QComboBox;
    for (double s : {0.25, 0.5, 1.0, 2.0, 4.0})
        m_speed->addItem(QStringLiteral("%1×").arg(s), s);
    m_speed->setCurrentIndex(2);
    m_speed->setToolTip(tr("Playback speed relative to the clip's capture rate"));
    m_speed->setAccessibleName(tr("Playback speed"));
    layout->addWidget(m_speed);
    layout->addStretch(1);
    m_frameLabel = new QLabel;
    m_frameLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    QFont mono = QFontDatabase::systemFont(QFontDatabase::FixedFont);
    m_frameLabel->setFont(mono);
    layout->addWidget(m_frameLabel);
    return bar;
}

void MainWindow::connectParts()
{
    // Files.
    connect(m_openAction, &QAction::triggered, this, &MainWindow::openClipDialog);
    connect(m_openProjectAction, &QAction::triggered, this, &MainWindow::openProjectDialog);
    connect(m_saveAction, &QAction::triggered, this, [this] {
        if (m_projectPath.isEmpty())
            saveProjectDialog();
        else
            saveProject(m_projectPath);
    });
    connect(m_saveAsAction, &QAction::triggered, this, &MainWindow::saveProjectDialog);
    connect(m_groundTruthAction, &QAction::triggered, this, &MainWindow::openGroundTruthDialog);
    connect(m_exportAction, &QAction::triggered, this, &MainWindow::exportDialog);
    connect(m_quitAction, &QAction::triggered, this, &QWidget::close);
    connect(m_recent, &RecentFiles::openRequested, this, [this](const QString& path) {
        if (!QFileInfo::exists(path)) {
            showError(tr("File not found"), tr("%1 no longer exists; it was removed from the recent files.").arg(QDir::toNativeSeparators(path)));
            m_recent->remove(path);
            return;
        }
        openAny(path);
    });

    connect(m_loader, &ClipLoadWorker::loaded, this, &MainWindow::onClipLoaded);
    connect(m_loader, &ClipLoadWorker::failed, this, &MainWindow::onClipLoadFailed);
    connect(m_loader, &ClipLoadWorker::busyChanged, this, [this](bool busy) {
        m_loadBusy->setVisible(busy);
        m_loadLabel->setVisible(busy);
    });

    // Segmentation.
    connect(m_parameters, &ParameterPanel::paramsChanged, this, [this] {
        updateKSuggestion();
        requestSegmentation();
    });
    connect(m_parameters, &ParameterPanel::kChangedByUser, this, [this] {
        m_kSetByHand = true;
        updateKSuggestion();
    });
    connect(m_groundTruth, &GroundTruthPanel::useKRequested, this, &MainWindow::useGroundTruthK);
    connect(m_rerunAction, &QAction::triggered, this, &MainWindow::requestSegmentation);
    connect(m_worker, &SegmentationWorker::started, this, [this](quint64 jobId) {
        if (jobId != m_worker->latestJobId())
            return;
        m_progress->setValue(0);
        m_progress->show();
        m_jobLabel->setBusy(true);
    });
    connect(m_worker, &SegmentationWorker::progress, this, [this](quint64, double fraction) {
        m_progress->setValue(int(std::lround(fraction * 100.0)));
    });
    connect(m_worker, &SegmentationWorker::resultReady, this, &MainWindow::applyOutput);
    connect(m_worker, &SegmentationWorker::failed, this, [this](quint64 jobId, const QString& message) {
        m_progress->hide();
        m_jobLabel->showFailed();
        statusBar()->showMessage(message, StatusTimeout * 2);
        m_parameters->showRunSummary(m_parameters->params(), NAN, 0.0, message);
        emit segmentationFailed(jobId, message);
    });

    // Editing.
    connect(m_document, &CutDocument::changed, this, &MainWindow::onDocumentChanged);
    connect(m_document, &CutDocument::runChanged, this, &MainWindow::showRun);
    connect(m_undo, &QUndoStack::cleanChanged, this, &MainWindow::updateWindowTitle);
    connect(m_undo, &QUndoStack::indexChanged, this, &MainWindow::updateActions);
    connect(m_addCutAction, &QAction::triggered, this, &MainWindow::addCutAtPlayhead);
    connect(m_deleteCutAction, &QAction::triggered, this, &MainWindow::deleteCurrentCut);
    connect(m_mergeAction, &QAction::triggered, this, &MainWindow::mergeSelected);
    connect(m_renameAction, &QAction::triggered, this, &MainWindow::renameCurrent);
    m_drags->attach(m_plot);
    m_drags->attach(m_timeline);
    auto seekToCut = [this](int cut) { m_playback->seek(m_document->cuts()[size_t(cut)]); };
    connect(m_plot, &SimilarityPlot::cutClicked, this, seekToCut);
    connect(m_timeline, &TimelineWidget::cutClicked, this, seekToCut);
    connect(m_plot, &SimilarityPlot::seekRequested, m_playback, &PlaybackController::seek);
    connect(m_timeline, &TimelineWidget::seekRequested, m_playback, &PlaybackController::seek);
    connect(m_heatmap, &MsgHeatmap::seekRequested, m_playback, &PlaybackController::seek);
    connect(m_heatmap, &MsgHeatmap::hovered, this, [this](int i, int j, double value) {
        statusBar()->showMessage(tr("W(frame %1, frame %2) = %3").arg(i).arg(j).arg(value, 0, 'g', 4), 3000);
    });
    connect(m_segmentList, &SegmentListView::currentSegmentChanged, this, &MainWindow::selectSegment);
    connect(m_segmentList, &SegmentListView::selectionChanged, this, &MainWindow::updateActions);
    connect(m_groundTruth, &GroundTruthPanel::evaluationChanged, this, &MainWindow::updateOverlay);

    // Playback.
    connect(m_playAction, &QAction::triggered, m_playback, &PlaybackController::togglePlay);
    connect(m_stepBackAction, &QAction::triggered, this, [this] { m_playback->step(-1); });
    connect(m_stepForwardAction, &QAction::triggered, this, [this] { m_playback->step(1); });
    connect(m_previousCutAction, &QAction::triggered, this, &MainWindow::seekToPreviousCut);
    connect(m_nextCutAction, &QAction::triggered, this, &MainWindow::seekToNextCut);
    connect(m_loopAction, &QAction::toggled, this, &MainWindow::updateLoopRange);
    connect(m_fasterAction, &QAction::triggered, this, [this] { m_speed->setCurrentIndex(std::min(m_speed->count() - 1, m_speed->currentIndex() + 1)); });
    connect(m_slowerAction, &QAction::triggered, this, [this] { m_speed->setCurrentIndex(std::max(0, m_speed->currentIndex() - 1)); });
    connect(m_speed, &QComboBox::currentIndexChanged, this, [this] { m_playback->setSpeed(m_speed->currentData().toDouble()); });
    connect(m_playback, &PlaybackController::frameChanged, this, &MainWindow::onFrameChanged);
    connect(m_playback, &PlaybackController::playingChanged, this, [this](bool playing) {
        m_playAction->setText(playing ? tr("&Pause") : tr("&Play"));
        m_playAction->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    });
    connect(m_logScaleAction, &QAction::toggled, m_heatmap, &MsgHeatmap::setLogScale);
    connect(m_followRootAction, &QAction::toggled, m_skeleton, &SkeletonView::setFollowRoot);
    connect(m_resetLayoutAction, &QAction::triggered, this, &MainWindow::resetLayout);

    // Export.
    connect(m_exporter, &SegmentExporter::finished, this, [this](const ExportReport& report) {
        if (report.cancelled)
            statusBar()->showMessage(tr("Export cancelled; no file was written."), StatusTimeout);
        else if (report.errors.isEmpty())
            statusBar()->showMessage(tr("Exported %n file(s).", nullptr, int(report.written.size())), StatusTimeout);
        if (!report.errors.isEmpty())
            showError(tr("Export failed"), tr("Nothing was exported: %1").arg(report.errors.join(QLatin1Char('\n'))));
        emit exportFinished(report);
    });
}

void MainWindow::restoreSettings()
{
    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    // A layout saved before playback became a dock has another version and is ignored.
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray(), LayoutVersion);
    m_groundTruth->setToleranceSeconds(settings.value(QStringLiteral("groundTruth/tolerance"), 1.0).toDouble());
    m_logScaleAction->setChecked(settings.value(QStringLiteral("view/logScale"), false).toBool());
}

void MainWindow::saveSettings()
{
    if (!m_options.restoreSettings)
        return;
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState(LayoutVersion));
    settings.setValue(QStringLiteral("groundTruth/tolerance"), m_groundTruth->toleranceSeconds());
    settings.setValue(QStringLiteral("view/logScale"), m_logScaleAction->isChecked());
}

// ---------------------------------------------------------------------------------------
// Files

bool MainWindow::openAny(const QString& path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("amc") || suffix == QLatin1String("bvh"))
        return openClip(path);
    if (suffix == QLatin1String("mcproj"))
        return openProject(path);
    if (suffix == QLatin1String("csv") || suffix == QLatin1String("txt"))
        return openGroundTruth(path);
    showError(tr("Cannot open file"), tr("%1 is not a clip (.amc, .bvh), a MotionCuts project (.mcproj) or a ground-truth table (.csv, .txt).")
                                           .arg(QFileInfo(path).fileName()));
    return false;
}

bool MainWindow::openClip(const QString& amcPath, const QString& asfPath)
{
    return startOpen(amcPath, asfPath, std::make_unique<PendingOpen>());
}

bool MainWindow::startOpen(const QString& amcPath, const QString& asfPath, std::unique_ptr<PendingOpen> pending)
{
    if (!maybeSave())
        return false;
    QString asf = asfPath;
    const bool bvh = isBvhPath(amcPath.toStdString()); // one file: hierarchy and motion
    if (asf.isEmpty() && !bvh)
        asf = QString::fromStdString(findAsfFor(amcPath.toStdString()));
    if (asf.isEmpty() && !bvh) {
        asf = m_dialogs->openFileName(this, tr("Skeleton for %1").arg(QFileInfo(amcPath).fileName()), QFileInfo(amcPath).absolutePath(),
                                      tr("Acclaim skeleton (*.asf *.ASF)"));
        if (asf.isEmpty()) {
            statusBar()->showMessage(tr("No skeleton chosen; %1 was not opened.").arg(QFileInfo(amcPath).fileName()), StatusTimeout);
            return false;
        }
    }
    // A newer request supersedes the one still reading (its ground truth belonged to it).
    pending->undoIndex = m_undo->index();
    pending->jobId = m_loader->load(QFileInfo(amcPath).absoluteFilePath(), asf);
    m_pending = std::move(pending);
    m_loadLabel->setText(tr("Opening %1…").arg(QFileInfo(amcPath).fileName()));
    statusBar()->showMessage(tr("Reading %1…").arg(QDir::toNativeSeparators(amcPath)), StatusTimeout);
    return true;
}

bool MainWindow::isOpeningClip() const
{
    return m_pending != nullptr;
}

void MainWindow::onClipLoaded(quint64 jobId, const QString& amcPath, std::shared_ptr<const Clip> clip)
{
    if (!m_pending || m_pending->jobId != jobId)
        return;
    std::unique_ptr<PendingOpen> pending = std::move(m_pending);
    // The old clip stayed editable while the new one was read: edits made meanwhile get
    // the same question the request asked.
    if (m_undo->index() != pending->undoIndex && !maybeSave()) {
        statusBar()->showMessage(tr("%1 was not opened; your edits are kept.").arg(QFileInfo(amcPath).fileName()), StatusTimeout);
        return;
    }
    try {
        m_skeleton->setClip(clip); // throws std::invalid_argument: motion does not fit skeleton
    } catch (const std::exception& error) {
        const QString text = QString::fromStdString(error.what());
        showError(tr("Cannot open %1").arg(QFileInfo(amcPath).fileName()), text);
        m_skeleton->setClip(m_clip);
        emit clipOpenFailed(amcPath, text);
        return;
    }
    installClip(std::move(clip), amcPath);
    if (pending->project)
        applyProject(*pending);
    for (const QString& path : pending->groundTruthPaths)
        loadGroundTruthNow(path);
    updateKSuggestion();
    emit clipOpened(m_clipPath);
    requestSegmentation();
}

void MainWindow::onClipLoadFailed(quint64 jobId, const QString& amcPath, const QString& text, const QString& details)
{
    if (!m_pending || m_pending->jobId != jobId)
        return;
    const std::unique_ptr<PendingOpen> pending = std::move(m_pending);
    if (!pending->groundTruthPaths.isEmpty())
        statusBar()->showMessage(tr("The ground truth for %1 was not loaded either.").arg(QFileInfo(amcPath).fileName()), StatusTimeout);
    showError(tr("Cannot open %1").arg(QFileInfo(amcPath).fileName()), text, details);
    emit clipOpenFailed(amcPath, text);
}

void MainWindow::installClip(std::shared_ptr<const Clip> clip, const QString& amcPath)
{
    m_clip = std::move(clip);
    m_clipPath = QFileInfo(amcPath).absoluteFilePath();
    m_projectPath.clear();
    m_firstResultForClip = true;
    m_keepDocumentOnNextResult = false;
    const Motion& motion = m_clip->motion;
    const int first = motion.firstFrame;
    const int last = motion.frameNumber(motion.frameCount() - 1);

    m_worker->setClip(m_clip);
    m_undo->clear();
    m_undo->setClean();
    m_document->reset(first, last); // no run yet: clears the curve and the heatmap
    m_playback->setClip(first, last, motion.fps);
    m_plot->setFrameRate(motion.fps);
    m_timeline->setFps(motion.fps);
    m_segmentModel->setFps(motion.fps);
    m_parameters->setSourceFps(motion.fps);
    m_groundTruth->setFps(motion.fps);
    // A ground truth of another trial does not apply to this clip.
    if (m_groundTruth->hasGroundTruth() && QString::fromStdString(m_groundTruth->groundTruth()->trial) != trialOf(m_clipPath))
        m_groundTruth->clear();
    m_recent->add(m_clipPath);
    updateWindowTitle();
    onFrameChanged(first);
    statusBar()->showMessage(tr("Opened %1: %2 frames at %3 fps (%4 s), skeleton %5")
                                 .arg(QFileInfo(amcPath).fileName())
                                 .arg(motion.frameCount())
                                 .arg(motion.fps, 0, 'f', 0)
                                 .arg(motion.durationSeconds(), 0, 'f', 1)
                                 .arg(QFileInfo(QString::fromStdString(m_clip->skeletonPath)).fileName()),
                             StatusTimeout);
}

bool MainWindow::openGroundTruth(const QString& path)
{
    if (m_pending) {
        // The table names a trial; it is meant for the clip being opened, not the old one.
        m_pending->groundTruthPaths << path;
        statusBar()->showMessage(tr("%1 will be loaded when the clip is open.").arg(QFileInfo(path).fileName()), StatusTimeout);
        return true;
    }
    const QString trial = m_clip ? trialOf(m_clipPath) : QString();
    try {
        m_groundTruth->load(path, trial);
    } catch (const ParseError& error) {
        showError(tr("Cannot load ground truth"), ErrorDialog::describe(error), ErrorDialog::details(error));
        return false;
    } catch (const std::exception& error) {
        showError(tr("Cannot load ground truth"), QString::fromStdString(error.what()));
        return false;
    }
    m_groundTruthDock->show();
    m_groundTruthDock->raise();
    updateKSuggestion();
    statusBar()->showMessage(tr("Ground truth %1 loaded (%n cut(s)).", nullptr, int(m_groundTruth->groundTruthCuts().size()))
                                 .arg(QFileInfo(path).fileName()),
                             StatusTimeout);
    return true;
}

void MainWindow::loadGroundTruthNow(const QString& path)
{
    openGroundTruth(path); // m_pending is clear here, so this loads
}

bool MainWindow::openProject(const QString& path)
{
    auto pending = std::make_unique<PendingOpen>();
    try {
        pending->project = ProjectFile::load(path);
    } catch (const ParseError& error) {
        showError(tr("Cannot open project"), ErrorDialog::describe(error), ErrorDialog::details(error));
        return false;
    }
    pending->projectPath = QFileInfo(path).absoluteFilePath();
    const QString clipPath = pending->project->clipPath;
    const QString asfPath = pending->project->skeletonPath;
    return startOpen(clipPath, asfPath, std::move(pending));
}

void MainWindow::applyProject(const PendingOpen& pending)
{
    const ProjectFile& project = *pending.project;
    // Parameters before the first run, so it already uses them.
    m_parameters->setParams(project.params);
    if (!project.groundTruthPath.isEmpty())
        loadGroundTruthNow(project.groundTruthPath);
    m_groundTruth->setToleranceSeconds(project.toleranceSeconds);
    if (!project.cuts.cuts.empty() || !project.cuts.names.isEmpty()) {
        try {
            m_document->setState(project.cuts);
        } catch (const std::invalid_argument& error) {
            showError(tr("Project cuts ignored"),
                      tr("The cuts saved in %1 do not fit the clip (%2); the automatic result is shown instead.")
                          .arg(QFileInfo(pending.projectPath).fileName(), QString::fromStdString(error.what())));
        }
        m_document->setHandEdited(project.handEdited);
        // The saved cuts win over the automatic run started once the clip is open.
        m_firstResultForClip = false;
        m_keepDocumentOnNextResult = true;
    }
    m_projectPath = pending.projectPath;
    m_undo->clear();
    m_undo->setClean();
    m_recent->add(m_projectPath);
    updateWindowTitle();
    statusBar()->showMessage(tr("Project %1 opened.").arg(QFileInfo(m_projectPath).fileName()), StatusTimeout);
}

bool MainWindow::saveProject(const QString& path)
{
    if (!m_clip) {
        showError(tr("Nothing to save"), tr("Open a clip first."));
        return false;
    }
    ProjectFile project;
    project.clipPath = m_clipPath;
    project.skeletonPath = QString::fromStdString(m_clip->skeletonPath);
    project.params = m_parameters->params();
    project.cuts = m_document->state();
    project.handEdited = m_document->isHandEdited();
    project.groundTruthPath = m_groundTruth->path();
    project.toleranceSeconds = m_groundTruth->toleranceSeconds();
    try {
        project.save(path);
    } catch (const std::exception& error) {
        showError(tr("Cannot save project"), QString::fromStdString(error.what()));
        return false;
    }
    m_projectPath = QFileInfo(path).absoluteFilePath();
    m_undo->setClean();
    m_recent->add(m_projectPath);
    updateWindowTitle();
    statusBar()->showMessage(tr("Saved %1.").arg(QFileInfo(path).fileName()), StatusTimeout);
    return true;
}

void MainWindow::openClipDialog()
{
    const QString dir = m_clipPath.isEmpty() ? QSettings().value(QStringLiteral("files/lastDir")).toString() : QFileInfo(m_clipPath).absolutePath();
    const QString path = m_dialogs->openFileName(this, tr("Open Clip"), dir, tr("Motion clips (*.amc *.AMC *.bvh *.BVH);;Acclaim motion (*.amc *.AMC);;BVH (*.bvh *.BVH);;All files (*)"));
    if (path.isEmpty())
        return;
    QSettings().setValue(QStringLiteral("files/lastDir"), QFileInfo(path).absolutePath());
    openClip(path);
}

void MainWindow::openProjectDialog()
{
    const QString path = m_dialogs->openFileName(this, tr("Open Project"), QFileInfo(m_projectPath).absolutePath(),
                                                 tr("MotionCuts project (*.mcproj);;All files (*)"));
    if (!path.isEmpty())
        openProject(path);
}

void MainWindow::openGroundTruthDialog()
{
    const QString dir = m_groundTruth->path().isEmpty() ? QFileInfo(m_clipPath).absolutePath() : QFileInfo(m_groundTruth->path()).absolutePath();
    const QString path = m_dialogs->openFileName(this, tr("Load Ground Truth"), dir,
                                                 tr("Ground truth (*.csv *.txt);;All files (*)"));
    if (!path.isEmpty())
        openGroundTruth(path);
}

bool MainWindow::saveProjectDialog()
{
    const QString suggestion = !m_projectPath.isEmpty() ? m_projectPath
        : QFileInfo(m_clipPath).absoluteDir().absoluteFilePath(trialOf(m_clipPath) + QStringLiteral(".mcproj"));
    QString path = m_dialogs->saveFileName(this, tr("Save Project"), suggestion, tr("MotionCuts project (*.mcproj)"));
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".mcproj");
    return saveProject(path);
}

std::shared_ptr<const SegmentationOutput> MainWindow::lastOutput() const
{
    return m_document->run();
}

bool MainWindow::isModified() const
{
    return m_clip && !m_undo->isClean();
}

bool MainWindow::maybeSave()
{
    if (!isModified())
        return true;
    switch (m_dialogs->askSaveChanges(this, tr("The cuts of %1 have unsaved changes. Save them as a project?").arg(QFileInfo(m_clipPath).fileName()))) {
    case UserDialogs::SaveChoice::Save: return m_projectPath.isEmpty() ? saveProjectDialog() : saveProject(m_projectPath);
    case UserDialogs::SaveChoice::Discard: return true;
    case UserDialogs::SaveChoice::Cancel: return false;
    }
    return false;
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    m_playback->pause();
    m_worker->cancel();
    saveSettings();
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    if (!event->mimeData()->hasUrls())
        return;
    for (const QUrl& url : event->mimeData()->urls()) {
        const QString suffix = QFileInfo(url.toLocalFile()).suffix().toLower();
        if (url.isLocalFile() && (suffix == QLatin1String("amc") || suffix == QLatin1String("bvh") || suffix == QLatin1String("mcproj") || suffix == QLatin1String("csv") || suffix == QLatin1String("txt"))) {
            event->acceptProposedAction();
            return;
        }
    }
}

void MainWindow::dropEvent(QDropEvent* event)
{
    // Clips and projects first, so a dropped clip + ground truth pair is matched to the new clip.
    QStringList paths;
    for (const QUrl& url : event->mimeData()->urls())
        if (url.isLocalFile())
            paths << url.toLocalFile();
    std::stable_sort(paths.begin(), paths.end(), [](const QString& a, const QString& b) {
        auto rank = [](const QString& p) { const QString s = QFileInfo(p).suffix().toLower(); return s == QLatin1String("amc") || s == QLatin1String("bvh") || s == QLatin1String("mcproj") ? 0 : 1; };
        return rank(a) < rank(b);
    });
    for (const QString& path : paths)
        openAny(path);
    event->acceptProposedAction();
}

// ---------------------------------------------------------------------------------------
// Segmentation

void MainWindow::setParams(const SegmentationParams& params)
{
    m_parameters->setParams(params);
    updateKSuggestion();
    requestSegmentation();
}

SegmentationParams MainWindow::params() const
{
    return m_parameters->params();
}

bool MainWindow::useGroundTruthK()
{
    if (!m_groundTruth->hasGroundTruth())
        return false;
    SegmentationParams p = m_parameters->params();
    p.k = m_groundTruth->segmentCount();
    p.autoK = false;
    statusBar()->showMessage(tr("K = %1 from the ground truth.").arg(p.k), StatusTimeout);
    // The same road as a K typed into the panel: the run's cuts replace the document through
    // an undoable command, after asking when there are hand edits.
    setParams(p);
    return true;
}

void MainWindow::updateKSuggestion()
{
    const SegmentationParams p = m_parameters->params();
    const int k = m_groundTruth->hasGroundTruth() ? m_groundTruth->segmentCount() : 0;
    const bool offer = m_clip && k >= 1 && !m_kSetByHand && (p.autoK || p.k != k);
    m_groundTruth->setSuggestedK(offer ? k : 0);
}

void MainWindow::requestSegmentation()
{
    if (!m_clip)
        return;
    m_worker->request(m_parameters->params());
    m_jobLabel->setBusy(true);
    m_progress->setValue(0);
    m_progress->show();
}

void MainWindow::applyOutput(const SegmentationOutput& output)
{
    if (output.jobId != m_worker->latestJobId())
        return; // a newer request exists; never show a stale result
    m_progress->hide();
    m_jobLabel->setBusy(false);
    auto run = std::make_shared<const SegmentationOutput>(output);
    const SegmentationResult& result = output.result;
    const CutState automatic = stateFromResult(result);
    QString message = tr("Segmented into %n segment(s).", nullptr, result.segmentCount());
    if (m_keepDocumentOnNextResult) {
        // A project was just opened: its saved cuts stay, the run only refreshes the views.
        m_keepDocumentOnNextResult = false;
        m_document->setRun(run);
    } else if (m_firstResultForClip) {
        m_firstResultForClip = false;
        m_document->setState(automatic);
        m_document->setHandEdited(false);
        m_document->setRun(run);
    } else if (automatic.cuts == m_document->cuts() && automatic.labels == m_document->state().labels) {
        m_document->setRun(run); // same cuts: nothing to undo, but the run shown is this one
    } else if (!m_document->isHandEdited()
               || m_dialogs->confirm(this, tr("Replace hand edits?"),
                                     tr("The new automatic segmentation (%n segment(s)) would replace the cuts you edited by hand. "
                                        "Replace them? (Undo brings them back.)", nullptr, result.segmentCount()))) {
        // The run travels with its cuts, so undo brings back the parameters shown with them.
        m_undo->push(new ReplaceCutsCommand(m_document, automatic, true,
                                            tr("Automatic segmentation (σ %1, K %2)").arg(result.params.sigmaFrames, 0, 'f', 0).arg(result.params.k),
                                            run));
    } else {
        // Declined: nothing of this run is shown (summary, status, export metadata).
        message = tr("Kept your hand-edited cuts; press F5 to apply the automatic result later.");
    }
    statusBar()->showMessage(message, StatusTimeout);
    emit segmentationApplied(output.jobId);
}

void MainWindow::showRun()
{
    const std::shared_ptr<const SegmentationOutput>& run = m_document->run();
    if (!run) {
        m_plot->setCurve({}, {});
        m_heatmap->setGraph(nullptr, {});
        m_parameters->clearRunSummary();
        return;
    }
    // w(k, k+1) is drawn at working frame k: one frame number per value.
    std::vector<int> curveFrames = run->workingFrameNumbers;
    curveFrames.resize(std::min(curveFrames.size(), run->neighbourSimilarity.size()));
    std::vector<float> curve = run->neighbourSimilarity;
    curve.resize(curveFrames.size());
    m_plot->setCurve(std::move(curve), std::move(curveFrames));
    m_heatmap->setGraph(run->graph, run->workingFrameNumbers);

    const SegmentationResult& result = run->result;
    QString status;
    if (result.status != SegmentationStatus::Ok)
        status = tr("Status: %1").arg(QString::fromUtf8(statusName(result.status)));
    for (const std::string& warning : result.warnings)
        status += (status.isEmpty() ? QString() : QStringLiteral("\n")) + QString::fromStdString(warning);
    // The run's parameters: automatic sigma and K show the values chosen, and after an undo
    // the panel describes the run on screen again (setParams starts no run).
    m_parameters->setParams(result.params);
    m_parameters->showRunSummary(result.params, result.ncutValue, result.seconds, status);
    updateKSuggestion();
}

// ---------------------------------------------------------------------------------------
// Document and views

void MainWindow::onDocumentChanged()
{
    m_groundTruth->setCuts(m_document->cuts()); // emits evaluationChanged -> updateOverlay
    if (m_loopAction->isChecked())
        updateLoopRange();
    updateActions();
}

void MainWindow::updateOverlay()
{
    SegmentOverlay overlay;
    overlay.firstFrame = m_document->firstFrame();
    overlay.lastFrame = m_document->lastFrame();
    overlay.cuts = m_document->cuts();
    overlay.labels = m_document->state().labels;
    overlay.groundTruthCuts = m_groundTruth->groundTruthCuts();
    overlay.cutMatched = m_groundTruth->cutMatched();
    m_currentSegment = std::clamp(m_document->segmentAt(m_playback->frame()), 0, m_document->segmentCount() - 1);
    overlay.selectedSegment = m_currentSegment;
    m_overlay = overlay;
    m_plot->setOverlay(overlay);
    m_heatmap->setOverlay(overlay);
    m_skeleton->setOverlay(overlay);
    m_timeline->setOverlay(overlay);
    m_segmentList->setCurrentSegment(m_currentSegment);
}

void MainWindow::onFrameChanged(int frame)
{
    m_plot->setPlayhead(frame);
    m_heatmap->setPlayhead(frame);
    m_skeleton->setFrame(frame);
    m_timeline->setPlayhead(frame);
    if (m_clip) {
        const Motion& motion = m_clip->motion;
        m_frameLabel->setText(tr("frame %1 / %2   %3")
                                  .arg(frame, 5)
                                  .arg(motion.frameNumber(motion.frameCount() - 1))
                                  .arg(frameTime(frame, motion.firstFrame, motion.fps)));
    }
    const int segment = std::clamp(m_document->segmentAt(frame), 0, m_document->segmentCount() - 1);
    if (segment != m_currentSegment)
        updateOverlay(); // the highlight follows the playhead from segment to segment
}

int MainWindow::currentSegment() const
{
    return m_currentSegment;
}

void MainWindow::selectSegment(int segment)
{
    if (segment < 0 || segment >= m_document->segmentCount())
        return;
    m_playback->seek(m_document->segmentFirst(segment));
    if (m_loopAction->isChecked())
        updateLoopRange();
}

void MainWindow::updateLoopRange()
{
    if (m_loopAction->isChecked()) {
        const int segment = currentSegment();
        m_playback->setLoopRange(m_document->segmentFirst(segment), m_document->segmentLast(segment));
    } else {
        m_playback->clearLoopRange();
    }
}

void MainWindow::seekToPreviousCut()
{
    const int frame = m_playback->frame();
    int target = m_document->firstFrame();
    for (int cut : m_document->cuts())
        if (cut < frame)
            target = cut;
    m_playback->seek(target);
}

void MainWindow::seekToNextCut()
{
    const int frame = m_playback->frame();
    for (int cut : m_document->cuts())
        if (cut > frame) {
            m_playback->seek(cut);
            return;
        }
    m_playback->seek(m_document->lastFrame());
}

void MainWindow::addCutAtPlayhead()
{
    const int frame = m_playback->frame();
    if (!m_document->canInsertCut(frame)) {
        statusBar()->showMessage(tr("There is already a cut at frame %1 (or it is the first frame).").arg(frame), StatusTimeout);
        return;
    }
    m_undo->push(new AddCutCommand(m_document, frame));
}

void MainWindow::deleteCurrentCut()
{
    const int segment = currentSegment();
    if (segment <= 0) {
        statusBar()->showMessage(tr("The first segment has no cut before it to delete."), StatusTimeout);
        return;
    }
    m_undo->push(new RemoveCutCommand(m_document, segment - 1));
}

void MainWindow::mergeSelected()
{
    std::vector<int> selected = m_segmentList->selectedSegments();
    int first = selected.size() >= 2 ? selected.front() : currentSegment();
    int last = selected.size() >= 2 ? selected.back() : currentSegment() + 1;
    if (last >= m_document->segmentCount()) {
        statusBar()->showMessage(tr("Select two or more segments to merge (the last segment has no next one)."), StatusTimeout);
        return;
    }
    m_undo->push(new MergeSegmentsCommand(m_document, first, last));
}

void MainWindow::renameCurrent()
{
    m_segmentsDock->show();
    m_segmentsDock->raise();
    QTableView* table = m_segmentList->table();
    const QModelIndex index = m_segmentModel->index(currentSegment(), SegmentListModel::LabelColumn);
    table->setCurrentIndex(index);
    table->edit(index);
}

void MainWindow::updateActions()
{
    const bool haveClip = m_clip != nullptr;
    for (QAction* a : {m_saveAction, m_saveAsAction, m_exportAction, m_addCutAction, m_playAction, m_stepBackAction,
                       m_stepForwardAction, m_previousCutAction, m_nextCutAction, m_loopAction, m_rerunAction, m_renameAction})
        a->setEnabled(haveClip);
    m_deleteCutAction->setEnabled(haveClip && currentSegment() > 0);
    m_mergeAction->setEnabled(haveClip && m_document->segmentCount() > 1);
}

void MainWindow::updateWindowTitle()
{
    const QString name = m_clip ? QFileInfo(m_projectPath.isEmpty() ? m_clipPath : m_projectPath).fileName() : tr("No clip");
    setWindowTitle(QStringLiteral("%1[*] — MotionCuts").arg(name));
    setWindowModified(isModified());
}

// ---------------------------------------------------------------------------------------
// Export

ExportRequest MainWindow::exportRequest(const QString& folder, bool selectedOnly) const
{
    ExportRequest request;
    request.clip = m_clip;
    request.folder = folder;
    request.baseName = trialOf(m_clipPath);
    for (int s = 0; s < m_document->segmentCount(); ++s)
        request.segments.push_back({m_document->segmentFirst(s), m_document->segmentLast(s), m_document->segmentName(s).toStdString()});
    if (selectedOnly)
        request.selected = m_segmentList->selectedSegments();
    if (m_clip) {
        // The run behind the cuts on screen: never one whose cuts the user declined.
        const auto& run = m_document->run();
        SegmentationResult result = run ? run->result : SegmentationResult{};
        if (!run)
            result.params = m_parameters->params();
        result.cuts = m_document->cuts();
        result.labels = m_document->state().labels;
        request.jsonMetadata = describeResult(result, m_clipPath.toStdString(), m_clip->motion.fps);
        request.jsonMetadata.emplace_back("hand_edited", m_document->isHandEdited() ? "true" : "false");
    }
    return request;
}

bool MainWindow::startExport(ExportRequest request)
{
    if (!m_clip || m_exporter->isRunning())
        return false;
    QStringList existing;
    for (const QString& path : SegmentExporter::plannedFiles(request))
        if (QFileInfo::exists(path))
            existing << QFileInfo(path).fileName();
    if (!existing.isEmpty()) {
        QStringList shown = existing.mid(0, 8);
        if (existing.size() > shown.size())
            shown << tr("… and %n more", nullptr, int(existing.size() - shown.size()));
        if (!m_dialogs->confirm(this, tr("Overwrite files?"),
                                tr("%n file(s) already exist in %1:\n\n%2\n\nOverwrite them?", nullptr, int(existing.size()))
                                    .arg(QDir::toNativeSeparators(request.folder), shown.join(QLatin1Char('\n')))))
            return false;
        request.overwrite = true;
    }
    m_exporter->start(request);
    statusBar()->showMessage(tr("Exporting to %1…").arg(QDir::toNativeSeparators(request.folder)));
    return true;
}

void MainWindow::exportDialog()
{
    if (!m_clip)
        return;
    ExportDialog dialog(ExportFolder::suggestion(trialOf(m_clipPath)), m_document->segmentCount(),
                        int(m_segmentList->selectedSegments().size()), this);
    if (m_clip->format == ClipFormat::Bvh)
        dialog.setAmcUnavailable(tr("A BVH skeleton cannot be written as an ASF: its joints' children may start anywhere."));
    if (dialog.exec() != QDialog::Accepted)
        return;
    ExportFolder::remember(dialog.folder());
    ExportRequest request = exportRequest(dialog.folder(), dialog.selectedOnly());
    request.amc = dialog.amc();
    request.bvh = dialog.bvh();
    request.cutsCsv = dialog.cutsCsv();
    request.cutsJson = dialog.cutsJson();
    request.audacity = dialog.audacity();
    if (!startExport(request))
        return;
    auto* progress = new QProgressDialog(tr("Exporting segments…"), tr("Cancel"), 0, 0, this);
    progress->setWindowModality(Qt::WindowModal);
    progress->setMinimumDuration(300);
    progress->setAttribute(Qt::WA_DeleteOnClose);
    connect(m_exporter, &SegmentExporter::progress, progress, [progress](int done, int total) {
        progress->setMaximum(total);
        progress->setValue(done);
    });
    connect(progress, &QProgressDialog::canceled, m_exporter, &SegmentExporter::cancel);
    connect(m_exporter, &SegmentExporter::finished, progress, &QProgressDialog::close);
}

// ---------------------------------------------------------------------------------------
// Help and messages

void MainWindow::showError(const QString& title, const QString& text, const QString& details)
{
    statusBar()->showMessage(text, StatusTimeout * 2);
    m_dialogs->showError(this, title, text, details);
}

void MainWindow::showShortcuts()
{
    QStringList rows;
    for (QAction* action : actions())
        if (!action->shortcut().isEmpty())
            rows << QStringLiteral("<tr><td><b>%1</b></td><td>%2</td></tr>")
                        .arg(action->shortcut().toString(QKeySequence::NativeText).toHtmlEscaped(), action->statusTip().toHtmlEscaped());
    m_dialogs->showInformation(this, tr("Keyboard Shortcuts"), QStringLiteral("<table cellspacing=4>%1</table>").arg(rows.join(QString())));
}

void MainWindow::showAbout()
{
    m_dialogs->showInformation(this, tr("About MotionCuts"),
                               tr("<h3>MotionCuts %1</h3><p>Segments motion capture into behaviours with normalized cuts on a "
                                  "motion similarity graph (Yun, Park &amp; Jung).</p>")
                                   .arg(QStringLiteral(MOTIONCUTS_VERSION)));
}

} // namespace motioncuts
