// SPDX-License-Identifier: MIT
// An editor that session_recovery_test kills: it opens the demo clip, edits it with real key
// presses (next cut, step, add a cut, rename the segment, nudge), waits for the recovery copy
// and prints what it holds, then waits for SIGKILL.
//
//   editing_session_child <recovery folder> <demo.amc>
//   prints "state <ms from last edit to recovery copy> <cuts;...> <labels;...> <names|...>"
#include "tests/ui/recording_dialogs.h"
#include "ui/main_window.h"
#include "ui/session/autosave_timer.h"
#include "ui/session/cut_document.h"
#include "ui/session/editor_session.h"
#include "ui/session/session_recovery.h"
#include "ui/views/segment_list_view.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStringList>
#include <QTableView>
#include <QTest>
#include <QUndoStack>

#include <cstdio>

using namespace motioncuts;

namespace {

QString joined(const std::vector<int>& values)
{
    QStringList parts;
    for (int v : values)
        parts << QString::number(v);
    return parts.join(QLatin1Char(';'));
}

int fail(const char* what)
{
    std::fprintf(stderr, "editing_session_child: %s\n", what);
    return 1;
}

} // namespace

int main(int argc, char* argv[])
{
    QStandardPaths::setTestModeEnabled(true);
    QApplication app(argc, argv);
    if (argc < 3)
        return fail("usage: editing_session_child <recovery folder> <demo.amc>");
    test::RecordingDialogs dialogs;
    MainWindow::Options options;
    options.restoreSettings = false;
    options.dialogs = &dialogs;
    options.recoveryFolder = QString::fromLocal8Bit(argv[1]);
    MainWindow window(options);
    window.resize(1280, 900);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window))
        return fail("window not exposed");

    EditorSession* session = window.session();
    SegmentationParams params = session->params();
    params.k = 4;
    params.autoK = false;
    session->setParams(params);
    QSignalSpy applied(session, &EditorSession::segmentationApplied);
    if (!session->openClip(QString::fromLocal8Bit(argv[2])) || !applied.wait(120000))
        return fail("the demo clip did not open");
    window.activateWindow();
    if (!QTest::qWaitForWindowActive(&window))
        return fail("window not active");

    // Real input: to the first cut, 40 frames on, a new cut there, then the name of the
    // segment it starts, then the next cut one frame later.
    QTest::keyClick(&window, Qt::Key_BracketRight);
    for (int i = 0; i < 40; ++i)
        QTest::keyClick(&window, Qt::Key_Right);
    QTest::keyClick(&window, Qt::Key_C);
    QTest::keyClick(&window, Qt::Key_F2);
    QWidget* editor = QApplication::focusWidget();
    if (!editor)
        return fail("F2 opened no editor");
    QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(editor, QStringLiteral("kick"));
    QTest::keyClick(editor, Qt::Key_Return);
    QTest::qWait(50); // the item view commits through a queued call
    window.activateWindow();
    QTest::keyClick(&window, Qt::Key_BracketRight);
    QTest::keyClick(&window, Qt::Key_Period);
    QElapsedTimer sinceLastEdit;
    sinceLastEdit.start();

    QSignalSpy saved(window.recovery()->autosave(), &AutosaveTimer::recoverySaved);
    if (!saved.wait(10000))
        return fail("no recovery copy was written");
    const qint64 ms = sinceLastEdit.elapsed();
    const CutState& state = session->cuts()->state();
    if (session->undoStack()->count() != 3)
        return fail("expected three edits (add, rename, nudge)");
    std::printf("state %lld %s %s %s\n", static_cast<long long>(ms), qPrintable(joined(state.cuts)), qPrintable(joined(state.labels)),
                qPrintable(state.names.join(QLatin1Char('|'))));
    std::fflush(stdout);
    for (;;)
        QTest::qWait(1000); // until SIGKILL
}
