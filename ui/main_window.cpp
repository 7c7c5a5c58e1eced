// SPDX-License-Identifier: MIT
#include "ui/main_window.h"

#include "core/skeleton/clip.h"
#include "ui/dialogs/export_dialog.h"
#include "ui/dialogs/user_dialogs.h"
#include "ui/editor_actions.h"
#include "ui/library/library_document.h"
#include "ui/library/library_link.h"
#include "ui/library/library_pane.h"
#include "ui/library/library_workflow.h"
#include "ui/panels/ground_truth_panel.h"
#include "ui/panels/parameter_panel.h"
#include "ui/recent_files.h"
#include "ui/session/cut_document.h"
#include "ui/session/editor_session.h"
#include "ui/session/session_recovery.h"
#include "ui/views/cut_drag_controller.h"
#include "ui/views/msg_heatmap.h"
#include "ui/views/pane_scroll_area.h"
#include "ui/views/playback_controller.h"
#include "ui/views/segment_count_label.h"
#include "ui/views/segment_list_model.h"
#include "ui/views/segment_list_view.h"
#include "ui/views/similarity_plot.h"
#include "ui/views/skeleton_view.h"
#include "ui/views/spin_box_focus_guard.h"
#include "ui/views/timeline_widget.h"
#include "ui/views/transport_bar.h"
#include "ui/workers/segmentation_output.h"
#include "ui/workers/segmentation_worker.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMimeData>
#include <QProgressBar>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QTableView>
#include <QUndoGroup>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace motioncuts {

namespace {

constexpr int StatusTimeout = 6000;
/// Version of the saved dock layout; bumped when the set of panes changes (2: playback
/// became a dock; 3: all panes nested in one area; 4: the library), so an older layout is ignored instead of
/// leaving a pane nowhere.
constexpr int LayoutVersion = 4; // 4: the library pane

} // namespace

MainWindow::MainWindow(QWidget* parent)
    : MainWindow(Options{}, parent)
{
}

MainWindow::MainWindow(const Options& options, QWidget* parent)
    : QMainWindow(parent)
    , m_options(options)
{
    if (!m_options.dialogs)
        m_defaultDialogs = std::make_unique<UserDialogs>();
    m_dialogs = m_options.dialogs ? m_options.dialogs : m_defaultDialogs.get();

    setObjectName(QStringLiteral("MainWindow"));
    setWindowIcon(QIcon(QStringLiteral(":/motioncuts/icons/motioncuts.svg")));
    setAcceptDrops(true);
    setDockNestingEnabled(true);

    m_session = new EditorSession(m_dialogs, this);
    m_session->setDialogParent(this);
    if (!m_options.recoveryFolder.isEmpty()) {
        m_recovery = new SessionRecovery(m_session, m_options.recoveryFolder, this);
        connect(m_recovery, &SessionRecovery::failed, this, [this](const QString& message) {
            showStatus(tr("Crash recovery: %1").arg(message));
        });
    }
    m_library = new LibraryDocument(this);
    m_undoGroup = new QUndoGroup(this);
    m_undoGroup->addStack(m_session->undoStack());
    m_undoGroup->addStack(m_library->undoStack());
    m_undoGroup->setActiveStack(m_session->undoStack());
    m_actions = new EditorActions(this, m_undoGroup);
    m_actions->buildMenus(this);
    m_recent = new RecentFiles(m_actions->recentMenu, this);
    m_drags = new CutDragController(m_session, this);
    m_playback = new PlaybackController(this);

    m_parameters = new ParameterPanel;
    m_plot = new SimilarityPlot;
    m_heatmap = new MsgHeatmap;
    m_skeleton = new SkeletonView;
    m_skeleton->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding); // takes the window's extra room
    m_timeline = new TimelineWidget;
    m_transport = new TransportBar(*m_actions);
    m_segmentModel = new SegmentListModel(m_session->cuts(), this);
    m_segmentModel->setRenameHandler([this](int segment, const QString& name) { m_session->renameSegment(segment, name); });
    m_segmentList = new SegmentListView(m_segmentModel);
    m_groundTruth = new GroundTruthPanel(m_session);
    m_libraryPane = new LibraryPane(m_library);
    m_libraryLink = new LibraryLink(m_library, m_session, m_playback, this);
    m_libraryWorkflow = new LibraryWorkflow(m_library, m_dialogs, this);

    // Playback is a dock like every other pane, so there is no central widget: the docks
    // share the whole window and any of them can be moved, floated or closed.
    m_playbackPane = new QWidget;
    auto* playbackLayout = new QVBoxLayout(m_playbackPane);
    playbackLayout->setContentsMargins(0, 0, 0, 0);
    playbackLayout->setSpacing(0);
    playbackLayout->addWidget(m_skeleton, 1);
    playbackLayout->addWidget(m_transport);
    playbackLayout->addWidget(m_timeline);
    buildDocks();
    buildStatusBar();

    connectSession();
    connectActions();
    connectViews();
    connectLibrary();
    m_parameters->setParams(m_session->params());
    if (m_options.restoreSettings)
        restoreSettings();
    updateOverlay();
    updateActions();
    updateWindowTitle();
    showStatus(tr("Open an AMC or BVH clip (Ctrl+O) or drop one on the window."));
}

MainWindow::~MainWindow()
{
    // The session outlives the views while QObject deletes children: nothing it emits from
    // its destructor may reach this window, or the recovery that watches it.
    delete m_recovery;
    m_session->disconnect(this);
    m_session->cuts()->disconnect(this);
    m_session->undoStack()->disconnect(this);
}

// ---------------------------------------------------------------------------------------
// Construction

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
        m_actions->viewMenu->addAction(d->toggleViewAction());
        return d;
    };
    m_playbackDock = dock(tr("Skeleton Playback"), QStringLiteral("PlaybackDock"), m_playbackPane);
    m_plotDock = dock(tr("Neighbour Similarity"), QStringLiteral("SimilarityDock"), m_plot);
    m_parametersDock = dock(tr("Parameters"), QStringLiteral("ParametersDock"), new PaneScrollArea(m_parameters));
    m_groundTruthDock = dock(tr("Ground Truth"), QStringLiteral("GroundTruthDock"), new PaneScrollArea(m_groundTruth));
    m_heatmapDock = dock(tr("Motion Similarity Graph"), QStringLiteral("HeatmapDock"), m_heatmap);
    m_segmentsDock = dock(tr("Segments"), QStringLiteral("SegmentsDock"), m_segmentList);
    m_libraryDock = dock(tr("Library"), QStringLiteral("LibraryDock"), m_libraryPane);
    applyDefaultLayout();

    m_segmentList->addToolActions({m_actions->addCut, m_actions->merge, m_actions->deleteCut, m_actions->rename});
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
    // The library shares the segments' place and stays hidden until a library is opened.
    m_libraryDock->setFloating(false);
    tabifyDockWidget(m_segmentsDock, m_libraryDock);
    m_libraryDock->setVisible(m_library->isOpen());
    m_segmentsDock->raise();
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

void MainWindow::buildStatusBar()
{
    auto bar = [](int width, int maximum) {
        auto* b = new QProgressBar;
        b->setRange(0, maximum);
        b->setMaximumWidth(width);
        b->setMaximumHeight(14);
        b->setTextVisible(false);
        b->hide();
        return b;
    };
    m_progress = bar(160, 100);
    m_loadBusy = bar(100, 0); // busy: the readers report no progress
    m_jobLabel = new SegmentCountLabel(m_session->cuts());
    m_loadLabel = new QLabel;
    m_loadLabel->hide();
    statusBar()->addPermanentWidget(m_loadLabel);
    statusBar()->addPermanentWidget(m_loadBusy);
    statusBar()->addPermanentWidget(m_jobLabel);
    statusBar()->addPermanentWidget(m_progress);
}

void MainWindow::connectSession()
{
    EditorSession* s = m_session;
    connect(s, &EditorSession::statusMessage, this, &MainWindow::showStatus);
    connect(s, &EditorSession::clipChanged, this, &MainWindow::onClipChanged);
    connect(s, &EditorSession::clipOpened, m_recent, &RecentFiles::add);
    connect(s, &EditorSession::titleChanged, this, &MainWindow::updateWindowTitle);
    connect(s, &EditorSession::titleChanged, this, [this] {
        if (!m_session->projectPath().isEmpty() && !m_session->isModified())
            m_recent->add(m_session->projectPath()); // opened or saved
    });
    connect(s, &EditorSession::openingChanged, this, [this](bool opening, const QString& name) {
        m_loadLabel->setText(tr("Opening %1…").arg(name));
        m_loadLabel->setVisible(opening);
        m_loadBusy->setVisible(opening);
    });
    connect(s, &EditorSession::paramsChanged, m_parameters, &ParameterPanel::setParams);
    connect(s, &EditorSession::groundTruthChanged, this, [this] {
        if (m_session->groundTruth()) {
            m_groundTruthDock->show();
            m_groundTruthDock->raise();
        }
    });
    connect(s, &EditorSession::evaluationChanged, this, &MainWindow::updateOverlay);
    connect(s, &EditorSession::evaluationChanged, this, [this] {
        // Evaluation follows every cut and ground-truth change: the names worth offering.
        QStringList choices = m_session->cuts()->state().names;
        if (const auto& truth = m_session->groundTruth())
            for (const GroundTruthSegment& segment : truth->segments)
                choices << QString::fromStdString(segment.label);
        choices.removeAll(QString());
        choices.removeDuplicates();
        m_segmentList->setLabelChoices(choices);
    });
    connect(s, &EditorSession::runChanged, this, &MainWindow::showRun);
    connect(s, &EditorSession::segmentationStarted, this, [this] {
        m_progress->setValue(0);
        m_progress->show();
        m_jobLabel->setBusy(true);
    });
    connect(s, &EditorSession::segmentationProgress, this, [this](double fraction) { m_progress->setValue(int(std::lround(fraction * 100.0))); });
    const auto jobFinished = [this] {
        m_progress->hide();
        m_jobLabel->setBusy(false);
    };
    connect(s, &EditorSession::segmentationApplied, this, jobFinished);
    connect(s, &EditorSession::graphRestored, this, jobFinished);
    connect(s, &EditorSession::segmentationFailed, this, [this](quint64, const QString& message) {
        m_progress->hide();
        m_jobLabel->showFailed();
        m_parameters->showRunSummary(m_session->params(), NAN, 0.0, message);
    });
    connect(s->cuts(), &CutDocument::changed, this, [this] {
        if (m_actions->loop->isChecked())
            updateLoopRange();
        updateActions();
    });
    connect(s->undoStack(), &QUndoStack::indexChanged, this, &MainWindow::updateActions);
}

void MainWindow::connectActions()
{
    const EditorActions& a = *m_actions;
    connect(a.open, &QAction::triggered, this, &MainWindow::openClipDialog);
    connect(a.openProject, &QAction::triggered, this, &MainWindow::openProjectDialog);
    connect(a.save, &QAction::triggered, m_session, &EditorSession::save);
    connect(a.saveAs, &QAction::triggered, m_session, &EditorSession::saveAs);
    connect(a.groundTruth, &QAction::triggered, this, &MainWindow::openGroundTruthDialog);
    connect(a.exportSegments, &QAction::triggered, this, &MainWindow::exportDialog);
    connect(a.quit, &QAction::triggered, this, &QWidget::close);
    connect(a.addCut, &QAction::triggered, this, [this] { m_session->addCut(m_playback->frame()); });
    connect(a.deleteCut, &QAction::triggered, this, &MainWindow::deleteCurrentCut);
    connect(a.merge, &QAction::triggered, this, &MainWindow::mergeSelected);
    connect(a.rename, &QAction::triggered, this, &MainWindow::renameCurrent);
    connect(a.nudgeBack, &QAction::triggered, this, [this] { nudgeCurrentCut(-1); });
    connect(a.nudgeForward, &QAction::triggered, this, [this] { nudgeCurrentCut(1); });
    const auto oneSecond = [this] { return m_session->hasClip() ? int(std::lround(m_session->clip()->motion.fps)) : 1; };
    connect(a.nudgeBackSecond, &QAction::triggered, this, [this, oneSecond] { nudgeCurrentCut(-oneSecond()); });
    connect(a.nudgeForwardSecond, &QAction::triggered, this, [this, oneSecond] { nudgeCurrentCut(oneSecond()); });
    connect(a.rerun, &QAction::triggered, m_session, &EditorSession::rerun);
    connect(a.snapToDips, &QAction::toggled, m_drags, &CutDragController::setSnapToDips);
    connect(a.play, &QAction::triggered, m_playback, &PlaybackController::togglePlay);
    connect(a.stepBack, &QAction::triggered, this, [this] { m_playback->step(-1); });
    connect(a.stepForward, &QAction::triggered, this, [this] { m_playback->step(1); });
    connect(a.previousCut, &QAction::triggered, this, &MainWindow::seekToPreviousCut);
    connect(a.nextCut, &QAction::triggered, this, &MainWindow::seekToNextCut);
    connect(a.loop, &QAction::toggled, this, &MainWindow::updateLoopRange);
    connect(a.faster, &QAction::triggered, m_transport, &TransportBar::faster);
    connect(a.slower, &QAction::triggered, m_transport, &TransportBar::slower);
    connect(a.logScale, &QAction::toggled, m_heatmap, &MsgHeatmap::setLogScale);
    connect(a.followRoot, &QAction::toggled, m_skeleton, &SkeletonView::setFollowRoot);
    connect(a.resetLayout, &QAction::triggered, this, &MainWindow::resetLayout);
    connect(a.shortcuts, &QAction::triggered, this, &MainWindow::showShortcuts);
    connect(a.about, &QAction::triggered, this, &MainWindow::showAbout);
    connect(m_recent, &RecentFiles::openRequested, this, [this](const QString& path) {
        if (!QFileInfo::exists(path)) {
            m_dialogs->showError(this, tr("File not found"),
                                 tr("%1 no longer exists; it was removed from the recent files.").arg(QDir::toNativeSeparators(path)), {});
            m_recent->remove(path);
            return;
        }
        m_session->openAny(path);
    });
}

void MainWindow::connectViews()
{
    connect(m_parameters, &ParameterPanel::paramsChanged, this, [this](const SegmentationParams& p) {
        const SegmentationParams before = m_session->params();
        m_session->setParamsByUser(p, p.k != before.k || p.autoK != before.autoK);
    });
    m_drags->attach(m_plot);
    m_drags->attach(m_timeline);
    auto seekToCut = [this](int cut) { m_playback->seek(m_session->cuts()->cuts()[size_t(cut)]); };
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
    connect(m_transport, &TransportBar::speedChanged, m_playback, &PlaybackController::setSpeed);
    connect(m_playback, &PlaybackController::frameChanged, this, &MainWindow::onFrameChanged);
    connect(m_playback, &PlaybackController::playingChanged, this, [this](bool playing) {
        m_actions->play->setText(playing ? tr("&Pause") : tr("&Play"));
        m_actions->play->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    });
}

void MainWindow::restoreSettings()
{
    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    // A layout saved before playback became a dock has another version and is ignored.
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray(), LayoutVersion);
    m_session->setToleranceSeconds(settings.value(QStringLiteral("groundTruth/tolerance"), 1.0).toDouble());
    m_actions->logScale->setChecked(settings.value(QStringLiteral("view/logScale"), false).toBool());
    m_actions->snapToDips->setChecked(settings.value(QStringLiteral("edit/snapToDips"), false).toBool());
}

void MainWindow::saveSettings()
{
    if (!m_options.restoreSettings)
        return;
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState(LayoutVersion));
    settings.setValue(QStringLiteral("groundTruth/tolerance"), m_session->toleranceSeconds());
    settings.setValue(QStringLiteral("view/logScale"), m_actions->logScale->isChecked());
    settings.setValue(QStringLiteral("edit/snapToDips"), m_actions->snapToDips->isChecked());
}

// ---------------------------------------------------------------------------------------
// The session on screen

void MainWindow::onClipChanged()
{
    const std::shared_ptr<const Clip> clip = m_session->clip();
    const Motion& motion = clip->motion;
    const CutDocument* cuts = m_session->cuts();
    try {
        m_skeleton->setClip(clip);
    } catch (const std::exception& error) {
        m_skeleton->setClip(nullptr);
        m_dialogs->showError(this, tr("Cannot draw %1").arg(QFileInfo(m_session->clipPath()).fileName()),
                             QString::fromStdString(error.what()), {});
    }
    m_playback->setClip(cuts->firstFrame(), cuts->lastFrame(), motion.fps);
    m_plot->setFrameRate(motion.fps);
    m_timeline->setFps(motion.fps);
    m_segmentModel->setFps(motion.fps);
    m_parameters->setSourceFps(motion.fps);
    updateActions();
    onFrameChanged(cuts->firstFrame());
}

void MainWindow::showRun()
{
    const std::shared_ptr<const SegmentationOutput> run = m_session->lastOutput();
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
    m_parameters->showRunSummary(result.params, result.ncutValue, result.seconds, status);
}

void MainWindow::updateOverlay()
{
    const CutDocument* cuts = m_session->cuts();
    SegmentOverlay overlay;
    overlay.firstFrame = cuts->firstFrame();
    overlay.lastFrame = cuts->lastFrame();
    overlay.cuts = cuts->cuts();
    overlay.labels = cuts->state().labels;
    if (m_session->hasClip())
        overlay.names = cuts->state().names; // no clip: no behaviour to name
    overlay.groundTruthCuts = m_session->groundTruthCuts();
    if (const auto& evaluation = m_session->evaluation())
        overlay.cutMatched = evaluation->reportedMatched;
    m_currentSegment = std::clamp(cuts->segmentAt(m_playback->frame()), 0, cuts->segmentCount() - 1);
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
    if (m_session->hasClip())
        m_transport->showFrame(frame, m_session->cuts()->firstFrame(), m_session->cuts()->lastFrame(), m_session->clip()->motion.fps);
    const CutDocument* cuts = m_session->cuts();
    const int segment = std::clamp(cuts->segmentAt(frame), 0, cuts->segmentCount() - 1);
    if (segment != m_currentSegment)
        updateOverlay(); // the highlight follows the playhead from segment to segment
}

void MainWindow::selectSegment(int segment)
{
    if (segment < 0 || segment >= m_session->cuts()->segmentCount())
        return;
    m_playback->seek(m_session->cuts()->segmentFirst(segment));
    if (m_actions->loop->isChecked())
        updateLoopRange();
}

std::vector<int> MainWindow::selectedSegments() const
{
    return m_segmentList->selectedSegments();
}

void MainWindow::updateLoopRange()
{
    if (m_actions->loop->isChecked())
        m_playback->setLoopRange(m_session->cuts()->segmentFirst(m_currentSegment), m_session->cuts()->segmentLast(m_currentSegment));
    else
        m_playback->clearLoopRange();
}

void MainWindow::seekToPreviousCut()
{
    const int frame = m_playback->frame();
    int target = m_session->cuts()->firstFrame();
    for (int cut : m_session->cuts()->cuts())
        if (cut < frame)
            target = cut;
    m_playback->seek(target);
}

void MainWindow::seekToNextCut()
{
    const int frame = m_playback->frame();
    for (int cut : m_session->cuts()->cuts())
        if (cut > frame) {
            m_playback->seek(cut);
            return;
        }
    m_playback->seek(m_session->cuts()->lastFrame());
}

void MainWindow::deleteCurrentCut()
{
    m_session->removeCut(m_currentSegment - 1);
}

void MainWindow::mergeSelected()
{
    const std::vector<int> selected = m_segmentList->selectedSegments();
    if (selected.size() >= 2)
        m_session->mergeSegments(selected.front(), selected.back());
    else
        m_session->mergeSegments(m_currentSegment, m_currentSegment + 1);
}

void MainWindow::renameCurrent()
{
    m_segmentsDock->show();
    m_segmentsDock->raise();
    QTableView* table = m_segmentList->table();
    const QModelIndex index = m_segmentModel->index(m_currentSegment, SegmentListModel::LabelColumn);
    table->setCurrentIndex(index);
    table->edit(index);
}

void MainWindow::nudgeCurrentCut(int frames)
{
    // The cut that starts the current segment; on the first segment, the one that ends it.
    const CutDocument* cuts = m_session->cuts();
    const int cut = m_currentSegment > 0 ? m_currentSegment - 1 : 0;
    if (cut >= int(cuts->cuts().size())) {
        showStatus(tr("There is no cut to nudge."));
        return;
    }
    m_session->moveCut(cut, cuts->cuts()[size_t(cut)] + frames);
    m_playback->seek(cuts->cuts()[size_t(cut)]); // the playhead stays on the cut it moved
}

void MainWindow::updateActions()
{
    const bool haveClip = m_session->hasClip();
    for (QAction* a : m_actions->clipActions())
        a->setEnabled(haveClip);
    const bool haveCut = haveClip && m_session->cuts()->segmentCount() > 1;
    m_actions->deleteCut->setEnabled(haveClip && m_currentSegment > 0);
    m_actions->merge->setEnabled(haveCut);
    for (QAction* a : {m_actions->nudgeBack, m_actions->nudgeForward, m_actions->nudgeBackSecond, m_actions->nudgeForwardSecond})
        a->setEnabled(haveCut);
}

void MainWindow::updateWindowTitle()
{
    const QString path = m_session->projectPath().isEmpty() ? m_session->clipPath() : m_session->projectPath();
    const QString name = m_session->hasClip() ? QFileInfo(path).fileName() : tr("No clip");
    setWindowTitle(QStringLiteral("%1[*] — MotionCuts").arg(name));
    setWindowModified(m_session->isModified());
}

void MainWindow::showStatus(const QString& text)
{
    statusBar()->showMessage(text, StatusTimeout);
}

// ---------------------------------------------------------------------------------------
// Dialogs

void MainWindow::openClipDialog()
{
    const QString clipPath = m_session->clipPath();
    const QString dir = clipPath.isEmpty() ? QSettings().value(QStringLiteral("files/lastDir")).toString() : QFileInfo(clipPath).absolutePath();
    const QString path = m_dialogs->openFileName(this, tr("Open Clip"), dir, tr("Motion clips (*.amc *.AMC *.bvh *.BVH);;Acclaim motion (*.amc *.AMC);;BVH (*.bvh *.BVH);;All files (*)"));
    if (path.isEmpty())
        return;
    QSettings().setValue(QStringLiteral("files/lastDir"), QFileInfo(path).absolutePath());
    m_session->openClip(path);
}

void MainWindow::openProjectDialog()
{
    const QString path = m_dialogs->openFileName(this, tr("Open Project"), QFileInfo(m_session->projectPath()).absolutePath(),
                                                 tr("MotionCuts project (*.mcproj);;All files (*)"));
    if (!path.isEmpty())
        m_session->openProject(path);
}

void MainWindow::openGroundTruthDialog()
{
    const QString truth = m_session->groundTruthPath();
    const QString dir = QFileInfo(truth.isEmpty() ? m_session->clipPath() : truth).absolutePath();
    const QString path = m_dialogs->openFileName(this, tr("Load Ground Truth"), dir, tr("Ground truth (*.csv *.txt);;All files (*)"));
    if (!path.isEmpty())
        m_session->openGroundTruth(path);
}

void MainWindow::exportDialog()
{
    ExportDialog::exportSegments(m_session, selectedSegments(), this);
}

void MainWindow::showShortcuts()
{
    m_dialogs->showInformation(this, tr("Keyboard Shortcuts"), EditorActions::shortcutTable(actions()));
}

void MainWindow::showAbout()
{
    m_dialogs->showInformation(this, tr("About MotionCuts"),
                               tr("<h3>MotionCuts %1</h3><p>Segments motion capture into behaviours with normalized cuts on a "
                                  "motion similarity graph (Yun, Park &amp; Jung).</p>")
                                   .arg(QStringLiteral(MOTIONCUTS_VERSION)));
}

// ---------------------------------------------------------------------------------------
// Window events

void MainWindow::connectLibrary()
{
    connect(m_actions->openLibrary, &QAction::triggered, this, [this] {
        if (m_libraryWorkflow->openFolderDialog()) {
            m_libraryDock->show();
            m_libraryDock->raise();
        }
    });
    connect(m_libraryPane, &LibraryPane::clipActivated, m_libraryLink, &LibraryLink::openClip);
    connect(m_libraryPane, &LibraryPane::playRequested, m_libraryLink, &LibraryLink::playNext);
    connect(m_libraryPane, &LibraryPane::exportRequested, m_libraryWorkflow, &LibraryWorkflow::exportDialog);
    connect(m_library, &LibraryDocument::failed, this, [this](const QString& message) {
        m_dialogs->showError(this, tr("Library"), message, {});
    });
    connect(m_library, &LibraryDocument::updateFinished, this, &MainWindow::showStatus);
    connect(m_libraryWorkflow, &LibraryWorkflow::exportDone, this, [this](const QStringList& files) {
        showStatus(tr("Exported the library: %n file(s).", nullptr, int(files.size())));
    });
    // Undo acts on the library while its pane has the focus, on the clip's cuts otherwise.
    connect(qApp, &QApplication::focusChanged, this, [this](QWidget*, QWidget* now) {
        if (now && window() == now->window())
            m_undoGroup->setActiveStack(m_libraryPane->isAncestorOf(now) ? m_library->undoStack() : m_session->undoStack());
    });
}

bool MainWindow::openLibrary(const QString& folder)
{
    if (!m_libraryWorkflow->open(folder))
        return false;
    m_libraryDock->show();
    m_libraryDock->raise();
    return true;
}

bool MainWindow::offerRecovery()
{
    return m_recovery && m_recovery->offerRestore(m_dialogs, this);
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!m_session->maybeSave()) {
        event->ignore();
        return;
    }
    m_playback->pause();
    m_session->worker()->cancel();
    if (m_recovery)
        m_recovery->sessionClosed(); // saved or discarded: nothing to recover
    saveSettings();
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    if (!event->mimeData()->hasUrls())
        return;
    for (const QUrl& url : event->mimeData()->urls())
        if (url.isLocalFile() && EditorSession::canOpen(url.toLocalFile())) {
            event->acceptProposedAction();
            return;
        }
}

void MainWindow::dropEvent(QDropEvent* event)
{
    QStringList paths;
    for (const QUrl& url : event->mimeData()->urls())
        if (url.isLocalFile())
            paths << url.toLocalFile();
    m_session->openAll(paths);
    event->acceptProposedAction();
}

} // namespace motioncuts
