// SPDX-License-Identifier: MIT
#include "ui/session/editor_session.h"

#include "core/engine/result_export.h"
#include "core/io/clip_loader.h"
#include "core/io/ground_truth_reader.h"
#include "core/io/parse_error.h"
#include "ui/dialogs/error_dialog.h"
#include "ui/dialogs/user_dialogs.h"
#include "ui/metatypes.h"
#include "ui/session/cut_document.h"
#include "ui/session/cut_state_command.h"
#include "ui/session/project_file.h"
#include "ui/workers/background_release.h"
#include "ui/workers/clip_load_worker.h"
#include "ui/workers/segment_exporter.h"
#include "ui/workers/segmentation_worker.h"

#include <QDir>
#include <QFileInfo>
#include <QUndoStack>

#include <algorithm>
#include <utility>

namespace motioncuts {

namespace {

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

QString fileName(const QString& path)
{
    return QFileInfo(path).fileName();
}

} // namespace

/// An open request whose clip is still being read, and what to apply once it is ready.
struct EditorSession::PendingOpen {
    quint64 jobId = 0;
    int undoIndex = 0;            ///< undo position of the old clip when the request was made
    QStringList groundTruthPaths; ///< asked for while reading; they belong to the new clip
    std::optional<ProjectFile> project;
    QString projectPath;
    bool restored = false;        ///< from crash recovery: unsaved once open
};

EditorSession::EditorSession(UserDialogs* dialogs, QObject* parent)
    : QObject(parent)
    , m_dialogs(dialogs)
{
    registerMetatypes();
    m_worker = new SegmentationWorker(this);
    m_loader = new ClipLoadWorker(this);
    m_exporter = new SegmentExporter(this);
    m_document = new CutDocument(this);
    m_undo = new QUndoStack(this);

    connect(m_loader, &ClipLoadWorker::loaded, this, &EditorSession::onClipLoaded);
    connect(m_loader, &ClipLoadWorker::failed, this, &EditorSession::onClipLoadFailed);
    connect(m_worker, &SegmentationWorker::started, this, [this](quint64 jobId) {
        if (jobId == m_worker->latestJobId())
            emit segmentationStarted();
    });
    connect(m_worker, &SegmentationWorker::progress, this, [this](quint64, double fraction) { emit segmentationProgress(fraction); });
    connect(m_worker, &SegmentationWorker::resultReady, this, &EditorSession::applyOutput);
    connect(m_worker, &SegmentationWorker::graphReady, this, &EditorSession::applyGraph);
    connect(m_worker, &SegmentationWorker::failed, this, [this](quint64 jobId, const QString& message) {
        emit statusMessage(message);
        emit segmentationFailed(jobId, message);
    });
    connect(m_document, &CutDocument::changed, this, [this] {
        evaluate();
        emit contentChanged();
    });
    connect(m_document, &CutDocument::runChanged, this, &EditorSession::onRunChanged);
    connect(m_undo, &QUndoStack::cleanChanged, this, &EditorSession::titleChanged);
    connect(m_exporter, &SegmentExporter::finished, this, [this](const ExportReport& report) {
        if (report.cancelled)
            emit statusMessage(tr("Export cancelled; no file was written."));
        else if (report.errors.isEmpty())
            emit statusMessage(tr("Exported %n file(s).", nullptr, int(report.written.size())));
        if (!report.errors.isEmpty())
            showError(tr("Export failed"), tr("Nothing was exported: %1").arg(report.errors.join(QLatin1Char('\n'))));
        emit exportFinished(report);
    });
}

EditorSession::~EditorSession()
{
    m_loader->cancel();
    m_loader->waitForIdle();
    m_worker->cancel();
    m_worker->waitForIdle();
    // The undo stack is a child destroyed after this destructor; its clear() must not reach
    // slots of a session that no longer exists.
    m_undo->disconnect(this);
    m_document->disconnect(this);
}

// ---------------------------------------------------------------------------------------
// Files

bool EditorSession::openAny(const QString& path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("amc") || suffix == QLatin1String("bvh"))
        return openClip(path);
    if (suffix == QLatin1String("mcproj"))
        return openProject(path);
    if (suffix == QLatin1String("csv") || suffix == QLatin1String("txt"))
        return openGroundTruth(path);
    showError(tr("Cannot open file"), tr("%1 is not a clip (.amc, .bvh), a MotionCuts project (.mcproj) or a ground-truth table (.csv, .txt).")
                                           .arg(fileName(path)));
    return false;
}

bool EditorSession::canOpen(const QString& path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    return suffix == QLatin1String("amc") || suffix == QLatin1String("bvh") || suffix == QLatin1String("mcproj")
        || suffix == QLatin1String("csv") || suffix == QLatin1String("txt");
}

void EditorSession::openAll(QStringList paths)
{
    auto rank = [](const QString& p) {
        const QString s = QFileInfo(p).suffix().toLower();
        return s == QLatin1String("amc") || s == QLatin1String("bvh") || s == QLatin1String("mcproj") ? 0 : 1;
    };
    std::stable_sort(paths.begin(), paths.end(), [&](const QString& a, const QString& b) { return rank(a) < rank(b); });
    for (const QString& path : paths)
        openAny(path);
}

bool EditorSession::openClip(const QString& clipPath, const QString& skeletonPath)
{
    return startOpen(clipPath, skeletonPath, std::make_unique<PendingOpen>());
}

bool EditorSession::startOpen(const QString& clipPath, const QString& skeletonPath, std::unique_ptr<PendingOpen> pending)
{
    if (!maybeSave())
        return false;
    QString asf = skeletonPath;
    const bool bvh = isBvhPath(clipPath.toStdString()); // one file: hierarchy and motion
    if (asf.isEmpty() && !bvh)
        asf = QString::fromStdString(findAsfFor(clipPath.toStdString()));
    if (asf.isEmpty() && !bvh) {
        asf = m_dialogs->openFileName(m_dialogParent, tr("Skeleton for %1").arg(fileName(clipPath)), QFileInfo(clipPath).absolutePath(),
                                      tr("Acclaim skeleton (*.asf *.ASF)"));
        if (asf.isEmpty()) {
            emit statusMessage(tr("No skeleton chosen; %1 was not opened.").arg(fileName(clipPath)));
            return false;
        }
    }
    // A newer request supersedes the one still reading (its ground truth belonged to it).
    pending->undoIndex = m_undo->index();
    pending->jobId = m_loader->load(QFileInfo(clipPath).absoluteFilePath(), asf);
    m_pending = std::move(pending);
    emit openingChanged(true, fileName(clipPath));
    emit statusMessage(tr("Reading %1…").arg(QDir::toNativeSeparators(clipPath)));
    return true;
}

void EditorSession::onClipLoaded(quint64 jobId, const QString& path, std::shared_ptr<const Clip> clip)
{
    if (!m_pending || m_pending->jobId != jobId)
        return;
    std::unique_ptr<PendingOpen> pending = std::move(m_pending);
    emit openingChanged(false, fileName(path));
    // The old clip stayed editable while the new one was read: edits made meanwhile get
    // the same question the request asked.
    if (m_undo->index() != pending->undoIndex && !maybeSave()) {
        emit statusMessage(tr("%1 was not opened; your edits are kept.").arg(fileName(path)));
        return;
    }
    // Set before the clip is installed: a restored session is unsaved from the first moment,
    // so its recovery copy is never taken for saved work and removed meanwhile.
    m_unsavedRestore = pending->project && pending->restored;
    installClip(std::move(clip), path);
    if (pending->project)
        applyProject(*pending);
    for (const QString& truthPath : pending->groundTruthPaths)
        loadGroundTruthNow(truthPath);
    updateSuggestedK();
    emit clipOpened(m_clipPath);
    requestSegmentation();
}

void EditorSession::onClipLoadFailed(quint64 jobId, const QString& path, const QString& text, const QString& details)
{
    if (!m_pending || m_pending->jobId != jobId)
        return;
    const std::unique_ptr<PendingOpen> pending = std::move(m_pending);
    emit openingChanged(false, fileName(path));
    showError(tr("Cannot open %1").arg(fileName(path)), text, details);
    if (!pending->groundTruthPaths.isEmpty())
        emit statusMessage(tr("The ground truth for %1 was not loaded either.").arg(fileName(path)));
    emit clipOpenFailed(path, text);
}

void EditorSession::installClip(std::shared_ptr<const Clip> clip, const QString& path)
{
    releaseInBackground(std::exchange(m_clip, std::move(clip)));
    m_clipPath = QFileInfo(path).absoluteFilePath();
    m_projectPath.clear();
    m_firstResultForClip = true;
    m_keepDocumentOnNextResult = false;
    const Motion& motion = m_clip->motion;
    m_worker->setClip(m_clip);
    m_undo->clear();
    m_undo->setClean();
    m_document->reset(motion.firstFrame, motion.frameNumber(motion.frameCount() - 1)); // no run yet
    // A ground truth of another trial does not apply to this clip.
    if (m_truth && QString::fromStdString(m_truth->trial) != trialName()) {
        m_truth.reset();
        m_truthPath.clear();
        emit groundTruthChanged();
    }
    evaluate();
    emit clipChanged();
    emit titleChanged();
    emit statusMessage(tr("Opened %1: %2 frames at %3 fps (%4 s), skeleton %5")
                           .arg(fileName(m_clipPath))
                           .arg(motion.frameCount())
                           .arg(motion.fps, 0, 'f', 0)
                           .arg(motion.durationSeconds(), 0, 'f', 1)
                           .arg(fileName(QString::fromStdString(m_clip->skeletonPath))));
}

QString EditorSession::trialName() const
{
    return QFileInfo(m_clipPath).completeBaseName();
}

bool EditorSession::openGroundTruth(const QString& path)
{
    if (m_pending) {
        // The table names a trial; it is meant for the clip being opened, not the old one.
        m_pending->groundTruthPaths << path;
        emit statusMessage(tr("%1 will be loaded when the clip is open.").arg(fileName(path)));
        return true;
    }
    return loadGroundTruthNow(path);
}

bool EditorSession::loadGroundTruthNow(const QString& path)
{
    try {
        m_truth = GroundTruthReader::read(path.toStdString(), hasClip() ? trialName().toStdString() : std::string());
    } catch (const ParseError& error) {
        showError(tr("Cannot load ground truth"), ErrorDialog::describe(error), ErrorDialog::details(error));
        return false;
    } catch (const std::exception& error) {
        showError(tr("Cannot load ground truth"), QString::fromStdString(error.what()));
        return false;
    }
    m_truthPath = path;
    evaluate();
    updateSuggestedK();
    emit groundTruthChanged();
    emit contentChanged();
    emit statusMessage(tr("Ground truth %1 loaded (%n cut(s)).", nullptr, int(m_truth->cuts.size())).arg(fileName(path)));
    return true;
}

bool EditorSession::openProject(const QString& path)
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
    const QString skeletonPath = pending->project->skeletonPath;
    return startOpen(clipPath, skeletonPath, std::move(pending));
}

bool EditorSession::openSnapshot(const ProjectFile& project, const QString& projectPath, bool unsaved)
{
    auto pending = std::make_unique<PendingOpen>();
    pending->project = project;
    pending->projectPath = projectPath;
    pending->restored = unsaved;
    return startOpen(project.clipPath, project.skeletonPath, std::move(pending));
}

void EditorSession::applyProject(const PendingOpen& pending)
{
    const ProjectFile& project = *pending.project;
    // Parameters before the first run, so it already uses them.
    m_params = project.params;
    emit paramsChanged(m_params);
    if (!project.groundTruthPath.isEmpty())
        loadGroundTruthNow(project.groundTruthPath);
    setToleranceSeconds(project.toleranceSeconds);
    if (!project.cuts.cuts.empty() || !project.cuts.names.isEmpty()) {
        try {
            m_document->setState(project.cuts);
        } catch (const std::invalid_argument& error) {
            showError(tr("Project cuts ignored"),
                      tr("The cuts saved in %1 do not fit the clip (%2); the automatic result is shown instead.")
                          .arg(fileName(pending.projectPath.isEmpty() ? project.clipPath : pending.projectPath),
                               QString::fromStdString(error.what())));
        }
        m_document->setHandEdited(project.handEdited);
        // The saved cuts win over the automatic run started once the clip is open.
        m_firstResultForClip = false;
        m_keepDocumentOnNextResult = true;
    }
    m_projectPath = pending.projectPath;
    m_undo->clear();
    m_undo->setClean();
    m_unsavedRestore = pending.restored;
    emit titleChanged();
    emit statusMessage(pending.restored          ? tr("Restored the unsaved session of %1.").arg(fileName(project.clipPath))
                       : m_projectPath.isEmpty() ? tr("%1 opened with its cuts.").arg(fileName(project.clipPath))
                                                 : tr("Project %1 opened.").arg(fileName(m_projectPath)));
}

ProjectFile EditorSession::snapshot() const
{
    ProjectFile project;
    project.clipPath = m_clipPath;
    project.skeletonPath = m_clip ? QString::fromStdString(m_clip->skeletonPath) : QString();
    project.params = m_params;
    project.cuts = m_document->state();
    project.handEdited = m_document->isHandEdited();
    project.groundTruthPath = m_truthPath;
    project.toleranceSeconds = m_toleranceSeconds;
    return project;
}

bool EditorSession::saveProject(const QString& path)
{
    if (!m_clip) {
        showError(tr("Nothing to save"), tr("Open a clip first."));
        return false;
    }
    try {
        snapshot().save(path);
    } catch (const std::exception& error) {
        showError(tr("Cannot save project"), QString::fromStdString(error.what()));
        return false;
    }
    m_projectPath = QFileInfo(path).absoluteFilePath();
    m_unsavedRestore = false;
    m_undo->setClean();
    emit titleChanged();
    emit statusMessage(tr("Saved %1.").arg(fileName(path)));
    return true;
}

bool EditorSession::save()
{
    return m_projectPath.isEmpty() ? saveAs() : saveProject(m_projectPath);
}

bool EditorSession::saveAs()
{
    const QString suggestion = !m_projectPath.isEmpty() ? m_projectPath
        : QFileInfo(m_clipPath).absoluteDir().absoluteFilePath(trialName() + QStringLiteral(".mcproj"));
    QString path = m_dialogs->saveFileName(m_dialogParent, tr("Save Project"), suggestion, tr("MotionCuts project (*.mcproj)"));
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".mcproj");
    return saveProject(path);
}

bool EditorSession::isModified() const
{
    return m_clip && (!m_undo->isClean() || m_unsavedRestore);
}

bool EditorSession::maybeSave()
{
    if (!isModified())
        return true;
    switch (m_dialogs->askSaveChanges(m_dialogParent, tr("The cuts of %1 have unsaved changes. Save them as a project?").arg(fileName(m_clipPath)))) {
    case UserDialogs::SaveChoice::Save: return save();
    case UserDialogs::SaveChoice::Discard: return true;
    case UserDialogs::SaveChoice::Cancel: return false;
    }
    return false;
}

// ---------------------------------------------------------------------------------------
// Cuts

bool EditorSession::addCut(int frame)
{
    if (!m_clip || !m_document->canInsertCut(frame)) {
        emit statusMessage(tr("There is already a cut at frame %1 (or it is the first frame).").arg(frame));
        return false;
    }
    m_undo->push(new CutStateCommand(m_document, m_document->state().withCut(frame), tr("Add cut at frame %1").arg(frame)));
    return true;
}

bool EditorSession::removeCut(int cutIndex)
{
    if (cutIndex < 0 || cutIndex >= int(m_document->cuts().size())) {
        emit statusMessage(tr("The first segment has no cut before it to delete."));
        return false;
    }
    const int frame = m_document->cuts()[size_t(cutIndex)];
    m_undo->push(new CutStateCommand(m_document, m_document->state().withoutCut(cutIndex), tr("Delete cut at frame %1").arg(frame)));
    return true;
}

bool EditorSession::mergeSegments(int firstSegment, int lastSegment)
{
    if (firstSegment < 0 || lastSegment >= m_document->segmentCount() || lastSegment <= firstSegment) {
        emit statusMessage(tr("Select two or more segments to merge (the last segment has no next one)."));
        return false;
    }
    m_undo->push(new CutStateCommand(m_document, m_document->state().merged(firstSegment, lastSegment),
                                     tr("Merge segments %1-%2").arg(firstSegment + 1).arg(lastSegment + 1)));
    return true;
}

bool EditorSession::renameSegment(int segment, const QString& name)
{
    if (segment < 0 || segment >= m_document->segmentCount())
        return false;
    const CutState& state = m_document->state();
    const int renamed = state.segmentsLabelled(state.labelOf(segment));
    const QString text = renamed > 1 ? tr("Rename %1 segments of one behaviour to \"%2\"").arg(renamed).arg(name)
                                     : tr("Rename segment %1 to \"%2\"").arg(segment + 1).arg(name);
    CutState after = state.renamed(segment, name);
    if (after == state)
        return false;
    m_undo->push(new CutStateCommand(m_document, std::move(after), text));
    return true;
}

void EditorSession::moveCut(int cutIndex, int frame, int gesture)
{
    if (cutIndex < 0 || cutIndex >= int(m_document->cuts().size()))
        return;
    const int to = m_document->clampCut(cutIndex, frame);
    if (to == m_document->cuts()[size_t(cutIndex)])
        return;
    CutStateCommand::Options options;
    options.gesture = gesture;
    m_undo->push(new CutStateCommand(m_document, m_document->state().withCutMoved(cutIndex, to),
                                     tr("Move cut %1 to frame %2").arg(cutIndex + 1).arg(to), options));
}

// ---------------------------------------------------------------------------------------
// Segmentation

void EditorSession::setParams(const SegmentationParams& params)
{
    m_params = params;
    emit paramsChanged(m_params);
    emit contentChanged();
    updateSuggestedK();
    requestSegmentation();
}

void EditorSession::setParamsByUser(const SegmentationParams& params, bool kChanged)
{
    if (kChanged)
        m_kSetByHand = true;
    setParams(params);
}

bool EditorSession::useGroundTruthK()
{
    if (!m_truth)
        return false;
    SegmentationParams p = m_params;
    p.k = groundTruthSegmentCount();
    p.autoK = false;
    emit statusMessage(tr("K = %1 from the ground truth.").arg(p.k));
    // The same road as a K typed into the panel: the run's cuts replace the document through
    // an undoable command, after asking when there are hand edits.
    setParams(p);
    return true;
}

void EditorSession::rerun()
{
    requestSegmentation();
}

void EditorSession::requestSegmentation()
{
    if (m_clip)
        m_worker->request(m_params);
}

void EditorSession::updateSuggestedK()
{
    const int k = groundTruthSegmentCount();
    const bool offer = m_clip && k >= 1 && !m_kSetByHand && (m_params.autoK || m_params.k != k);
    const int suggested = offer ? k : 0;
    if (suggested == m_suggestedK)
        return;
    m_suggestedK = suggested;
    emit suggestedKChanged(m_suggestedK);
}

void EditorSession::applyOutput(const SegmentationOutput& output)
{
    if (output.jobId != m_worker->latestJobId())
        return; // a newer request exists; never show a stale result
    auto run = std::make_shared<const SegmentationOutput>(output);
    const SegmentationResult& result = output.result;
    CutState automatic = stateFromResult(result);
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
               || m_dialogs->confirm(m_dialogParent, tr("Replace hand edits?"),
                                     tr("The new automatic segmentation (%n segment(s)) would replace the cuts you edited by hand. "
                                        "Replace them? (Undo brings them back.)", nullptr, result.segmentCount()))) {
        // The run travels with its cuts, so undo brings back the parameters shown with them.
        CutStateCommand::Options options;
        options.automatic = true;
        options.run = run;
        m_undo->push(new CutStateCommand(m_document, std::move(automatic),
                                         tr("Automatic segmentation (σ %1, K %2)").arg(result.params.sigmaFrames, 0, 'f', 0).arg(result.params.k),
                                         options));
    } else {
        // Declined: nothing of this run is shown (summary, status, export metadata).
        message = tr("Kept your hand-edited cuts; press F5 to apply the automatic result later.");
    }
    emit statusMessage(message);
    emit segmentationApplied(output.jobId);
}

void EditorSession::onRunChanged()
{
    // The run's parameters: automatic sigma and K show the values chosen, and after an undo
    // the session describes the run on screen again (no new run starts).
    if (const auto& run = m_document->run()) {
        m_params = run->result.params;
        emit paramsChanged(m_params);
        updateSuggestedK();
        // A run brought back by undo or redo after its W was freed: the heatmap needs it.
        if (!run->graph && m_worker->hasClip()) {
            m_graphRequest = m_worker->requestGraph(run->result.params);
            m_graphFor = run;
        }
    }
    emit runChanged();
}

void EditorSession::applyGraph(const SegmentationOutput& output)
{
    if (output.jobId != m_graphRequest)
        return;
    const auto& run = m_document->run();
    if (run && run == m_graphFor.lock()) { // else the run on screen changed since it was asked for
        auto withGraph = std::make_shared<SegmentationOutput>(*run);
        withGraph->graph = output.graph;
        m_document->setRun(std::move(withGraph));
    }
    emit graphRestored();
}

std::shared_ptr<const SegmentationOutput> EditorSession::lastOutput() const
{
    return m_document->run();
}

// ---------------------------------------------------------------------------------------
// Ground truth

std::vector<int> EditorSession::groundTruthCuts() const
{
    std::vector<int> cuts;
    if (m_truth)
        for (const GroundTruthCut& cut : m_truth->cuts)
            cuts.push_back(cut.frame);
    return cuts;
}

int EditorSession::groundTruthSegmentCount() const
{
    if (!m_truth)
        return 0;
    // A plain cuts CSV has no segment rows; its cuts still bound cuts + 1 behaviours.
    return m_truth->segments.empty() ? int(m_truth->cuts.size()) + 1 : int(m_truth->segments.size());
}

void EditorSession::setToleranceSeconds(double seconds)
{
    seconds = std::max(0.0, seconds);
    if (seconds == m_toleranceSeconds)
        return;
    m_toleranceSeconds = seconds;
    evaluate();
    emit toleranceChanged(seconds);
    emit contentChanged();
}

void EditorSession::evaluate()
{
    if (!m_truth) {
        m_evaluation.reset();
    } else {
        EvaluationOptions options;
        options.toleranceSeconds = m_toleranceSeconds;
        options.fps = m_clip ? m_clip->motion.fps : 120.0;
        m_evaluation = evaluateCuts(m_document->cuts(), *m_truth, options);
    }
    emit evaluationChanged();
}

// ---------------------------------------------------------------------------------------
// Export and messages

ExportRequest EditorSession::exportRequest(const QString& folder, const std::vector<int>& selected) const
{
    ExportRequest request;
    request.clip = m_clip;
    request.folder = folder;
    request.baseName = trialName();
    for (int s = 0; s < m_document->segmentCount(); ++s)
        request.segments.push_back({m_document->segmentFirst(s), m_document->segmentLast(s), m_document->segmentName(s).toStdString()});
    request.selected = selected;
    if (m_clip) {
        // The run behind the cuts on screen: never one whose cuts the user declined.
        const auto& run = m_document->run();
        SegmentationResult result = run ? run->result : SegmentationResult{};
        if (!run)
            result.params = m_params;
        result.cuts = m_document->cuts();
        result.labels = m_document->state().labels;
        request.jsonMetadata = describeResult(result, m_clipPath.toStdString(), m_clip->motion.fps);
        request.jsonMetadata.emplace_back("hand_edited", m_document->isHandEdited() ? "true" : "false");
    }
    return request;
}

bool EditorSession::startExport(ExportRequest request)
{
    if (!m_clip || m_exporter->isRunning())
        return false;
    QStringList existing;
    for (const QString& path : SegmentExporter::plannedFiles(request))
        if (QFileInfo::exists(path))
            existing << fileName(path);
    if (!existing.isEmpty()) {
        QStringList shown = existing.mid(0, 8);
        if (existing.size() > shown.size())
            shown << tr("… and %n more", nullptr, int(existing.size() - shown.size()));
        if (!m_dialogs->confirm(m_dialogParent, tr("Overwrite files?"),
                                tr("%n file(s) already exist in %1:\n\n%2\n\nOverwrite them?", nullptr, int(existing.size()))
                                    .arg(QDir::toNativeSeparators(request.folder), shown.join(QLatin1Char('\n')))))
            return false;
        request.overwrite = true;
    }
    m_exporter->start(request);
    emit statusMessage(tr("Exporting to %1…").arg(QDir::toNativeSeparators(request.folder)));
    return true;
}

void EditorSession::showError(const QString& title, const QString& text, const QString& details)
{
    emit statusMessage(text);
    m_dialogs->showError(m_dialogParent, title, text, details);
}

} // namespace motioncuts
