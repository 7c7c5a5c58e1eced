// SPDX-License-Identifier: MIT
// A seeded random soak of the editor window (issue 15): real mouse and key events on the
// plot, heatmap, timeline, segment list and parameter fields, the window's shortcuts, clips
// and projects opened and saved, exports, resizes. After every action the window is let
// settle and the document's invariants are checked against every view and against direct
// core calls. Runs under xvfb-run (the skeleton view is OpenGL).
//
//   MOTIONCUTS_SOAK_SEED     seed (default kDefaultSeed; always printed)
//   MOTIONCUTS_SOAK_ACTIONS  number of actions (default kDefaultActions)
//   MOTIONCUTS_SOAK_VERBOSE  1: print every action as it starts
//
// On a violation the test prints the seed, the action index and the last 20 actions with
// their parameters; on a crash a signal handler prints the same ring buffer. A seed replays
// the same actions and dialog answers; only playback (Space), which follows wall time, can
// move the playhead differently, so the log records the frames actually used.
// tests/soak/run_long_soak.sh runs a long soak and prints the resident-memory samples.
#include "core/eval/cut_evaluation.h"
#include "tests/support/shared_data.h"
#include "tests/ui/soak/soak_dialogs.h"
#include "ui/editor_actions.h"
#include "ui/main_window.h"
#include "ui/panels/ground_truth_panel.h"
#include "ui/panels/parameter_panel.h"
#include "ui/session/cut_document.h"
#include "ui/session/editor_session.h"
#include "ui/views/msg_heatmap.h"
#include "ui/views/playback_controller.h"
#include "ui/views/segment_list_model.h"
#include "ui/views/segment_list_view.h"
#include "ui/views/similarity_plot.h"
#include "ui/views/timeline_widget.h"
#include "ui/workers/segment_exporter.h"
#include "ui/workers/segmentation_output.h"
#include "ui/workers/segmentation_worker.h"

#include <QAbstractItemModelTester>
#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QItemSelectionModel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <QWheelEvent>
#include <QWindow>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <csignal>
#include <execinfo.h>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

using namespace motioncuts;

namespace {

constexpr std::uint64_t kDefaultSeed = 20240615;
// Measured on a shared 2-core machine (load 3-6): 200 actions took 30-40 s in the dev build
// and 65 s under ASan+UBSan; 250 took 95 s under ASan beside another soak, so the dev run
// stays under ~60 s and the ASan one under ~2 min.
constexpr int kDefaultActions = 250;
constexpr int kRssEvery = 500;
constexpr int kIdleTimeoutMs = 180000; // a segmentation under ASan on a busy machine
constexpr int kRingSize = 20;

std::uint64_t envNumber(const char* name, std::uint64_t fallback, bool* given = nullptr)
{
    const char* text = std::getenv(name);
    if (given)
        *given = text && *text;
    if (!text || !*text)
        return fallback;
    return std::strtoull(text, nullptr, 0);
}

/// VmRSS of this process in kB (0 when /proc is not there).
long residentKb()
{
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("VmRSS:", 0) == 0)
            return std::strtol(line.c_str() + 6, nullptr, 10);
    return 0;
}

// --- The ring buffer of the last actions --------------------------------------------------
// Fixed-size entries so that the crash handler can write them without allocating.

struct ActionRing {
    std::array<std::array<char, 320>, kRingSize> entries{};
    long long next = 0; ///< number of entries ever written
    std::uint64_t seed = 0;
    volatile long long currentAction = -1;

    void add(const std::string& text)
    {
        auto& slot = entries[std::size_t(next % kRingSize)];
        std::snprintf(slot.data(), slot.size(), "%s", text.c_str());
        ++next;
    }
    /// The last entries, oldest first.
    std::string dump() const
    {
        std::string out;
        for (long long i = std::max(0LL, next - kRingSize); i < next; ++i)
            out += std::string("    ") + entries[std::size_t(i % kRingSize)].data() + "\n";
        return out;
    }
};

ActionRing g_ring;

void writeRaw(const char* text)
{
    const ssize_t ignored = ::write(STDERR_FILENO, text, std::strlen(text));
    (void)ignored;
}

extern "C" void onFatalSignal(int signal)
{
    char head[200];
    std::snprintf(head, sizeof head, "\n=== GUI soak: fatal signal %d at action %lld (seed %llu); last actions:\n", signal,
                  static_cast<long long>(g_ring.currentAction), static_cast<unsigned long long>(g_ring.seed));
    writeRaw(head);
    for (long long i = std::max(0LL, g_ring.next - kRingSize); i < g_ring.next; ++i) {
        writeRaw("    ");
        writeRaw(g_ring.entries[std::size_t(i % kRingSize)].data());
        writeRaw("\n");
    }
    // Where it crashed: `addr2line -Cfe <binary> <offset>` turns the (+0x...) offsets into lines.
    writeRaw("  backtrace:\n");
    void* frames[64];
    backtrace_symbols_fd(frames, backtrace(frames, 64), STDERR_FILENO);
    std::signal(signal, SIG_DFL);
    std::raise(signal);
}

void installCrashHandler()
{
    std::signal(SIGABRT, onFatalSignal);
#if !defined(__SANITIZE_ADDRESS__)
    // Under ASan its own SEGV report is the better one; it ends in abort() (abort_on_error).
    std::signal(SIGSEGV, onFatalSignal);
    std::signal(SIGBUS, onFatalSignal);
    std::signal(SIGFPE, onFatalSignal);
#endif
}

std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* fmt, ...)
{
    char buffer[1024];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(buffer, sizeof buffer, fmt, args);
    va_end(args);
    return buffer;
}

std::string join(const std::vector<int>& values, std::size_t limit = 12)
{
    std::string out = "[";
    for (std::size_t i = 0; i < values.size() && i < limit; ++i)
        out += (i ? "," : "") + std::to_string(values[i]);
    if (values.size() > limit)
        out += ",…(" + std::to_string(values.size()) + ")";
    return out + "]";
}

// Qt warnings: the segment model's tester reports through the qt.modeltest category.
QStringList g_modelTesterFailures;
QStringList g_qtWarnings;
QtMessageHandler g_previousHandler = nullptr;

void soakMessageHandler(QtMsgType type, const QMessageLogContext& context, const QString& message)
{
    if (type != QtDebugMsg && type != QtInfoMsg) {
        if (context.category && std::strcmp(context.category, "qt.modeltest") == 0)
            g_modelTesterFailures << message;
        else if (g_qtWarnings.size() < 200)
            g_qtWarnings << message;
    }
    if (g_previousHandler)
        g_previousHandler(type, context, message);
}

// --- The actions --------------------------------------------------------------------------

enum class Kind {
    PlotClick, PlotScrub, PlotDragCut, PlotDragCutEscape, PlotWheel, PlotPan, PlotDoubleClick,
    HeatmapClick,
    TimelineClick, TimelineDragCut, TimelineDragCutEscape,
    ListSelect, ListRename, RenameKey,
    TypeSigma, TypeK, ToggleAutoK, TypeTolerance, UseGroundTruthK,
    Undo, Redo, AddCut, DeleteCut, Merge, Nudge,
    PlayPause, Step, NextPreviousCut, Loop, Rerun,
    OpenDemo, OpenRealClip, OpenClipKey, SaveProjectKey, OpenProjectKey, LoadGroundTruthKey,
    Export, Resize,
    EditWhileSegmenting, EditWhileOpening,
    Count
};

struct KindInfo {
    const char* name;
    int weight;
};

constexpr std::array<KindInfo, std::size_t(Kind::Count)> kKinds{{
    {"PlotClick", 6}, {"PlotScrub", 2}, {"PlotDragCut", 6}, {"PlotDragCutEscape", 3}, {"PlotWheel", 4}, {"PlotPan", 2},
    {"PlotDoubleClick", 1},
    {"HeatmapClick", 4},
    {"TimelineClick", 4}, {"TimelineDragCut", 5}, {"TimelineDragCutEscape", 2},
    {"ListSelect", 5}, {"ListRename", 3}, {"RenameKey", 1},
    {"TypeSigma", 3}, {"TypeK", 3}, {"ToggleAutoK", 1}, {"TypeTolerance", 2}, {"UseGroundTruthK", 1},
    {"Undo", 6}, {"Redo", 4}, {"AddCut", 6}, {"DeleteCut", 4}, {"Merge", 3}, {"Nudge", 5},
    {"PlayPause", 2}, {"Step", 4}, {"NextPreviousCut", 4}, {"Loop", 1}, {"Rerun", 1},
    {"OpenDemo", 1}, {"OpenRealClip", 1}, {"OpenClipKey", 1}, {"SaveProjectKey", 1}, {"OpenProjectKey", 1},
    {"LoadGroundTruthKey", 3},
    {"Export", 1}, {"Resize", 1},
    {"EditWhileSegmenting", 1}, {"EditWhileOpening", 1},
}};

QString demoClip() { return QString::fromStdString((test::demoDataDir() / "demo.amc").string()); }
QString demoTruth() { return QString::fromStdString((test::demoDataDir() / "demo_groundtruth.csv").string()); }
QString shared(const char* relative) { return QString::fromStdString(test::sharedFile(relative).string()); }

/// The driver: one window, one seeded generator, one temporary folder.
class GuiSoak {
public:
    GuiSoak(MainWindow* window, test::SoakDialogs* dialogs, std::uint64_t seed, const QString& folder)
        : m_window(window)
        , m_session(window->session())
        , m_dialogs(dialogs)
        , m_rng(seed)
        , m_folder(folder)
    {
        m_dialogs->coin = [this](int n) { return uniform(0, n - 1); };
        m_dialogs->saveFolder = folder;
        for (const char* clip : {"cmu/86/86_01.amc", "cmu/86/86_09.amc"})
            if (QFileInfo::exists(shared(clip)))
                m_realClips << shared(clip);
        m_realTruth = shared("cmu/86/groundtruth/groundtruth_86_120fps.csv");
        connectSession();
    }

    int uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(m_rng); }
    bool chance(double p) { return std::bernoulli_distribution(p)(m_rng); }

    Kind pick()
    {
        int total = 0;
        for (const KindInfo& k : kKinds)
            total += k.weight;
        int draw = uniform(0, total - 1);
        for (std::size_t i = 0; i < kKinds.size(); ++i) {
            draw -= kKinds[i].weight;
            if (draw < 0)
                return Kind(i);
        }
        return Kind::PlotClick;
    }

    /// Performs one action of `kind`; returns its description with the parameters used
    /// (prefixed "skip:" when the state did not allow it).
    std::string perform(Kind kind);

    /// Waits until no clip read, segmentation or export is pending and the event queue is
    /// drained; false after kIdleTimeoutMs.
    bool waitIdle()
    {
        QElapsedTimer timer;
        timer.start();
        int quiet = 0;
        while (timer.elapsed() < kIdleTimeoutMs) {
            QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
            const bool busy = m_session->isOpeningClip() || m_session->worker()->isBusy() || m_exportPending
                || m_session->exporter()->isRunning();
            if (busy) {
                quiet = 0;
                QTest::qWait(2);
            } else if (++quiet >= 3) {
                return true; // three drained passes in a row: the queued results have landed
            }
        }
        return false;
    }

    /// Every invariant; returns the first violation (empty when all hold).
    std::string checkInvariants();

    std::map<std::string, int> counts, skips;
    std::map<std::string, double> seconds; ///< per kind: the action and the wait for idle
    int exportsDone = 0, projectsSaved = 0, clipsOpened = 0;

private:
    void connectSession()
    {
        QObject::connect(m_session, &EditorSession::exportFinished, [this](const ExportReport& report) {
            m_exportPending = false;
            ++exportsDone;
            m_lastExportErrors = report.errors;
        });
        QObject::connect(m_session, &EditorSession::clipOpened, [this] { ++clipsOpened; });
    }

    CutDocument* doc() const { return m_session->cuts(); }
    const std::vector<int>& cuts() const { return doc()->cuts(); }

    /// Keys go where a user's keyboard sends them: the focused widget of the active window.
    void key(Qt::Key k, Qt::KeyboardModifiers modifiers = Qt::NoModifier)
    {
        ensureActive();
        QTest::keyClick(static_cast<QWidget*>(nullptr), k, modifiers);
    }
    void ensureActive()
    {
        if (QGuiApplication::focusWindow() != m_window->windowHandle()) {
            m_window->activateWindow();
            (void)QTest::qWaitForWindowActive(m_window);
        }
    }
    static bool onScreen(QWidget* widget) { return widget->isVisible() && !widget->visibleRegion().isEmpty(); }

    std::string focusName() const
    {
        QWidget* focus = QApplication::focusWidget();
        return focus ? focus->metaObject()->className() : "none";
    }

    /// Click into a spin box, select all, type `text`, finish with Enter (mostly), Tab or Escape.
    std::string typeInto(QAbstractSpinBox* box, const QString& text)
    {
        QTest::mouseClick(box, Qt::LeftButton, Qt::NoModifier, QPoint(box->width() / 3, box->height() / 2));
        QTest::keyClick(box, Qt::Key_A, Qt::ControlModifier);
        QTest::keyClicks(box, text);
        const int finish = uniform(0, 9);
        const Qt::Key k = finish < 7 ? Qt::Key_Return : finish < 9 ? Qt::Key_Tab : Qt::Key_Escape;
        QTest::keyClick(box, k);
        return k == Qt::Key_Return ? "Enter" : k == Qt::Key_Tab ? "Tab" : "Escape";
    }

    QPoint randomPointIn(const QRectF& r)
    {
        return QPoint(uniform(int(r.left()) + 1, std::max(int(r.left()) + 1, int(r.right()) - 1)),
                      uniform(int(r.top()) + 1, std::max(int(r.top()) + 1, int(r.bottom()) - 1)));
    }

    std::string dragPlotCut(bool escape);
    std::string dragTimelineCut(bool escape);
    std::string selectRows();
    std::string renameInList(bool byKey);
    std::string typeSigma();
    std::string typeK();
    std::string openClip(const QString& path, bool throughDialog);
    std::string openProject();
    std::string exportSegments();
    std::string shortcutEdit();

    MainWindow* m_window;
    EditorSession* m_session;
    test::SoakDialogs* m_dialogs;
    std::mt19937_64 m_rng;
    QString m_folder;
    QStringList m_realClips;
    QString m_realTruth;
    QStringList m_savedProjects;
    bool m_exportPending = false;
    QStringList m_lastExportErrors;
    std::string m_postcondition; ///< what the last action itself found wrong
};

std::string GuiSoak::dragPlotCut(bool escape)
{
    SimilarityPlot* plot = m_window->similarityPlot();
    if (cuts().empty() || !onScreen(plot))
        return "skip: no cut or plot hidden";
    const int cut = uniform(0, int(cuts().size()) - 1);
    const QPoint handle = plot->cutHandleCentre(cut).toPoint();
    if (!plot->rect().contains(handle))
        return format("skip: cut %d handle off screen (zoomed)", cut);
    const int dx = uniform(-220, 220);
    const int steps = uniform(1, 8);
    const CutState before = doc()->state();
    const int undoIndex = m_session->undoStack()->index();
    const bool handEdited = doc()->isHandEdited();
    QTest::mousePress(plot, Qt::LeftButton, Qt::NoModifier, handle);
    QPoint at = handle;
    for (int s = 1; s <= steps; ++s) {
        at = handle + QPoint(dx * s / steps, uniform(-3, 3));
        QTest::mouseMove(plot, at);
    }
    const int live = cut < int(cuts().size()) ? cuts()[std::size_t(cut)] : -1;
    std::string text = format("plot drag cut %d from %d by dx=%d in %d steps (live %d)", cut, before.cuts[std::size_t(cut)], dx, steps, live);
    if (escape) {
        key(Qt::Key_Escape); // to the focused widget: the plot took focus on the press
        QTest::mouseRelease(plot, Qt::LeftButton, Qt::NoModifier, at);
        text += format(", Escape (focus %s) -> %s", focusName().c_str(), join(cuts()).c_str());
        // The drag's postcondition: nothing changed, no undo step left.
        if (!(doc()->state() == before) || m_session->undoStack()->index() != undoIndex || doc()->isHandEdited() != handEdited)
            m_postcondition = format("Escape during a plot drag left a change: cuts %s -> %s, undo index %d -> %d, hand edited %d -> %d",
                                     join(before.cuts).c_str(), join(cuts()).c_str(), undoIndex, m_session->undoStack()->index(),
                                     int(handEdited), int(doc()->isHandEdited()));
    } else {
        QTest::mouseRelease(plot, Qt::LeftButton, Qt::NoModifier, at);
        text += format(", released -> %s", join(cuts()).c_str());
        if (m_session->undoStack()->index() > undoIndex + 1)
            m_postcondition = format("one plot drag pushed %d undo steps", m_session->undoStack()->index() - undoIndex);
    }
    return text;
}

std::string GuiSoak::dragTimelineCut(bool escape)
{
    TimelineWidget* timeline = m_window->timeline();
    if (cuts().empty() || !onScreen(timeline))
        return "skip: no cut or timeline hidden";
    const int cut = uniform(0, int(cuts().size()) - 1);
    const QPoint handle(int(std::lround(timeline->frameToX(cuts()[std::size_t(cut)]))), timeline->height() - 14);
    const int dx = uniform(-150, 150);
    const int steps = uniform(1, 6);
    const CutState before = doc()->state();
    const int undoIndex = m_session->undoStack()->index();
    const bool handEdited = doc()->isHandEdited();
    QTest::mousePress(timeline, Qt::LeftButton, Qt::NoModifier, handle);
    QPoint at = handle;
    for (int s = 1; s <= steps; ++s) {
        at = handle + QPoint(dx * s / steps, 0);
        QTest::mouseMove(timeline, at);
    }
    std::string text = format("timeline drag near cut %d (frame %d, x %d) by dx=%d in %d steps", cut, before.cuts[std::size_t(cut)], handle.x(), dx, steps);
    if (escape) {
        key(Qt::Key_Escape);
        QTest::mouseRelease(timeline, Qt::LeftButton, Qt::NoModifier, at);
        text += format(", Escape (focus %s) -> %s", focusName().c_str(), join(cuts()).c_str());
        if (!(doc()->state() == before) || m_session->undoStack()->index() != undoIndex || doc()->isHandEdited() != handEdited)
            m_postcondition = format("Escape during a timeline drag left a change: cuts %s -> %s, undo index %d -> %d",
                                     join(before.cuts).c_str(), join(cuts()).c_str(), undoIndex, m_session->undoStack()->index());
    } else {
        QTest::mouseRelease(timeline, Qt::LeftButton, Qt::NoModifier, at);
        text += format(", released -> %s", join(cuts()).c_str());
        if (m_session->undoStack()->index() > undoIndex + 1)
            m_postcondition = format("one timeline drag pushed %d undo steps", m_session->undoStack()->index() - undoIndex);
    }
    return text;
}

std::string GuiSoak::selectRows()
{
    QTableView* table = m_window->segmentList()->table();
    const int rows = m_window->segmentModel()->rowCount();
    if (rows == 0 || !onScreen(table))
        return "skip: no rows or list hidden";
    const int row = uniform(0, rows - 1);
    const int modifier = uniform(0, 5);
    const Qt::KeyboardModifiers mods = modifier == 4 ? Qt::ShiftModifier : modifier == 5 ? Qt::ControlModifier : Qt::NoModifier;
    const QModelIndex index = m_window->segmentModel()->index(row, uniform(0, SegmentListModel::ColumnCount - 1));
    table->scrollTo(index);
    QTest::mouseClick(table->viewport(), Qt::LeftButton, mods, table->visualRect(index).center());
    return format("list click row %d col %d%s -> selected %s, playhead %d", row, index.column(),
                  mods == Qt::ShiftModifier ? " +Shift" : mods == Qt::ControlModifier ? " +Ctrl" : "",
                  join(m_window->selectedSegments()).c_str(), m_window->playback()->frame());
}

std::string GuiSoak::renameInList(bool byKey)
{
    static const char* const names[] = {"walk", "run", "jump", "Motion A", "kick", "squat", "punch", "tänze", "x", "walk "};
    QTableView* table = m_window->segmentList()->table();
    const int rows = m_window->segmentModel()->rowCount();
    if (rows == 0 || !onScreen(table))
        return "skip: no rows or list hidden";
    int row = m_window->currentSegment();
    if (!byKey) {
        row = uniform(0, rows - 1);
        const QModelIndex index = m_window->segmentModel()->index(row, SegmentListModel::LabelColumn);
        table->scrollTo(index);
        const QPoint centre = table->visualRect(index).center();
        QTest::mouseClick(table->viewport(), Qt::LeftButton, Qt::NoModifier, centre);
        QTest::mouseDClick(table->viewport(), Qt::LeftButton, Qt::NoModifier, centre);
    } else {
        key(Qt::Key_F2);
    }
    QWidget* editor = QApplication::focusWidget();
    if (!editor || editor == table || !table->isAncestorOf(editor))
        return format("rename row %d%s: no editor opened (focus %s)", row, byKey ? " by F2" : "", focusName().c_str());
    const QString name = QString::fromUtf8(names[uniform(0, int(std::size(names)) - 1)]);
    QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
    for (const QChar ch : name) {
        // QTest::keyClicks maps only ASCII to keys; a letter like ä goes with its own text.
        if (ch.unicode() < 128)
            QTest::keyClick(editor, char(ch.unicode()));
        else
            QTest::sendKeyEvent(QTest::Click, editor, Qt::Key(ch.toUpper().unicode()), QString(ch), Qt::NoModifier);
    }
    const bool cancel = chance(0.15);
    QTest::keyClick(editor, cancel ? Qt::Key_Escape : Qt::Key_Return);
    QCoreApplication::processEvents(); // the delegate commits through a queued call
    return format("rename row %d%s to \"%s\" %s -> \"%s\"", row, byKey ? " by F2" : " by double-click", name.toStdString().c_str(),
                  cancel ? "Escape" : "Enter", row < doc()->segmentCount() ? doc()->segmentName(row).toStdString().c_str() : "?");
}

std::string GuiSoak::typeSigma()
{
    QDoubleSpinBox* box = m_window->parameterPanel()->sigmaFramesBox();
    if (!box->isEnabled() || !onScreen(box))
        return "skip: sigma box disabled or hidden";
    const int sigma = uniform(0, 9) == 0 ? uniform(1, 20) : uniform(30, 400);
    const std::string finish = typeInto(box, QString::number(sigma));
    return format("type sigma %d + %s -> params sigma %.0f, job %llu", sigma, finish.c_str(), m_session->params().sigmaFrames,
                  static_cast<unsigned long long>(m_session->worker()->latestJobId()));
}

std::string GuiSoak::typeK()
{
    QSpinBox* box = m_window->parameterPanel()->kBox();
    if (!box->isEnabled() || !onScreen(box))
        return "skip: K box disabled (automatic K) or hidden";
    const int k = uniform(1, 14);
    const std::string finish = typeInto(box, QString::number(k));
    return format("type K %d + %s -> params K %d, job %llu", k, finish.c_str(), m_session->params().k,
                  static_cast<unsigned long long>(m_session->worker()->latestJobId()));
}

std::string GuiSoak::openClip(const QString& path, bool throughDialog)
{
    const int questions = m_dialogs->saveQuestions;
    bool started = false;
    if (throughDialog) {
        m_dialogs->nextFile = path;
        key(Qt::Key_O, Qt::ControlModifier);
        m_dialogs->nextFile.clear();
        started = m_session->isOpeningClip();
    } else {
        started = m_session->openClip(path);
    }
    return format("open clip %s%s: %s%s", QFileInfo(path).fileName().toStdString().c_str(), throughDialog ? " by Ctrl+O" : " by openClip",
                  started ? "reading" : "not started", m_dialogs->saveQuestions > questions ? " (asked to save)" : "");
}

std::string GuiSoak::openProject()
{
    if (m_savedProjects.isEmpty())
        return "skip: no project saved yet";
    const QString path = m_savedProjects[uniform(0, int(m_savedProjects.size()) - 1)];
    if (!QFileInfo::exists(path))
        return "skip: project gone";
    m_dialogs->nextFile = path;
    key(Qt::Key_O, Qt::ControlModifier | Qt::ShiftModifier);
    m_dialogs->nextFile.clear();
    return format("open project %s by Ctrl+Shift+O: %s", QFileInfo(path).fileName().toStdString().c_str(),
                  m_session->isOpeningClip() ? "reading" : "not started");
}

std::string GuiSoak::exportSegments()
{
    if (!m_session->hasClip())
        return "skip: no clip";
    const QString folder = QDir(m_folder).filePath(QStringLiteral("export%1").arg(uniform(0, 1)));
    QDir().mkpath(folder);
    const int asked = m_dialogs->confirmsAnswered;
    const bool started = m_session->startExport(m_session->exportRequest(folder));
    m_exportPending = started;
    return format("export %d segments to %s: %s%s", doc()->segmentCount(), QFileInfo(folder).fileName().toStdString().c_str(),
                  started ? "started" : "not started", m_dialogs->confirmsAnswered > asked ? (m_dialogs->answer ? " (overwrite: yes)" : " (overwrite: no)") : "");
}

/// One of the editing keys, for the compound actions.
std::string GuiSoak::shortcutEdit()
{
    switch (uniform(0, 3)) {
    case 0: key(Qt::Key_C); return "C";
    case 1: key(Qt::Key_Period); return ".";
    case 2: key(Qt::Key_Delete); return "Delete";
    default: key(Qt::Key_M); return "M";
    }
}

std::string GuiSoak::perform(Kind kind)
{
    m_postcondition.clear();
    SimilarityPlot* plot = m_window->similarityPlot();
    TimelineWidget* timeline = m_window->timeline();
    const bool clip = m_session->hasClip();
    switch (kind) {
    case Kind::PlotClick: {
        if (!clip || !onScreen(plot))
            return "skip: no clip or plot hidden";
        const QPoint p = randomPointIn(plot->plotRect());
        QTest::mouseClick(plot, Qt::LeftButton, Qt::NoModifier, p);
        return format("plot click (%d,%d) -> playhead %d", p.x(), p.y(), m_window->playback()->frame());
    }
    case Kind::PlotScrub: {
        if (!clip || !onScreen(plot))
            return "skip: no clip or plot hidden";
        const QRectF r = plot->plotRect();
        const QPoint from = randomPointIn(r), to = randomPointIn(r);
        QTest::mousePress(plot, Qt::LeftButton, Qt::NoModifier, from);
        for (int s = 1; s <= 5; ++s)
            QTest::mouseMove(plot, from + (to - from) * s / 5);
        QTest::mouseRelease(plot, Qt::LeftButton, Qt::NoModifier, to);
        return format("plot scrub x %d -> %d -> playhead %d", from.x(), to.x(), m_window->playback()->frame());
    }
    case Kind::PlotDragCut: return dragPlotCut(false);
    case Kind::PlotDragCutEscape: return dragPlotCut(true);
    case Kind::PlotWheel: {
        if (!clip || !onScreen(plot))
            return "skip: no clip or plot hidden";
        const QPoint p = randomPointIn(plot->plotRect());
        const int notches = uniform(-3, 3);
        const bool shift = chance(0.25);
        QWheelEvent wheel(QPointF(p), QPointF(plot->mapToGlobal(p)), QPoint(), QPoint(0, notches * 120), Qt::NoButton,
                          shift ? Qt::ShiftModifier : Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(plot, &wheel);
        return format("plot wheel %+d notches%s at x %d -> view [%.1f, %.1f]", notches, shift ? " +Shift (pan)" : "", p.x(), plot->viewStart(),
                      plot->viewEnd());
    }
    case Kind::PlotPan: {
        if (!clip || !onScreen(plot))
            return "skip: no clip or plot hidden";
        const QPoint from = randomPointIn(plot->plotRect());
        const QPoint to = from + QPoint(uniform(-200, 200), 0);
        const Qt::MouseButton button = chance(0.5) ? Qt::RightButton : Qt::MiddleButton;
        QTest::mousePress(plot, button, Qt::NoModifier, from);
        QTest::mouseMove(plot, (from + to) / 2);
        QTest::mouseMove(plot, to);
        QTest::mouseRelease(plot, button, Qt::NoModifier, to);
        return format("plot pan dx %d -> view [%.1f, %.1f]", to.x() - from.x(), plot->viewStart(), plot->viewEnd());
    }
    case Kind::PlotDoubleClick: {
        if (!clip || !onScreen(plot))
            return "skip: no clip or plot hidden";
        const QPoint p = randomPointIn(plot->plotRect());
        QTest::mouseDClick(plot, Qt::LeftButton, Qt::NoModifier, p);
        return format("plot double-click (%d,%d) -> view [%.1f, %.1f]", p.x(), p.y(), plot->viewStart(), plot->viewEnd());
    }
    case Kind::HeatmapClick: {
        MsgHeatmap* heatmap = m_window->heatmap();
        if (!clip || !onScreen(heatmap) || heatmap->imageRect().width() < 4)
            return "skip: no graph or heatmap hidden";
        const QPoint p = randomPointIn(heatmap->imageRect());
        QTest::mouseMove(heatmap, p);
        QTest::mouseClick(heatmap, Qt::LeftButton, Qt::NoModifier, p);
        return format("heatmap click (%d,%d) -> playhead %d", p.x(), p.y(), m_window->playback()->frame());
    }
    case Kind::TimelineClick: {
        if (!clip || !onScreen(timeline))
            return "skip: no clip or timeline hidden";
        const QPoint p(uniform(0, timeline->width() - 1), uniform(timeline->height() / 2, timeline->height() - 1));
        QTest::mouseClick(timeline, Qt::LeftButton, Qt::NoModifier, p);
        return format("timeline click (%d,%d) -> playhead %d", p.x(), p.y(), m_window->playback()->frame());
    }
    case Kind::TimelineDragCut: return dragTimelineCut(false);
    case Kind::TimelineDragCutEscape: return dragTimelineCut(true);
    case Kind::ListSelect: return selectRows();
    case Kind::ListRename: return renameInList(false);
    case Kind::RenameKey: return clip ? renameInList(true) : "skip: no clip";
    case Kind::TypeSigma: return typeSigma();
    case Kind::TypeK: return typeK();
    case Kind::ToggleAutoK: {
        QCheckBox* autoK = nullptr;
        for (QCheckBox* box : m_window->parameterPanel()->findChildren<QCheckBox*>())
            if (box->text().contains(QStringLiteral("K automatically")))
                autoK = box;
        if (!autoK || !onScreen(autoK))
            return "skip: automatic K box hidden";
        QTest::mouseClick(autoK, Qt::LeftButton, Qt::NoModifier, QPoint(8, autoK->height() / 2));
        return format("click automatic K -> %s", autoK->isChecked() ? "on" : "off");
    }
    case Kind::TypeTolerance: {
        QDoubleSpinBox* box = m_window->groundTruthPanel()->toleranceBox();
        if (!box->isEnabled() || !onScreen(box))
            return "skip: tolerance box disabled or hidden";
        const double seconds = uniform(0, 30) / 10.0;
        const std::string finish = typeInto(box, QString::number(seconds, 'f', 1));
        return format("type tolerance %.1f + %s -> session %.2f", seconds, finish.c_str(), m_session->toleranceSeconds());
    }
    case Kind::UseGroundTruthK: {
        QPushButton* button = m_window->groundTruthPanel()->useKButton();
        if (!onScreen(button) || !button->isEnabled())
            return "skip: no K offered";
        QTest::mouseClick(button, Qt::LeftButton);
        return format("click \"%s\" -> K %d", button->text().toStdString().c_str(), m_session->params().k);
    }
    case Kind::Undo: {
        key(Qt::Key_Z, Qt::ControlModifier);
        return format("Ctrl+Z (focus %s) -> undo index %d, cuts %s", focusName().c_str(), m_session->undoStack()->index(), join(cuts()).c_str());
    }
    case Kind::Redo: {
        key(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        return format("Ctrl+Shift+Z (focus %s) -> undo index %d, cuts %s", focusName().c_str(), m_session->undoStack()->index(),
                      join(cuts()).c_str());
    }
    case Kind::AddCut: {
        const int at = m_window->playback()->frame();
        key(Qt::Key_C);
        return format("C at playhead %d (focus %s) -> cuts %s", at, focusName().c_str(), join(cuts()).c_str());
    }
    case Kind::DeleteCut: {
        const int segment = m_window->currentSegment();
        key(Qt::Key_Delete);
        return format("Delete in segment %d (focus %s) -> cuts %s", segment, focusName().c_str(), join(cuts()).c_str());
    }
    case Kind::Merge: {
        const std::vector<int> selected = m_window->selectedSegments();
        key(Qt::Key_M);
        return format("M with selection %s, current %d -> cuts %s", join(selected).c_str(), m_window->currentSegment(), join(cuts()).c_str());
    }
    case Kind::Nudge: {
        const int which = uniform(0, 3);
        const int segment = m_window->currentSegment();
        static const char* const names[] = {",", ".", "Shift+,", "Shift+."};
        key(which % 2 == 0 ? Qt::Key_Comma : Qt::Key_Period, which >= 2 ? Qt::ShiftModifier : Qt::NoModifier);
        return format("%s in segment %d -> cuts %s, playhead %d", names[which], segment, join(cuts()).c_str(), m_window->playback()->frame());
    }
    case Kind::PlayPause: {
        key(Qt::Key_Space);
        const int ms = uniform(20, 250);
        QTest::qWait(ms);
        const bool pauseAgain = chance(0.75);
        if (pauseAgain && m_window->playback()->isPlaying())
            key(Qt::Key_Space);
        return format("Space, %d ms%s -> %s at %d", ms, pauseAgain ? ", Space" : "", m_window->playback()->isPlaying() ? "playing" : "paused",
                      m_window->playback()->frame());
    }
    case Kind::Step: {
        const bool forward = chance(0.5);
        const int presses = uniform(1, 5);
        for (int i = 0; i < presses; ++i)
            key(forward ? Qt::Key_Right : Qt::Key_Left);
        return format("%s x%d (focus %s) -> playhead %d", forward ? "Right" : "Left", presses, focusName().c_str(), m_window->playback()->frame());
    }
    case Kind::NextPreviousCut: {
        const bool next = chance(0.5);
        key(next ? Qt::Key_BracketRight : Qt::Key_BracketLeft);
        return format("%s -> playhead %d", next ? "]" : "[", m_window->playback()->frame());
    }
    case Kind::Loop: {
        key(Qt::Key_L);
        return format("L -> looping %d", int(m_window->playback()->isLooping()));
    }
    case Kind::Rerun: {
        key(Qt::Key_F5);
        return format("F5 -> job %llu", static_cast<unsigned long long>(m_session->worker()->latestJobId()));
    }
    case Kind::OpenDemo: return openClip(demoClip(), false);
    case Kind::OpenRealClip: {
        if (m_realClips.isEmpty())
            return openClip(demoClip(), true);
        return openClip(m_realClips[uniform(0, int(m_realClips.size()) - 1)], chance(0.5));
    }
    case Kind::OpenClipKey: return openClip(chance(0.5) || m_realClips.isEmpty() ? demoClip() : m_realClips[0], true);
    case Kind::SaveProjectKey: {
        if (!clip)
            return "skip: no clip";
        m_dialogs->saveName = QStringLiteral("soak%1.mcproj").arg(uniform(0, 2));
        const int pickers = m_dialogs->savePickers;
        key(Qt::Key_S, Qt::ControlModifier);
        const QString saved = m_session->projectPath();
        if (!saved.isEmpty() && QFileInfo::exists(saved) && !m_savedProjects.contains(saved))
            m_savedProjects << saved;
        ++projectsSaved;
        return format("Ctrl+S%s -> %s, modified %d", m_dialogs->savePickers > pickers ? " (save as)" : "",
                      QFileInfo(saved).fileName().toStdString().c_str(), int(m_session->isModified()));
    }
    case Kind::OpenProjectKey: return openProject();
    case Kind::LoadGroundTruthKey: {
        if (!clip)
            return "skip: no clip";
        const bool demo = m_session->trialName() == QLatin1String("demo");
        const QString truth = demo ? demoTruth() : m_realTruth;
        if (!demo && !QFileInfo::exists(truth))
            return "skip: no ground truth for this clip";
        m_dialogs->nextFile = truth;
        key(Qt::Key_G, Qt::ControlModifier);
        m_dialogs->nextFile.clear();
        return format("Ctrl+G %s -> %s", QFileInfo(truth).fileName().toStdString().c_str(), m_session->groundTruth() ? "loaded" : "none");
    }
    case Kind::Export: return exportSegments();
    case Kind::Resize: {
        const QSize size(uniform(900, 1280), uniform(640, 1000));
        m_window->resize(size);
        QTest::qWait(10);
        return format("resize to %dx%d", size.width(), size.height());
    }
    case Kind::EditWhileSegmenting: {
        // A parameter change and, before its result is back, a hand edit: the result must
        // then ask before replacing the edit (answered by the seeded coin).
        const std::string typed = chance(0.5) ? typeK() : typeSigma();
        const std::string edit = shortcutEdit();
        return typed + format(", then %s before the result (busy %d)", edit.c_str(), int(m_session->worker()->isBusy()));
    }
    case Kind::EditWhileOpening: {
        // Edits made while another clip is read: the window stays usable and, once the read
        // ends, asks again about the unsaved edits.
        const std::string opened = openClip(chance(0.5) || m_realClips.isEmpty() ? demoClip() : m_realClips.back(), false);
        const std::string edit = shortcutEdit();
        return opened + format(", then %s while reading (opening %d)", edit.c_str(), int(m_session->isOpeningClip()));
    }
    case Kind::Count: break;
    }
    return "?";
}

std::string GuiSoak::checkInvariants()
{
    if (!m_postcondition.empty())
        return m_postcondition;
    if (!m_dialogs->errors.isEmpty())
        return "an error was shown: " + m_dialogs->errors.join(QStringLiteral(" | ")).toStdString();
    if (!m_lastExportErrors.isEmpty())
        return "the export failed: " + m_lastExportErrors.join(QStringLiteral(" | ")).toStdString();
    if (!g_modelTesterFailures.isEmpty())
        return "QAbstractItemModelTester: " + g_modelTesterFailures.join(QStringLiteral(" | ")).toStdString();
    if (QWidget* modal = QApplication::activeModalWidget())
        return std::string("a modal widget is open: ") + modal->metaObject()->className() + " " + modal->windowTitle().toStdString();
    if (QWidget* popup = QApplication::activePopupWidget())
        return std::string("a popup is open: ") + popup->metaObject()->className();

    const CutDocument* d = doc();
    const std::vector<int>& c = d->cuts();
    const int first = d->firstFrame(), last = d->lastFrame();
    for (std::size_t i = 0; i < c.size(); ++i) {
        if (c[i] <= first || c[i] > last)
            return format("cut %zu = %d outside (%d, %d]: %s", i, c[i], first, last, join(c, 100).c_str());
        if (i > 0 && c[i] <= c[i - 1])
            return format("cuts not strictly increasing at %zu: %s", i, join(c, 100).c_str());
    }
    const int segments = d->segmentCount();
    if (segments != int(c.size()) + 1)
        return format("segment count %d != cuts + 1 (%zu)", segments, c.size() + 1);
    if (int(d->state().labels.size()) != segments || int(d->state().names.size()) != segments)
        return format("labels %zu / names %lld for %d segments", d->state().labels.size(), static_cast<long long>(d->state().names.size()), segments);

    // The segment list shows exactly the document's segments.
    const SegmentListModel* model = m_window->segmentModel();
    const int rows = model->rowCount();
    if (d->hasClip() ? rows != segments : rows != 0)
        return format("segment list has %d rows for %d segments (clip %d)", rows, segments, int(d->hasClip()));
    for (int r = 0; r < rows; ++r) {
        const int start = model->data(model->index(r, SegmentListModel::StartColumn)).toInt();
        const int end = model->data(model->index(r, SegmentListModel::EndColumn)).toInt();
        const int startRole = model->data(model->index(r, 0), SegmentListModel::FirstFrameRole).toInt();
        const QString label = model->data(model->index(r, SegmentListModel::LabelColumn)).toString();
        if (start != d->segmentFirst(r) || end != d->segmentLast(r) || startRole != start)
            return format("segment list row %d shows %d-%d, the document %d-%d", r, start, end, d->segmentFirst(r), d->segmentLast(r));
        if (label != d->segmentName(r))
            return format("segment list row %d label \"%s\" != \"%s\"", r, label.toStdString().c_str(), d->segmentName(r).toStdString().c_str());
    }

    // Every view shows the document's cuts.
    const SegmentOverlay& overlay = m_window->overlay();
    if (overlay.cuts != c || overlay.labels != d->state().labels || overlay.firstFrame != first || overlay.lastFrame != last)
        return format("window overlay cuts %s [%d, %d] != document %s [%d, %d]", join(overlay.cuts).c_str(), overlay.firstFrame,
                      overlay.lastFrame, join(c).c_str(), first, last);
    if (m_window->similarityPlot()->overlay().cuts != c)
        return format("plot overlay cuts %s != document %s", join(m_window->similarityPlot()->overlay().cuts).c_str(), join(c).c_str());

    // The run shown: never newer than the newest job, and, unless hand edited, its cuts.
    if (const auto run = m_session->lastOutput()) {
        if (run->jobId > m_session->worker()->latestJobId())
            return format("run shown is job %llu, newest job %llu", static_cast<unsigned long long>(run->jobId),
                          static_cast<unsigned long long>(m_session->worker()->latestJobId()));
        if (!d->isHandEdited() && run->result.cuts != c)
            return format("not hand edited, but run %llu's cuts %s != document %s", static_cast<unsigned long long>(run->jobId),
                          join(run->result.cuts).c_str(), join(c).c_str());
    }

    // The scores are a direct core evaluation of the cuts on screen.
    const auto& truth = m_session->groundTruth();
    const auto& evaluation = m_session->evaluation();
    if (truth.has_value() != evaluation.has_value())
        return format("ground truth %d but evaluation %d", int(truth.has_value()), int(evaluation.has_value()));
    if (truth) {
        EvaluationOptions options;
        options.toleranceSeconds = m_session->toleranceSeconds();
        options.fps = m_session->hasClip() ? m_session->clip()->motion.fps : 120.0;
        const CutEvaluation direct = evaluateCuts(c, *truth, options);
        if (direct.precision != evaluation->precision || direct.recall != evaluation->recall || direct.f1 != evaluation->f1
            || direct.correct != evaluation->correct || direct.reported != evaluation->reported)
            return format("evaluation P/R/F1 %.3f/%.3f/%.3f (correct %d of %d) != direct %.3f/%.3f/%.3f (correct %d of %d), tolerance %.2f s",
                          evaluation->precision, evaluation->recall, evaluation->f1, evaluation->correct, evaluation->reported, direct.precision,
                          direct.recall, direct.f1, direct.correct, direct.reported, options.toleranceSeconds);
        if (overlay.cutMatched != direct.reportedMatched)
            return "the overlay's matched cuts differ from the evaluation's";
    }

    // View state: the playhead inside the clip, the title's modified mark.
    if (m_session->hasClip()) {
        const int playhead = m_window->playback()->frame();
        if (playhead < first || playhead > last)
            return format("playhead %d outside [%d, %d]", playhead, first, last);
        if (m_window->currentSegment() < 0 || m_window->currentSegment() >= segments)
            return format("current segment %d of %d", m_window->currentSegment(), segments);
    }
    if (m_window->isWindowModified() != m_session->isModified())
        return format("window modified mark %d != session modified %d", int(m_window->isWindowModified()), int(m_session->isModified()));
    return {};
}

// --- Found by this soak -------------------------------------------------------------------
// "Stale segment rows painted during a document change" (seed 1, action 248; seed 7, action
// 3884): CutDocument::changed reached EditorSession's evaluate() before SegmentListModel,
// and a synchronous repaint from there (the F1 bar's setValue, or the header sizing every
// row when the current row moved) asked data() for rows the document no longer had. Fixed:
// the model opens its reset on CutDocument::aboutToChange, before the cuts change. The
// regression tests below are the soak's minimal reproductions.

// --- The test -----------------------------------------------------------------------------

class GuiSoakTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        ASSERT_TRUE(folder.isValid());
        MainWindow::Options options;
        options.restoreSettings = false;
        options.dialogs = &dialogs;
        window = std::make_unique<MainWindow>(options);
        window->resize(1280, 900);
        window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
        window->activateWindow();
        ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
    }

    void TearDown() override
    {
        if (window) {
            window->playback()->pause();
            window.reset();
        }
    }

    void openDemoAndWait()
    {
        QSignalSpy applied(window->session(), &EditorSession::segmentationApplied);
        ASSERT_TRUE(window->session()->openClip(demoClip()));
        ASSERT_TRUE(applied.wait(kIdleTimeoutMs));
    }

    QTemporaryDir folder;
    test::SoakDialogs dialogs;
    std::unique_ptr<MainWindow> window;
};

TEST_F(GuiSoakTest, SeededRandomActionsKeepEveryInvariant)
{
    bool seedGiven = false;
    const std::uint64_t seed = envNumber("MOTIONCUTS_SOAK_SEED", kDefaultSeed, &seedGiven);
    const int actions = int(envNumber("MOTIONCUTS_SOAK_ACTIONS", kDefaultActions));
    const bool verbose = envNumber("MOTIONCUTS_SOAK_VERBOSE", 0) != 0;
    std::printf("GUI soak: seed %llu (%s), %d actions; replay with MOTIONCUTS_SOAK_SEED=%llu MOTIONCUTS_SOAK_ACTIONS=%d\n",
                static_cast<unsigned long long>(seed), seedGiven ? "MOTIONCUTS_SOAK_SEED" : "default", actions,
                static_cast<unsigned long long>(seed), actions);
    std::fflush(stdout);
    g_ring = ActionRing{};
    g_ring.seed = seed;
    installCrashHandler();
    g_modelTesterFailures.clear();
    g_qtWarnings.clear();
    g_previousHandler = qInstallMessageHandler(soakMessageHandler);
    QAbstractItemModelTester tester(window->segmentModel(), QAbstractItemModelTester::FailureReportingMode::Warning);

    GuiSoak soak(window.get(), &dialogs, seed, folder.path());
    openDemoAndWait();
    ASSERT_TRUE(soak.waitIdle());
    {
        const std::string violation = soak.checkInvariants();
        ASSERT_TRUE(violation.empty()) << "before the first action: " << violation;
    }

    QElapsedTimer elapsed;
    elapsed.start();
    std::vector<std::pair<int, long>> rss{{0, residentKb()}};
    int done = 0;
    std::string failure;
    for (int i = 0; i < actions; ++i) {
        const Kind kind = soak.pick();
        g_ring.currentAction = i;
        g_ring.add(format("#%d %s: (running)", i, kKinds[std::size_t(kind)].name));
        if (verbose) {
            std::printf("#%d %s\n", i, kKinds[std::size_t(kind)].name);
            std::fflush(stdout);
        }
        QElapsedTimer actionTime;
        actionTime.start();
        const std::string description = soak.perform(kind);
        // Replace the "(running)" entry with what was done.
        --g_ring.next;
        g_ring.add(format("#%d %s: %s", i, kKinds[std::size_t(kind)].name, description.c_str()));
        ++(description.rfind("skip:", 0) == 0 ? soak.skips : soak.counts)[kKinds[std::size_t(kind)].name];
        std::string violation;
        if (!soak.waitIdle())
            violation = format("the window did not become idle within %d s (opening %d, worker busy %d, export running %d)", kIdleTimeoutMs / 1000,
                               int(window->session()->isOpeningClip()), int(window->session()->worker()->isBusy()),
                               int(window->session()->exporter()->isRunning()));
        else
            violation = soak.checkInvariants();
        soak.seconds[kKinds[std::size_t(kind)].name] += actionTime.elapsed() / 1000.0;
        done = i + 1;
        if (!violation.empty()) {
            failure = format("GUI soak invariant violated after action %d (seed %llu): %s\n", i, static_cast<unsigned long long>(seed),
                             violation.c_str())
                + "  last actions (oldest first):\n" + g_ring.dump()
                + format("  replay: MOTIONCUTS_SOAK_SEED=%llu MOTIONCUTS_SOAK_ACTIONS=%d\n", static_cast<unsigned long long>(seed), i + 1);
            break;
        }
        if (done % kRssEvery == 0) {
            rss.emplace_back(done, residentKb());
            std::printf("GUI soak: %d actions, %.1f s, VmRSS %ld kB\n", done, elapsed.elapsed() / 1000.0, rss.back().second);
            std::fflush(stdout);
        }
    }
    if (rss.back().first != done)
        rss.emplace_back(done, residentKb());
    const double seconds = elapsed.elapsed() / 1000.0;
    window->playback()->pause();

    std::printf("GUI soak summary: seed %llu, %d actions in %.1f s (%.1f actions/s)\n", static_cast<unsigned long long>(seed), done, seconds,
                done / std::max(seconds, 1e-9));
    std::printf("  per kind (done / skipped, seconds):");
    int column = 0;
    for (const KindInfo& k : kKinds)
        std::printf("%s %s %d/%d %.1fs", column++ % 5 == 0 ? "\n   " : ",", k.name, soak.counts[k.name], soak.skips[k.name], soak.seconds[k.name]);
    std::printf("\n  clips opened %d, projects saved %d, exports %d, questions answered %d (yes %d), save questions %d\n", soak.clipsOpened,
                soak.projectsSaved, soak.exportsDone, dialogs.confirmsAnswered, dialogs.confirmsYes, dialogs.saveQuestions);
    std::printf("  VmRSS samples (actions: kB):");
    for (const auto& [at, kb] : rss)
        std::printf(" %d:%ld", at, kb);
    std::printf("\n  VmRSS first %ld kB, last %ld kB (%+ld kB)\n", rss.front().second, rss.back().second, rss.back().second - rss.front().second);
    if (!g_qtWarnings.isEmpty()) {
        std::printf("  Qt warnings: %lld, first: %s\n", static_cast<long long>(g_qtWarnings.size()), g_qtWarnings.first().toStdString().c_str());
    }
    std::fflush(stdout);
    qInstallMessageHandler(g_previousHandler);
    if (!failure.empty())
        FAIL() << failure;
}

// The minimal reproductions of the stale-rows bug, without randomness: demo clip, its ground
// truth, a dirty segment table, then a document change that drops segments.
class StaleRowsTest : public GuiSoakTest {
protected:
    void SetUp() override
    {
        GuiSoakTest::SetUp();
        SegmentationParams params = window->session()->params();
        params.k = 6;
        params.autoK = false;
        window->session()->setParams(params);
        openDemoAndWait();
        ASSERT_GE(window->session()->cuts()->segmentCount(), 4);
        QTest::qWait(50); // everything painted once
    }
    void loadGroundTruth()
    {
        ASSERT_TRUE(window->session()->openGroundTruth(demoTruth()));
        ASSERT_TRUE(window->groundTruthDock()->isVisible());
        QTest::qWait(50);
    }
};

TEST_F(StaleRowsTest, TheSegmentListNeverReportsMoreRowsThanTheDocumentHasSegments)
{
    // Whoever is told about a cut change first (here: the scores) may paint the whole window;
    // the segment list must then already agree with the document.
    loadGroundTruth();
    int worst = 0;
    QObject::connect(window->session(), &EditorSession::evaluationChanged, window.get(), [&] {
        worst = std::max(worst, window->segmentModel()->rowCount() - window->session()->cuts()->segmentCount());
    });
    ASSERT_TRUE(window->session()->removeCut(0));
    EXPECT_EQ(worst, 0) << "SegmentListModel::rowCount() exceeded the document's segments while CutDocument::changed was "
                           "being delivered: data() would read CutDocument::segmentFirst() out of range";
}

TEST_F(StaleRowsTest, ReopeningTheClipWhileALaterSegmentIsCurrentDoesNotDriveTheListWithStaleRows)
{
    // The soak's second crash (seed 7, action 3884: SIGSEGV in CutDocument::segmentFirst from
    // SegmentListModel::data from QStyledItemDelegate::sizeHint from QTableView::
    // sizeHintForColumn from QHeaderView::visualRegionForSelection from
    // QItemSelectionModel::setCurrentIndex from SegmentListView::setCurrentSegment from
    // MainWindow::updateOverlay from evaluate() during CutDocument::reset) needs the header
    // to lay out its contents at that moment, which depends on timing. What it rests on is
    // deterministic: while the new clip's document is being announced, the window moves the
    // list's current row while the model still has the old clip's rows.
    ASSERT_FALSE(window->session()->groundTruth()); // no ground truth needed
    QTableView* table = window->segmentList()->table();
    const QRect cell = table->visualRect(window->segmentModel()->index(3, SegmentListModel::StartColumn));
    QTest::mouseClick(table->viewport(), Qt::LeftButton, Qt::NoModifier, cell.center()); // segment 4 is current
    ASSERT_EQ(window->currentSegment(), 3);
    int worst = 0;
    QObject::connect(table->selectionModel(), &QItemSelectionModel::currentChanged, window.get(), [&] {
        worst = std::max(worst, window->segmentModel()->rowCount() - window->session()->cuts()->segmentCount());
    });
    QSignalSpy opened(window->session(), &EditorSession::clipOpened);
    ASSERT_TRUE(window->session()->openClip(demoClip()));
    ASSERT_TRUE(opened.wait(kIdleTimeoutMs));
    EXPECT_EQ(worst, 0) << "the segment list's current row was moved while its model had " << worst
                        << " more rows than the document has segments (the header may then ask data() for all of them)";
}

TEST_F(StaleRowsTest, ReopeningTheClipWithAGroundTruthLoadedDoesNotPaintStaleRows)
{
    // Crashes (SIGSEGV in CutDocument::segmentFirst from SegmentListModel::data from
    // QTableView::paintEvent from QProgressBar::setValue in GroundTruthPanel::showScores)
    // while the bug is there: the reset document has no cuts, the model still 6 rows.
    loadGroundTruth();
    // The table is dirty when the read ends (as after any edit made while reading): the
    // session says so just before it installs the clip.
    QObject::connect(window->session(), &EditorSession::openingChanged, window.get(), [this](bool opening) {
        if (!opening)
            window->segmentList()->table()->viewport()->update();
    });
    QSignalSpy opened(window->session(), &EditorSession::clipOpened);
    ASSERT_TRUE(window->session()->openClip(demoClip()));
    ASSERT_TRUE(opened.wait(kIdleTimeoutMs));
    EXPECT_EQ(window->segmentModel()->rowCount(), window->session()->cuts()->segmentCount());
}

} // namespace
