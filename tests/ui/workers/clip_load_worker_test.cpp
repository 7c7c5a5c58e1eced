// SPDX-License-Identifier: MIT
// The clip reader off the GUI thread: a clip or a located error arrives, newest request wins.
#include "ui/workers/clip_load_worker.h"

#include "core/io/clip_loader.h"
#include "tests/support/shared_data.h"
#include "ui/metatypes.h"

#include <QCoreApplication>
#include <QSignalSpy>
#include <QTest>

#include <gtest/gtest.h>

using namespace motioncuts;

namespace {

QString testData(const char* relative)
{
    return QString::fromStdString((motioncuts::test::testDataDir() / relative).string());
}

} // namespace

TEST(ClipLoadWorker, DeliversTheClipTheCoreReaderReads)
{
    registerMetatypes();
    ClipLoadWorker worker;
    QSignalSpy loaded(&worker, &ClipLoadWorker::loaded);
    QSignalSpy failed(&worker, &ClipLoadWorker::failed);
    const QString amc = testData("amc/minimal.amc");
    const QString asf = testData("asf/minimal.asf");
    const quint64 job = worker.load(amc, asf);
    EXPECT_TRUE(worker.isBusy());
    ASSERT_TRUE(loaded.wait(30000));
    EXPECT_FALSE(worker.isBusy());
    EXPECT_TRUE(failed.isEmpty());
    EXPECT_EQ(loaded.at(0).at(0).toULongLong(), job);
    EXPECT_EQ(loaded.at(0).at(1).toString(), amc);
    const auto clip = loaded.at(0).at(2).value<std::shared_ptr<const Clip>>();
    ASSERT_NE(clip, nullptr);
    const Clip direct = loadClip(amc.toStdString(), asf.toStdString());
    EXPECT_EQ(clip->motion.frameCount(), direct.motion.frameCount());
    EXPECT_EQ(clip->motion.firstFrame, direct.motion.firstFrame);
    EXPECT_EQ(clip->motion.values, direct.motion.values);
}

TEST(ClipLoadWorker, AReaderErrorArrivesWithFileAndLine)
{
    registerMetatypes();
    ClipLoadWorker worker;
    QSignalSpy loaded(&worker, &ClipLoadWorker::loaded);
    QSignalSpy failed(&worker, &ClipLoadWorker::failed);
    // tests/data/broken/EXPECTED.tsv: amc_non_numeric.amc fails on line 9.
    worker.load(testData("broken/amc_non_numeric.amc"), testData("asf/minimal.asf"));
    ASSERT_TRUE(failed.wait(30000));
    EXPECT_TRUE(loaded.isEmpty());
    const QString text = failed.at(0).at(2).toString();
    const QString details = failed.at(0).at(3).toString();
    EXPECT_TRUE(text.contains(QStringLiteral("amc_non_numeric.amc"))) << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("line 9"))) << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("abc"))) << text.toStdString();
    EXPECT_TRUE(details.contains(QStringLiteral("Line: 9"))) << details.toStdString();
}

TEST(ClipLoadWorker, OnlyTheNewestRequestIsReported)
{
    registerMetatypes();
    ClipLoadWorker worker;
    QSignalSpy loaded(&worker, &ClipLoadWorker::loaded);
    QSignalSpy failed(&worker, &ClipLoadWorker::failed);
    // The older request would fail; it is superseded, so its error must never show.
    const quint64 stale = worker.load(testData("broken/amc_non_numeric.amc"), testData("asf/minimal.asf"));
    const quint64 newest = worker.load(testData("amc/minimal.amc"), testData("asf/minimal.asf"));
    EXPECT_GT(newest, stale);
    EXPECT_EQ(worker.latestJobId(), newest);
    ASSERT_TRUE(loaded.wait(30000));
    worker.waitForIdle();
    QTest::qWait(50); // deliver every queued report
    EXPECT_TRUE(failed.isEmpty());
    ASSERT_EQ(loaded.size(), 1);
    EXPECT_EQ(loaded.at(0).at(0).toULongLong(), newest);

    // cancel() drops the pending request too.
    worker.load(testData("amc/minimal.amc"), testData("asf/minimal.asf"));
    worker.cancel();
    EXPECT_FALSE(worker.isBusy());
    worker.waitForIdle();
    QTest::qWait(50);
    EXPECT_EQ(loaded.size(), 1);
}
