// SPDX-License-Identifier: MIT
// AutosaveTimer: a burst of changes is written once; a continuous stream of changes is still
// written within one interval of its first change; a failed write is reported once with the
// file and the reason and retried; a clean save removes the copy and cancels what was due.
#include "core/io/scoped_file_system.h"
#include "tests/support/faulty_file_system.h"
#include "tests/ui/session/sample_recovery_project.h"
#include "ui/session/project_file.h"
#include "ui/session/autosave_timer.h"
#include "ui/session/recovery_store.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <gtest/gtest.h>

#include <memory>

#include <sys/stat.h>
#include <unistd.h>

using namespace motioncuts;
using namespace std::chrono_literals;

namespace {

constexpr auto Interval = 200ms;

/// A session whose state is a counter (the project's K), and the timer that autosaves it.
class AutosaveTimerTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        ASSERT_TRUE(dir.isValid());
        store = std::make_unique<RecoveryStore>(dir.filePath(QStringLiteral("recovery")));
        timer = std::make_unique<AutosaveTimer>(*store, [this] { return test::sampleRecoveryProject(edits); });
        timer->setInterval(Interval);
        timer->setTitle(QStringLiteral("walk.mcproj"));
    }

    void edit()
    {
        ++edits;
        timer->markChanged();
    }

    int savedK() const { return ProjectFile::load(store->projectPath()).params.k; }

    QTemporaryDir dir;
    std::unique_ptr<RecoveryStore> store;
    std::unique_ptr<AutosaveTimer> timer;
    int edits = 0;
};

TEST_F(AutosaveTimerTest, ABurstOfChangesIsWrittenOnceWithTheLatestState)
{
    QSignalSpy saved(timer.get(), &AutosaveTimer::recoverySaved);
    for (int i = 0; i < 50; ++i)
        edit();
    EXPECT_TRUE(timer->hasUnsavedChange());
    ASSERT_TRUE(QTest::qWaitFor([&] { return saved.count() == 1; }, 2000));
    EXPECT_EQ(saved.first().first().toString(), store->projectPath());
    EXPECT_EQ(savedK(), 50);
    EXPECT_FALSE(timer->hasUnsavedChange());
    QTest::qWait(int(Interval.count()) * 2); // nothing changed since: nothing more is written
    EXPECT_EQ(saved.count(), 1);

    const QList<RecoverableSession> none = RecoveryStore::orphans(store->folder());
    EXPECT_TRUE(none.isEmpty()) << "the live session is not offered to others";
}

TEST_F(AutosaveTimerTest, AContinuousStreamOfChangesIsWrittenWithinAnIntervalOfItsFirstChange)
{
    QElapsedTimer sinceFirstChange;
    QList<qint64> writtenAt;
    QList<int> editsAtWrite;
    QObject::connect(timer.get(), &AutosaveTimer::recoverySaved, [&] {
        writtenAt << sinceFirstChange.elapsed();
        editsAtWrite << savedK();
    });
    // A drag: a change every 20 ms for 1.5 s, never a pause as long as the interval. A timer
    // restarted by every change would write nothing until the stream ends; the slack below
    // is for a loaded CI machine, where each write's two fsyncs take their time.
    QTimer drag;
    drag.setInterval(20);
    QObject::connect(&drag, &QTimer::timeout, [&] { edit(); });
    sinceFirstChange.start();
    edit();
    drag.start();
    ASSERT_TRUE(QTest::qWaitFor([&] { return sinceFirstChange.elapsed() >= 1500; }, 5000));
    drag.stop();
    const int editsDuringDrag = edits;

    ASSERT_GE(writtenAt.size(), 2) << "a stream of changes must not postpone the write";
    EXPECT_LT(writtenAt.front(), 2000) << "the issue's bound";
    // 1 s of slack: each write fsyncs twice, which a loaded machine can stretch past 0.6 s.
    constexpr qint64 kSlack = 1000;
    EXPECT_LT(writtenAt.front(), Interval.count() + kSlack) << "written one interval after the first change";
    for (int i = 1; i < writtenAt.size(); ++i)
        EXPECT_LT(writtenAt[i] - writtenAt[i - 1], Interval.count() + kSlack) << "write " << i;
    EXPECT_GT(editsAtWrite.back(), editsAtWrite.front()) << "each write has the state of its moment";

    // After the stream the last changes still reach the file.
    ASSERT_TRUE(QTest::qWaitFor([&] { return !timer->hasUnsavedChange(); }, 2000));
    EXPECT_EQ(savedK(), editsDuringDrag);
}

TEST_F(AutosaveTimerTest, FlushNowWritesAtOnceAndOnlyWhenSomethingChanged)
{
    QSignalSpy saved(timer.get(), &AutosaveTimer::recoverySaved);
    EXPECT_TRUE(timer->flushNow());
    EXPECT_EQ(saved.count(), 0);
    EXPECT_FALSE(store->isOpen()) << "an unchanged session leaves no recovery file";

    edit();
    edit();
    EXPECT_TRUE(timer->flushNow());
    EXPECT_EQ(saved.count(), 1);
    EXPECT_EQ(savedK(), 2);
    QTest::qWait(int(Interval.count()) * 2);
    EXPECT_EQ(saved.count(), 1) << "the timer that was due was cancelled by the flush";
}

TEST_F(AutosaveTimerTest, DiscardingAfterACleanSaveRemovesTheCopyAndCancelsThePendingWrite)
{
    QSignalSpy saved(timer.get(), &AutosaveTimer::recoverySaved);
    edit();
    ASSERT_TRUE(timer->flushNow());
    const QString written = store->projectPath();
    ASSERT_TRUE(QFileInfo::exists(written));

    edit(); // due in one interval...
    EXPECT_TRUE(timer->discardRecovery()); // ...but the user saved cleanly first
    EXPECT_FALSE(QFileInfo::exists(written));
    EXPECT_TRUE(QDir(store->folder()).entryList(QDir::Files | QDir::Hidden).isEmpty());
    QTest::qWait(int(Interval.count()) * 2);
    EXPECT_EQ(saved.count(), 1);
    EXPECT_FALSE(store->isOpen());

    edit(); // editing goes on after the save: a new slot
    ASSERT_TRUE(QTest::qWaitFor([&] { return saved.count() == 2; }, 2000));
    EXPECT_NE(store->projectPath(), written);
}

TEST_F(AutosaveTimerTest, AFullDiskIsReportedOnceWithTheFileAndRetriedUntilItWorks)
{
    QSignalSpy saved(timer.get(), &AutosaveTimer::recoverySaved);
    QSignalSpy failed(timer.get(), &AutosaveTimer::recoveryFailed);
    test::FaultyFileSystem faults({ { test::FaultyFileSystem::Step::Write, ENOSPC, 1, /*sticky=*/true } });
    auto fullDisk = std::make_unique<ScopedFileSystem>(faults);
    edit();
    ASSERT_TRUE(QTest::qWaitFor([&] { return failed.count() == 1; }, 2000));
    const std::string message = timer->lastError().toStdString();
    EXPECT_NE(message.find(store->projectPath().toStdString()), std::string::npos) << message;
    EXPECT_NE(message.find("the disk is full"), std::string::npos) << message;
    EXPECT_TRUE(timer->hasUnsavedChange());

    ASSERT_TRUE(QTest::qWaitFor([&] { return faults.injected() >= 3; }, 3000)) << "retried";
    EXPECT_EQ(failed.count(), 1) << "the same failure is not reported again";
    EXPECT_EQ(saved.count(), 0);

    fullDisk.reset(); // room again
    ASSERT_TRUE(QTest::qWaitFor([&] { return saved.count() == 1; }, 2000));
    EXPECT_TRUE(timer->lastError().isEmpty());
    EXPECT_EQ(savedK(), 1);
}

TEST_F(AutosaveTimerTest, AnUnwritableRecoveryFolderIsReportedNamingIt)
{
    if (::geteuid() == 0)
        GTEST_SKIP() << "running as root, which writes into a 0500 folder anyway: the failure cannot happen";
    ASSERT_TRUE(QDir().mkdir(store->folder()));
    ASSERT_EQ(::chmod(QFile::encodeName(store->folder()).constData(), 0500), 0);
    QSignalSpy failed(timer.get(), &AutosaveTimer::recoveryFailed);
    edit();
    EXPECT_FALSE(timer->flushNow());
    ASSERT_EQ(failed.count(), 1);
    EXPECT_TRUE(failed.first().first().toString().contains(store->folder())) << timer->lastError().toStdString();
    EXPECT_TRUE(timer->lastError().contains(QStringLiteral("permission denied"))) << timer->lastError().toStdString();
    ::chmod(QFile::encodeName(store->folder()).constData(), 0700);
}

} // namespace
