// SPDX-License-Identifier: MIT
// Crash recovery end to end: an editor process edits with real key presses and is killed
// with SIGKILL; a new editor offers its session and restores exactly its cuts and labels.
// And the copy's life: written within 2 s of a change, removed by a save or a clean close.
#include "tests/ui/editor_window_fixture.h"
#include "ui/session/autosave_timer.h"
#include "ui/session/cut_document.h"
#include "ui/session/recovery_store.h"
#include "ui/session/session_recovery.h"

#include <QCloseEvent>
#include <QDir>
#include <QProcess>
#include <QUndoStack>

#include <gtest/gtest.h>

using namespace motioncuts;

namespace {

class SessionRecoveryTest : public test::EditorWindowFixture {
protected:
    static std::vector<int> numbers(const QString& text)
    {
        std::vector<int> values;
        for (const QString& part : text.split(QLatin1Char(';'), Qt::SkipEmptyParts))
            values.push_back(part.toInt());
        return values;
    }
};

} // namespace

TEST_F(SessionRecoveryTest, AKilledEditorsEditsAreRestoredExactly)
{
    QProcess child;
    child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    child.start(QStringLiteral(MOTIONCUTS_EDITING_CHILD), {recoveryFolder.path(), demoClip()});
    ASSERT_TRUE(child.waitForStarted(10000));
    QByteArray line;
    for (int waited = 0; !line.contains('\n') && waited < 240; ++waited) {
        child.waitForReadyRead(1000);
        line += child.readAllStandardOutput();
        ASSERT_NE(child.state(), QProcess::NotRunning) << "the editing child exited: " << line.toStdString();
    }
    // "state ms cuts labels names": names may hold spaces, so they are the rest of the line.
    const QString text = QString::fromUtf8(line).trimmed();
    const QStringList fields{text.section(QLatin1Char(' '), 0, 0), text.section(QLatin1Char(' '), 1, 1),
                             text.section(QLatin1Char(' '), 2, 2), text.section(QLatin1Char(' '), 3, 3),
                             text.section(QLatin1Char(' '), 4)};
    ASSERT_FALSE(fields[4].isEmpty()) << line.toStdString();
    ASSERT_EQ(fields[0], QStringLiteral("state"));
    EXPECT_LT(fields[1].toInt(), 2000) << "a change must reach the recovery copy within 2 s";
    child.kill(); // SIGKILL: no clean-up of any kind
    ASSERT_TRUE(child.waitForFinished(10000));
    ASSERT_EQ(child.exitStatus(), QProcess::CrashExit);

    ASSERT_TRUE(window->offerRecovery());
    ASSERT_EQ(dialogs.recoveryOffers.size(), 1);
    EXPECT_EQ(dialogs.recoveryOffers[0].title, QStringLiteral("demo.amc"));
    ASSERT_TRUE(waitForRun());
    // The claimed copy is never removed while the restored session is on its way in.
    EXPECT_EQ(QDir(recoveryFolder.path()).entryList({QStringLiteral("*.mcproj")}, QDir::Files).size(), 1);
    const CutState& restored = window->session()->cuts()->state();
    EXPECT_EQ(restored.cuts, numbers(fields[2]));
    EXPECT_EQ(restored.labels, numbers(fields[3]));
    EXPECT_EQ(restored.names, fields[4].split(QLatin1Char('|')));
    EXPECT_TRUE(restored.names.contains(QStringLiteral("kick")));
    EXPECT_TRUE(window->session()->isModified()); // unsaved until the user saves
    EXPECT_TRUE(window->isWindowModified());
    EXPECT_TRUE(dialogs.errors.isEmpty()) << dialogs.errors.join('\n').toStdString();

    // The restored session keeps its slot; nothing else is offered.
    EXPECT_TRUE(RecoveryStore::orphans(recoveryFolder.path()).isEmpty());
}

TEST_F(SessionRecoveryTest, ASaveOrACleanCloseRemovesTheCopy)
{
    openDemo();
    SessionRecovery* recovery = window->recovery();
    ASSERT_TRUE(recovery);
    QSignalSpy saved(recovery->autosave(), &AutosaveTimer::recoverySaved);
    QTest::keyClick(window.get(), Qt::Key_BracketRight);
    QTest::keyClick(window.get(), Qt::Key_Period); // nudge: an unsaved change
    ASSERT_TRUE(saved.wait(5000));
    const QString copy = saved.first().first().toString();
    EXPECT_TRUE(QFileInfo::exists(copy));
    EXPECT_TRUE(copy.startsWith(recoveryFolder.path())); // never beside the user's data

    // Undo back to the saved state: nothing left to recover.
    window->session()->undoStack()->undo();
    EXPECT_FALSE(QFileInfo::exists(copy));

    // A new change, then a save: the copy goes.
    QTest::keyClick(window.get(), Qt::Key_Period);
    ASSERT_TRUE(saved.wait(5000));
    const QString second = saved.last().first().toString();
    ASSERT_TRUE(QFileInfo::exists(second));
    QTemporaryDir projects;
    dialogs.nextFile = projects.filePath(QStringLiteral("demo.mcproj"));
    QTest::keyClick(window.get(), Qt::Key_S, Qt::ControlModifier);
    EXPECT_FALSE(window->session()->isModified());
    EXPECT_FALSE(QFileInfo::exists(second));

    // A change and a clean close (the user discards it): no copy either.
    QTest::keyClick(window.get(), Qt::Key_Period);
    ASSERT_TRUE(saved.wait(5000));
    const QString third = saved.last().first().toString();
    ASSERT_TRUE(QFileInfo::exists(third));
    dialogs.saveChoice = UserDialogs::SaveChoice::Discard;
    EXPECT_TRUE(window->close());
    EXPECT_FALSE(QFileInfo::exists(third));
    EXPECT_TRUE(RecoveryStore::orphans(recoveryFolder.path()).isEmpty());
}
