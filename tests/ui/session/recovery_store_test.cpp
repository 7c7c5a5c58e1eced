// SPDX-License-Identifier: MIT
// RecoveryStore: a session saved to its slot loads back whole; a slot held by a live editor,
// in this process or another, is never an orphan; an editor killed with SIGKILL leaves an
// orphan that exactly one editor can claim; corrupt copies are listed with their reason;
// unwritable folders and full disks fail naming the file.
#include "core/io/scoped_file_system.h"
#include "tests/support/faulty_file_system.h"
#include "tests/ui/session/sample_recovery_project.h"
#include "ui/session/project_file.h"
#include "ui/session/recovery_store.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <memory>

#include <sys/stat.h>
#include <unistd.h>

using namespace motioncuts;

namespace {

void expectSameProject(const ProjectFile& actual, const ProjectFile& expected)
{
    EXPECT_EQ(actual.clipPath, expected.clipPath);
    EXPECT_EQ(actual.skeletonPath, expected.skeletonPath);
    EXPECT_TRUE(actual.params == expected.params);
    EXPECT_EQ(actual.cuts.cuts, expected.cuts.cuts);
    EXPECT_EQ(actual.cuts.labels, expected.cuts.labels);
    EXPECT_EQ(actual.cuts.names, expected.cuts.names);
    EXPECT_EQ(actual.handEdited, expected.handEdited);
    EXPECT_EQ(actual.groundTruthPath, expected.groundTruthPath);
    EXPECT_DOUBLE_EQ(actual.toleranceSeconds, expected.toleranceSeconds);
}

QStringList entries(const QString& folder)
{
    return QDir(folder).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot, QDir::Name);
}

QStringList ids(const QList<RecoverableSession>& sessions)
{
    QStringList result;
    for (const RecoverableSession& s : sessions)
        result << s.id;
    return result;
}

/// Another editor process (recovery_store_helper), killed with SIGKILL when destroyed.
class HelperEditor {
public:
    /// Runs the helper and waits for its one-line answer, e.g. "saved <id>".
    explicit HelperEditor(const QStringList& arguments)
    {
        m_process.setProgram(QStringLiteral(MOTIONCUTS_RECOVERY_HELPER));
        m_process.setArguments(arguments);
        m_process.start();
        if (!m_process.waitForStarted(10000))
            return;
        while (!m_process.canReadLine() && m_process.state() == QProcess::Running)
            m_process.waitForReadyRead(10000);
        m_answer = QString::fromUtf8(m_process.readLine()).trimmed();
    }
    ~HelperEditor() { crash(); }

    const QString& answer() const { return m_answer; }
    QString stderrText() { return QString::fromUtf8(m_process.readAllStandardError()); }
    qint64 pid() const { return m_process.processId(); }

    /// SIGKILL, as a crash or the OOM killer would; waits until the process is reaped.
    void crash()
    {
        if (m_process.state() == QProcess::NotRunning)
            return;
        m_process.kill();
        m_process.waitForFinished(10000);
    }
    bool crashed() const { return m_process.exitStatus() == QProcess::CrashExit; }

private:
    QProcess m_process;
    QString m_answer;
};

TEST(RecoveryStore, ASavedSessionLoadsBackWholeWithItsDescription)
{
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("recovery"));
    const ProjectFile project = test::sampleRecoveryProject(5);
    const QDateTime changed = QDateTime::currentDateTime().addSecs(-90).addMSecs(123);
    QString id;
    {
        RecoveryStore store(folder);
        EXPECT_FALSE(QFileInfo::exists(folder)) << "nothing is written before the first save";
        store.save(project, QStringLiteral("walk-jump.mcproj"), QStringLiteral("/home/u/walk-jump.mcproj"), changed);
        ASSERT_TRUE(store.isOpen());
        id = store.id();
        EXPECT_EQ(QFileInfo(store.projectPath()).absolutePath(), QFileInfo(folder).absoluteFilePath());
        expectSameProject(ProjectFile::load(store.projectPath()), project);
        EXPECT_EQ(entries(folder), QStringList({ id + ".lock", id + ".mcproj", id + ".meta.json" }))
            << "exactly one slot, no temporaries";
        EXPECT_EQ((QFileInfo(folder).permissions() & (QFile::ReadOther | QFile::ReadGroup)).toInt(), 0)
            << "the recovery folder is private";
        EXPECT_TRUE(RecoveryStore::orphans(folder).isEmpty()) << "its own live slot is no orphan";
    } // ends without discard(): the slot stays, as after a crash

    const QList<RecoverableSession> orphans = RecoveryStore::orphans(folder);
    ASSERT_EQ(orphans.size(), 1);
    const RecoverableSession& session = orphans.front();
    EXPECT_EQ(session.id, id);
    EXPECT_EQ(session.title, QStringLiteral("walk-jump.mcproj"));
    EXPECT_EQ(session.clipPath, project.clipPath);
    EXPECT_EQ(session.documentPath, QStringLiteral("/home/u/walk-jump.mcproj"));
    EXPECT_EQ(session.lastChanged, changed);
    EXPECT_FALSE(session.appVersion.isEmpty());
    EXPECT_TRUE(session.readable()) << session.error.toStdString();
    expectSameProject(ProjectFile::load(session.projectPath), project);
}

TEST(RecoveryStore, TwoLiveStoresInOneFolderAreNoOrphansToEachOther)
{
    QTemporaryDir dir;
    auto first = std::make_unique<RecoveryStore>(dir.path());
    RecoveryStore second(dir.path());
    first->save(test::sampleRecoveryProject(3), QStringLiteral("first"));
    second.save(test::sampleRecoveryProject(4), QStringLiteral("second"));
    EXPECT_NE(first->id(), second.id());
    EXPECT_TRUE(RecoveryStore::orphans(dir.path()).isEmpty());
    EXPECT_FALSE(RecoveryStore::discardOrphan(dir.path(), second.id())) << "a live slot is not deleted";
    EXPECT_TRUE(QFileInfo::exists(second.projectPath()));

    // An editor left open all day: its lock is old, but its process is alive.
    QFile lock(dir.filePath(second.id() + ".lock"));
    ASSERT_TRUE(lock.open(QIODevice::ReadWrite));
    ASSERT_TRUE(lock.setFileTime(QDateTime::currentDateTime().addSecs(-8 * 3600), QFileDevice::FileModificationTime));
    lock.close();
    EXPECT_TRUE(RecoveryStore::orphans(dir.path()).isEmpty()) << "an old lock of a live editor is not stale";

    const QString firstId = first->id();
    first.reset();
    const QList<RecoverableSession> orphans = RecoveryStore::orphans(dir.path());
    ASSERT_EQ(ids(orphans), QStringList { firstId });
    EXPECT_EQ(orphans.front().title, QStringLiteral("first"));
    EXPECT_EQ(ProjectFile::load(second.projectPath()).params.k, 4) << "listing left the live slot alone";
}

TEST(RecoveryStore, AKilledEditorLeavesAnOrphanThatOneEditorClaims)
{
    QTemporaryDir dir;
    HelperEditor other(
        { QStringLiteral("save"), dir.path(), QStringLiteral("Session of a crashed editor"), QStringLiteral("6") });
    ASSERT_TRUE(other.answer().startsWith(QLatin1String("saved ")))
        << other.answer().toStdString() << other.stderrText().toStdString();
    const QString id = other.answer().mid(6);

    // Alive in another process: not offered, not claimable, not deletable.
    EXPECT_TRUE(RecoveryStore::orphans(dir.path()).isEmpty());
    RecoveryStore mine(dir.path());
    EXPECT_FALSE(mine.claim(id));
    EXPECT_FALSE(RecoveryStore::discardOrphan(dir.path(), id));

    other.crash();
    ASSERT_TRUE(other.crashed());
    ASSERT_TRUE(QFileInfo::exists(dir.filePath(id + ".lock"))) << "the dead editor's lock is still there: a stale lock";

    const QList<RecoverableSession> orphans = RecoveryStore::orphans(dir.path());
    ASSERT_EQ(ids(orphans), QStringList { id });
    EXPECT_EQ(orphans.front().title, QStringLiteral("Session of a crashed editor"));
    EXPECT_EQ(orphans.front().clipPath, test::sampleRecoveryProject().clipPath);
    EXPECT_TRUE(orphans.front().readable()) << orphans.front().error.toStdString();
    expectSameProject(ProjectFile::load(orphans.front().projectPath), test::sampleRecoveryProject(6));

    ASSERT_TRUE(mine.claim(id));
    EXPECT_EQ(mine.id(), id);
    RecoveryStore rival(dir.path());
    EXPECT_FALSE(rival.claim(id)) << "claimed once, by this process";
    HelperEditor rivalProcess({ QStringLiteral("claim"), dir.path(), id });
    EXPECT_EQ(rivalProcess.answer(), "refused " + id) << rivalProcess.stderrText().toStdString();
    EXPECT_TRUE(RecoveryStore::orphans(dir.path()).isEmpty()) << "a claimed orphan is a live session again";

    // The claimer now owns the slot: its saves replace the copy, its discard removes it.
    mine.save(test::sampleRecoveryProject(9), QStringLiteral("restored"));
    EXPECT_EQ(ProjectFile::load(dir.filePath(id + ".mcproj")).params.k, 9);
    mine.discard();
    EXPECT_FALSE(mine.isOpen());
    EXPECT_TRUE(entries(dir.path()).isEmpty()) << entries(dir.path()).join(' ').toStdString();
}

TEST(RecoveryStore, AnOrphanClaimedByAnotherEditorIsRefusedUntilThatOneDiesToo)
{
    QTemporaryDir dir;
    QString id;
    {
        RecoveryStore gone(dir.path());
        gone.save(test::sampleRecoveryProject(), QStringLiteral("orphan"));
        id = gone.id();
    }
    HelperEditor other({ QStringLiteral("claim"), dir.path(), id });
    ASSERT_EQ(other.answer(), "claimed " + id) << other.stderrText().toStdString();
    RecoveryStore mine(dir.path());
    EXPECT_FALSE(mine.claim(id));
    EXPECT_TRUE(RecoveryStore::orphans(dir.path()).isEmpty());

    other.crash();
    EXPECT_EQ(ids(RecoveryStore::orphans(dir.path())), QStringList { id });
    EXPECT_TRUE(mine.claim(id));
}

TEST(RecoveryStore, DiscardingAnOrphanRemovesItsFilesAndUnfinishedWrites)
{
    QTemporaryDir dir;
    QString id;
    {
        RecoveryStore gone(dir.path());
        gone.save(test::sampleRecoveryProject(), QStringLiteral("orphan"));
        id = gone.id();
    }
    // What a write killed before its rename leaves.
    QFile temporary(dir.filePath("." + id + ".mcproj.tmp-Ab12Cd"));
    ASSERT_TRUE(temporary.open(QIODevice::WriteOnly));
    temporary.write("{\"format\": \"motioncuts-pro");
    temporary.close();
    QFile unrelated(dir.filePath(QStringLiteral("notes.txt")));
    ASSERT_TRUE(unrelated.open(QIODevice::WriteOnly));
    unrelated.close();

    EXPECT_TRUE(RecoveryStore::discardOrphan(dir.path(), id));
    EXPECT_EQ(entries(dir.path()), QStringList { QStringLiteral("notes.txt") });
    EXPECT_TRUE(RecoveryStore::orphans(dir.path()).isEmpty());
    EXPECT_THROW(RecoveryStore::discardOrphan(dir.path(), QStringLiteral("../notes")), std::invalid_argument);
}

TEST(RecoveryStore, DiscardAfterACleanSaveRemovesTheSlotAndTheNextChangeTakesANewOne)
{
    QTemporaryDir dir;
    RecoveryStore store(dir.path());
    store.save(test::sampleRecoveryProject(), QStringLiteral("session"));
    const QString firstId = store.id();
    store.discard();
    EXPECT_TRUE(entries(dir.path()).isEmpty());
    store.discard(); // nothing held: a no-op
    store.save(test::sampleRecoveryProject(), QStringLiteral("session"));
    EXPECT_NE(store.id(), firstId);
    EXPECT_EQ(entries(dir.path()).size(), 3);
}

TEST(RecoveryStore, ACorruptRecoveryCopyIsListedWithItsReasonAndCanBeDiscarded)
{
    QTemporaryDir dir;
    QString id;
    {
        RecoveryStore gone(dir.path());
        gone.save(test::sampleRecoveryProject(), QStringLiteral("damaged session"));
        id = gone.id();
    }
    const QString project = dir.filePath(id + ".mcproj");
    QFile file(project);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    file.write("{\n  \"format\": \"motioncuts-project\",\n  \"clip\": \n");
    file.close();

    const QList<RecoverableSession> orphans = RecoveryStore::orphans(dir.path());
    ASSERT_EQ(orphans.size(), 1);
    const RecoverableSession& session = orphans.front();
    EXPECT_FALSE(session.readable());
    EXPECT_TRUE(session.error.startsWith(project + ":4:")) << session.error.toStdString();
    EXPECT_EQ(session.title, QStringLiteral("damaged session")) << "the metadata still says what it was";
    EXPECT_EQ(session.clipPath, test::sampleRecoveryProject().clipPath);

    EXPECT_TRUE(RecoveryStore::discardOrphan(dir.path(), id));
    EXPECT_TRUE(entries(dir.path()).isEmpty());
}

TEST(RecoveryStore, WithoutItsMetadataAnOrphanIsNamedAfterItsClip)
{
    QTemporaryDir dir;
    QString id;
    {
        RecoveryStore gone(dir.path());
        gone.save(test::sampleRecoveryProject(), QStringLiteral("title lost"));
        id = gone.id();
    }
    ASSERT_TRUE(QFile::remove(dir.filePath(id + ".meta.json")));
    const QList<RecoverableSession> orphans = RecoveryStore::orphans(dir.path());
    ASSERT_EQ(orphans.size(), 1);
    EXPECT_TRUE(orphans.front().readable());
    EXPECT_EQ(orphans.front().title, QStringLiteral("86_01 walk, jump.amc"));
    EXPECT_EQ(orphans.front().lastChanged, QFileInfo(dir.filePath(id + ".mcproj")).lastModified());
}

TEST(RecoveryStore, AnUnwritableFolderFailsNamingThePath)
{
    if (::geteuid() == 0)
        GTEST_SKIP() << "running as root, which writes into a 0500 folder anyway: the failure cannot happen";
    QTemporaryDir dir;
    const QString locked = dir.filePath(QStringLiteral("read-only"));
    ASSERT_TRUE(QDir().mkdir(locked));
    ASSERT_EQ(::chmod(QFile::encodeName(locked).constData(), 0500), 0);

    RecoveryStore inside(locked);
    try {
        inside.save(test::sampleRecoveryProject(), QStringLiteral("session"));
        ADD_FAILURE() << "expected a failure";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(locked.toStdString()), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("permission denied"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(inside.isOpen());

    const QString below = QDir(locked).filePath(QStringLiteral("recovery"));
    RecoveryStore beneath(below);
    try {
        beneath.open();
        ADD_FAILURE() << "expected a failure";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("cannot create the recovery folder '" + below.toStdString() + "'"),
            std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("permission denied"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(entries(locked).isEmpty());
    ::chmod(QFile::encodeName(locked).constData(), 0700);
}

TEST(RecoveryStore, AFullDiskKeepsThePreviousCopyAndSaysWhy)
{
    QTemporaryDir dir;
    RecoveryStore store(dir.path());
    store.save(test::sampleRecoveryProject(3), QStringLiteral("session"));
    test::FaultyFileSystem faults({ { test::FaultyFileSystem::Step::Write, ENOSPC, 1, /*sticky=*/true } });
    {
        ScopedFileSystem scope(faults);
        try {
            store.save(test::sampleRecoveryProject(8), QStringLiteral("session"));
            ADD_FAILURE() << "expected a failure";
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find(store.projectPath().toStdString()), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("the disk is full"), std::string::npos) << e.what();
        }
    }
    EXPECT_GE(faults.injected(), 1);
    EXPECT_EQ(ProjectFile::load(store.projectPath()).params.k, 3);
    EXPECT_EQ(entries(dir.path()).size(), 3) << "no temporary left: " << entries(dir.path()).join(' ').toStdString();
}

TEST(RecoveryStore, OpeningSweepsLeftoversOfAnInterruptedDiscard)
{
    QTemporaryDir dir;
    QString id;
    {
        RecoveryStore gone(dir.path());
        gone.save(test::sampleRecoveryProject(), QStringLiteral("half discarded"));
        id = gone.id();
    }
    ASSERT_TRUE(QFile::remove(dir.filePath(id + ".mcproj"))); // discard() got this far
    RecoveryStore live(dir.path());
    live.open(); // a live slot without a project yet: must survive the next editor's sweep
    RecoveryStore next(dir.path());
    next.open();
    EXPECT_FALSE(QFileInfo::exists(dir.filePath(id + ".meta.json")));
    EXPECT_TRUE(QFileInfo::exists(dir.filePath(live.id() + ".lock")));
    EXPECT_TRUE(RecoveryStore::orphans(dir.path()).isEmpty());
}

} // namespace
