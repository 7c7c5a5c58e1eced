// SPDX-License-Identifier: MIT
// The worker against a direct core call: newest request wins, stale results never arrive.
#include "ui/workers/segmentation_worker.h"

#include "core/engine/segmentation_engine.h"
#include "core/io/clip_loader.h"
#include "tests/support/shared_data.h"
#include "ui/metatypes.h"

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>

#include <gtest/gtest.h>

#include <iostream>

using namespace motioncuts;

namespace {

std::shared_ptr<const Clip> clip8601()
{
    return std::make_shared<const Clip>(loadClip(motioncuts::test::sharedFile("cmu/86/86_01.amc").string()));
}

} // namespace

TEST(SegmentationWorker, ResultEqualsADirectCoreCall)
{
    MOTIONCUTS_REQUIRE_SHARED(motioncuts::test::sharedFile("cmu/86/86_01.amc"));
    auto clip = clip8601();
    SegmentationWorker worker;
    worker.setClip(clip);
    QSignalSpy results(&worker, &SegmentationWorker::resultReady);
    SegmentationParams params;
    params.sigmaFrames = 150;
    params.k = 7;
    const auto jobId = worker.request(params);
    ASSERT_TRUE(results.wait(120000));
    const auto output = results.takeFirst().at(0).value<SegmentationOutput>();
    EXPECT_EQ(output.jobId, jobId);

    SegmentationEngine engine(clip);
    const SegmentationResult direct = engine.run(params);
    EXPECT_EQ(output.result.cuts, direct.cuts);
    EXPECT_EQ(output.result.labels, direct.labels);
    ASSERT_TRUE(output.graph);
    EXPECT_EQ(output.workingFrameNumbers.size(), size_t(output.graph->size()));
}

TEST(SegmentationWorker, AThousandChangesEndWithTheNewestResultOnly)
{
    MOTIONCUTS_REQUIRE_SHARED(motioncuts::test::sharedFile("cmu/86/86_01.amc"));
    auto clip = clip8601();
    SegmentationWorker worker;
    worker.setClip(clip);
    QSignalSpy results(&worker, &SegmentationWorker::resultReady);
    QSignalSpy cancelled(&worker, &SegmentationWorker::jobCancelled);
    QSignalSpy failures(&worker, &SegmentationWorker::failed);

    SegmentationParams params;
    params.k = 7;
    std::uint64_t last = 0;
    QElapsedTimer clock;
    clock.start();
    for (int i = 0; i < 1000; ++i) {
        params.sigmaFrames = 60 + (i * 37) % 400;
        params.k = 3 + i % 8;
        last = worker.request(params);
    }
    const double queuedMs = clock.nsecsElapsed() / 1e6;
    ASSERT_TRUE(results.wait(180000));
    const double settledMs = clock.nsecsElapsed() / 1e6;
    QTest::qWait(200); // anything stale still queued would arrive now
    ASSERT_EQ(results.count(), 1) << "only the newest of 1000 requests may be shown";
    EXPECT_EQ(failures.count(), 0);
    const auto output = results.at(0).at(0).value<SegmentationOutput>();
    EXPECT_EQ(output.jobId, last);
    EXPECT_EQ(output.result.params.sigmaFrames, params.sigmaFrames);

    SegmentationEngine engine(clip);
    EXPECT_EQ(output.result.cuts, engine.run(params).cuts);
    // Figures, not assertions: see the report.
    std::cout << "[ figures ] 1000 requests queued in " << queuedMs << " ms; newest result after " << settledMs
              << " ms; " << cancelled.count() << " stale jobs reported cancelled\n";
}

TEST(SegmentationWorker, ImpossibleParametersReportAFailureNotACrash)
{
    MOTIONCUTS_REQUIRE_SHARED(motioncuts::test::sharedFile("cmu/86/86_01.amc"));
    SegmentationWorker worker;
    worker.setClip(clip8601());
    QSignalSpy failures(&worker, &SegmentationWorker::failed);
    SegmentationParams params;
    params.k = 0;
    worker.request(params);
    ASSERT_TRUE(failures.wait(60000));
    EXPECT_TRUE(failures.at(0).at(1).toString().contains(QStringLiteral("K")));
}

TEST(SegmentationWorker, WithoutAClipRequestsFailAtOnce)
{
    SegmentationWorker worker;
    QSignalSpy failures(&worker, &SegmentationWorker::failed);
    worker.request(SegmentationParams{});
    EXPECT_EQ(failures.count(), 1);
}
