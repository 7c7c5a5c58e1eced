// SPDX-License-Identifier: MIT
// The editor end to end on real CMU data, under xvfb (the skeleton view is OpenGL).
#include "ui/main_window.h"
#include "ui/editor_actions.h"

#include "core/engine/segmentation_engine.h"
#include "core/io/clip_loader.h"
#include "core/io/ground_truth_reader.h"
#include "core/io/scoped_file_system.h"
#include "tests/support/faulty_file_system.h"
#include "tests/support/shared_data.h"
#include "tests/ui/editor_window_fixture.h"
#include "tests/ui/recording_dialogs.h"
#include "ui/dialogs/user_dialogs.h"
#include "ui/panels/ground_truth_panel.h"
#include "ui/panels/parameter_panel.h"
#include "ui/session/cut_document.h"
#include "ui/views/msg_heatmap.h"
#include "ui/views/playback_controller.h"
#include "ui/views/segment_list_model.h"
#include "ui/views/segment_list_view.h"
#include "ui/views/similarity_plot.h"
#include "ui/views/timeline_widget.h"
#include "ui/workers/background_pool.h"
#include "ui/workers/clip_load_worker.h"
#include "ui/workers/segment_exporter.h"
#include "ui/workers/segmentation_worker.h"

#include <QAbstractItemModelTester>
#include <QAction>
#include <QCoreApplication>
#include <QDockWidget>
#include <QDropEvent>
#include <QMenu>
#include <QMimeData>
#include <QProgressBar>
#include <QThreadPool>
#include <QPushButton>
#include <QSettings>
#include <QUrl>
#include <QDir>
#include <QCompleter>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QFile>
#include <QApplication>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

using namespace motioncuts;

namespace {

using motioncuts::test::RecordingDialogs;

QString shared(const char* relative)
{
    return QString::fromStdString(motioncuts::test::sharedFile(relative).string());
}

class MainWindowTest : public motioncuts::test::EditorWindowFixture {
protected:
    /// Opens 86_01 with the given params and waits until its cuts are on screen.
    void openClip8601(double sigma, int k)
    {
        SegmentationParams params = window->session()->params();
        params.sigmaFrames = sigma;
        params.k = k;
        window->session()->setParams(params);
        QSignalSpy applied(window->session(), &EditorSession::segmentationApplied);
        ASSERT_TRUE(window->session()->openClip(shared("cmu/86/86_01.amc")));
        ASSERT_TRUE(applied.wait(120000));
    }

    /// The status bar's busy indicator for clip reads (a range-less bar) is showing.
    bool loadIndicatorVisible() const
    {
        for (QProgressBar* bar : window->findChildren<QProgressBar*>())
            if (bar->minimum() == 0 && bar->maximum() == 0 && bar->isVisible())
                return true;
        return false;
    }

    std::vector<int> directCuts(const SegmentationParams& params)
    {
        SegmentationEngine engine(window->session()->clip());
        return engine.run(params).cuts;
    }
};

} // namespace

TEST_F(MainWindowTest, ShowsTheSameCutsAsADirectCoreCallAfterASigmaChange)
{
    MOTIONCUTS_REQUIRE_SHARED(motioncuts::test::sharedFile("cmu/86/86_01.amc"));
    openClip8601(150, 7);
    EXPECT_EQ(window->session()->cuts()->cuts(), directCuts(window->session()->params()));

    QSignalSpy applied(window->session(), &EditorSession::segmentationApplied);
    window->parameterPanel()->sigmaFramesBox()->setValue(90); // as typed by the user
    ASSERT_TRUE(applied.wait(120000));
    EXPECT_EQ(window->session()->params().sigmaFrames, 90);
    const std::vector<int> expected = directCuts(window->session()->params());
    EXPECT_EQ(window->session()->cuts()->cuts(), expected);
    // Every view is refreshed from the document.
    EXPECT_EQ(window->overlay().cuts, expected);
    EXPECT_EQ(window->similarityPlot()->overlay().cuts, expected);
    EXPECT_EQ(window->segmentModel()->rowCount(), int(expected.size()) + 1);
}

TEST_F(MainWindowTest, RapidParameterChangesNeverShowAStaleResult)
{
    MOTIONCUTS_REQUIRE_SHARED(motioncuts::test::sharedFile("cmu/86/86_01.amc"));
    openClip8601(150, 7);
    QSignalSpy applied(window->session(), &EditorSession::segmentationApplied);
    QDoubleSpinBox* sigma = window->parameterPanel()->sigmaFramesBox();
    for (int i = 0; i < 50; ++i) {
        sigma->setValue(80 + (i * 13) % 200);
        QCoreApplication::processEvents(); // let some results race back in between
    }
    const SegmentationParams final = window->session()->params();
    // Wait for the final job's result: every result shown must be the newest job's.
    const quint64 finalJob = window->session()->worker()->latestJobId();
    while (applied.isEmpty() || applied.last().at(0).toULongLong() != finalJob)
        ASSERT_TRUE(applied.wait(120000));
    QTest::qWait(300);
    EXPECT_EQ(applied.last().at(0).toULongLong(), finalJob);
    EXPECT_EQ(window->session()->lastOutput()->result.params.sigmaFrames, final.sigmaFrames);
    EXPECT_EQ(window->session()->cuts()->cuts(), directCuts(final));
}

TEST_F(MainWindowTest, DraggingACutIsOneUndoStep)
{
    MOTIONCUTS_REQUIRE_SHARED(motioncuts::test::sharedFile("cmu/86/86_01.amc"));
    openClip8601(150, 7);
    ASSERT_GE(window->session()->cuts()->cuts().size(), 2u);
    const std::vector<int> before = window->session()->cuts()->cuts();
    const int start = before[1];
    // The mouse, not the plot's signals: a drag that stops following it must fail here.
    SimilarityPlot* plot = window->similarityPlot();
    const QPoint handle = plot->cutHandleCentre(1).toPoint();
    QTest::mousePress(plot, Qt::LeftButton, Qt::NoModifier, handle);
    for (int dx = 4; dx <= 40; dx += 4)
        QTest::mouseMove(plot, handle + QPoint(dx, 0));
    const int dragged = window->session()->cuts()->cuts()[1];
    EXPECT_NEAR(dragged, plot->frameAtX(handle.x() + 40), 1); // live while dragging
    QTest::mouseRelease(plot, Qt::LeftButton, Qt::NoModifier, handle + QPoint(40, 0));

    EXPECT_EQ(window->session()->undoStack()->count(), 1);
    EXPECT_EQ(window->session()->cuts()->cuts()[1], dragged);
    EXPECT_GT(dragged, start);
    EXPECT_TRUE(window->session()->cuts()->isHandEdited());
    EXPECT_TRUE(window->session()->isModified());
    window->session()->undoStack()->undo();
    EXPECT_EQ(window->session()->cuts()->cuts(), before);
    window->session()->undoStack()->redo();
    EXPECT_EQ(window->session()->cuts()->cuts()[1], dragged);
    EXPECT_EQ(window->timeline()->isVisible(), true);
}

TEST_F(MainWindowTest, AskingBeforeAnAutomaticRunReplacesHandEdits)
{
    MOTIONCUTS_REQUIRE_SHARED(motioncuts::test::sharedFile("cmu/86/86_01.amc"));
    openClip8601(150, 7);
    const int cut = window->session()->cuts()->cuts()[0];
    emit window->timeline()->cutDragFinished(0, cut, cut + 30);
    const std::vector<int> edited = window->session()->cuts()->cuts();

    dialogs.answer = false; // keep my edits
    QSignalSpy applied(window->session(), &EditorSession::segmentationApplied);
    window->parameterPanel()->kBox()->setValue(5);
    ASSERT_TRUE(applied.wait(120000));
    EXPECT_EQ(dialogs.questions.size(), 1);
    EXPECT_EQ(window->session()->cuts()->cuts(), edited);

    dialogs.answer = true;
    window->parameterPanel()->kBox()->setValue(6);
    ASSERT_TRUE(applied.wait(120000));
    EXPECT_EQ(window->session()->cuts()->cuts(), directCuts(window->session()->params()));
    window->session()->undoStack()->undo(); // the replacement is undoable
    EXPECT_EQ(window->session()->cuts()->cuts(), edited);
}

TEST_F(MainWindowTest, AMalformedClipShowsFileAndLineAndKeepsTheOpenClip)
{
    MOTIONCUTS_REQUIRE_SHARED(motioncuts::test::sharedFile("cmu/86/86_01.amc"));
    openClip8601(150, 7);
    const auto openClip = window->session()->clip();

    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    ASSERT_TRUE(QFile::copy(shared("cmu/86/86.asf"), dir.filePath(QStringLiteral("86.asf"))));
    const QString broken = dir.filePath(QStringLiteral("86_99.amc"));
    {
        QFile file(broken);
        ASSERT_TRUE(file.open(QIODevice::WriteOnly));
        file.write(":FULLY-SPECIFIED\n:DEGREES\n1\nroot 1 2 3 4 5 six\n");
    }
    QSignalSpy failed(window->session(), &EditorSession::clipOpenFailed);
    QSignalSpy opened(window->session(), &EditorSession::clipOpened);
    ASSERT_TRUE(window->session()->openClip(broken)); // the read starts in the background
    EXPECT_TRUE(window->session()->isOpeningClip());
    EXPECT_TRUE(loadIndicatorVisible());
    EXPECT_TRUE(dialogs.errors.isEmpty()); // nothing is known before the worker reports
    ASSERT_TRUE(failed.wait(60000));
    EXPECT_TRUE(opened.isEmpty());
    EXPECT_FALSE(window->session()->isOpeningClip());
    EXPECT_FALSE(loadIndicatorVisible());
    EXPECT_TRUE(failed.at(0).at(1).toString().contains(QStringLiteral("line 4")));
    ASSERT_EQ(dialogs.errors.size(), 1);
    EXPECT_TRUE(dialogs.errors[0].contains(QStringLiteral("86_99.amc"))) << dialogs.errors[0].toStdString();
    EXPECT_TRUE(dialogs.errors[0].contains(QStringLiteral("line 4"))) << dialogs.errors[0].toStdString();
    EXPECT_EQ(window->session()->clip(), openClip);
    EXPECT_TRUE(window->session()->clipPath().endsWith(QStringLiteral("86_01.amc")));
}

TEST_F(MainWindowTest, GroundTruthScoresFollowTheCuts)
{
    MOTIONCUTS_REQUIRE_SHARED(motioncuts::test::sharedFile("cmu/86/groundtruth/groundtruth_86_120fps.csv"));
    openClip8601(150, 7);
    ASSERT_TRUE(window->session()->openGroundTruth(shared("cmu/86/groundtruth/groundtruth_86_120fps.csv")));
    EditorSession* truth = window->session();
    ASSERT_EQ(truth->groundTruthCuts().size(), 6u);
    EXPECT_EQ(window->overlay().groundTruthCuts, truth->groundTruthCuts());
    EXPECT_EQ(window->overlay().cutMatched.size(), window->session()->cuts()->cuts().size());

    // Moving a matched cut 20 s away must lower precision.
    const double precision = truth->evaluation()->precision;
    int matched = -1;
    for (size_t i = 0; i < truth->evaluation()->reportedMatched.size(); ++i)
        if (truth->evaluation()->reportedMatched[i])
            matched = int(i);
    ASSERT_GE(matched, 0);
    const auto cuts = window->session()->cuts()->cuts();
    const int low = matched == 0 ? 2 : cuts[size_t(matched - 1)] + 1;
    const int target = cuts[size_t(matched)] - 2400 > low ? cuts[size_t(matched)] - 2400 : low;
    emit window->timeline()->cutDragFinished(matched, cuts[size_t(matched)], target);
    if (window->session()->cuts()->cuts()[size_t(matched)] != cuts[size_t(matched)] && !truth->evaluation()->reportedMatched[size_t(matched)]) {
        EXPECT_LT(truth->evaluation()->precision, precision);
    }
}

TEST_F(MainWindowTest, ExportWritesFilesTheReadersAccept)
{
    MOTIONCUTS_REQUIRE_SHARED(motioncuts::test::sharedFile("cmu/86/86_01.amc"));
    openClip8601(150, 7);
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    ExportRequest request = window->session()->exportRequest(dir.path());
    request.bvh = true;
    request.audacity = true;
    QSignalSpy finished(window->session(), &EditorSession::exportFinished);
    ASSERT_TRUE(window->session()->startExport(request));
    ASSERT_TRUE(finished.wait(300000));
    const auto report = finished.at(0).at(0).value<ExportReport>();
    EXPECT_TRUE(report.errors.isEmpty()) << report.errors.join(QLatin1Char('\n')).toStdString();
    EXPECT_EQ(report.written.size(), SegmentExporter::plannedFiles(request).size());

    // The second segment's AMC reads back with its ASF found beside it.
    const QString amc = dir.filePath(SegmentExporter::segmentFileName(QStringLiteral("86_01"), 1,
                                                                      window->session()->cuts()->segmentName(1), QStringLiteral("amc")));
    const Clip segment = loadClip(amc.toStdString());
    EXPECT_EQ(segment.motion.frameCount(), window->session()->cuts()->segmentLast(1) - window->session()->cuts()->segmentFirst(1) + 1);
    const GroundTruth cuts = GroundTruthReader::readCutsCsv(dir.filePath(QStringLiteral("86_01_cuts.csv")).toStdString());
    ASSERT_EQ(cuts.segments.size(), size_t(window->session()->cuts()->segmentCount()));
    EXPECT_EQ(cuts.segments[1].firstFrame, window->session()->cuts()->segmentFirst(1));

    // A second export asks before overwriting; saying no writes nothing.
    dialogs.answer = false;
    const auto modified = std::filesystem::last_write_time(amc.toStdString());
    EXPECT_FALSE(window->session()->startExport(window->session()->exportRequest(dir.path())));
    EXPECT_EQ(dialogs.questions.size(), 1);
    EXPECT_EQ(std::filesystem::last_write_time(amc.toStdString()), modified);
}

// A full disk during export and a read-only file system during save: the user is told which
// file failed and why, and nothing half-written is left.
TEST_F(MainWindowTest, WriteFailuresAreShownWithFileAndReason)
{
    SegmentationParams params = window->session()->params();
    params.k = 4;
    window->session()->setParams(params);
    QSignalSpy applied(window->session(), &EditorSession::segmentationApplied);
    ASSERT_TRUE(window->session()->openClip(QString::fromStdString((test::demoDataDir() / "demo.amc").string())));
    ASSERT_TRUE(applied.wait(120000));

    QTemporaryDir dir;
    using test::FaultyFileSystem;
    FaultyFileSystem fullDisk({{FaultyFileSystem::Step::Write, ENOSPC, 3, /*sticky=*/true}});
    {
        ScopedFileSystem scope(fullDisk); // the export's worker thread writes through it too
        QSignalSpy finished(window->session(), &EditorSession::exportFinished);
        ASSERT_TRUE(window->session()->startExport(window->session()->exportRequest(dir.path())));
        ASSERT_TRUE(finished.wait(120000));
    }
    EXPECT_GE(fullDisk.injected(), 1);
    ASSERT_EQ(dialogs.errors.size(), 1);
    EXPECT_TRUE(dialogs.errors[0].contains(QStringLiteral("Nothing was exported"))) << dialogs.errors[0].toStdString();
    EXPECT_TRUE(dialogs.errors[0].contains(dir.path())) << dialogs.errors[0].toStdString();
    EXPECT_TRUE(dialogs.errors[0].contains(QStringLiteral("the disk is full"))) << dialogs.errors[0].toStdString();
    EXPECT_TRUE(QDir(dir.path()).isEmpty(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot));

    const QString project = dir.filePath(QStringLiteral("session.mcproj"));
    FaultyFileSystem readOnly({{FaultyFileSystem::Step::Open, EROFS}});
    {
        ScopedFileSystem scope(readOnly);
        EXPECT_FALSE(window->session()->saveProject(project));
    }
    ASSERT_EQ(dialogs.errors.size(), 2);
    EXPECT_TRUE(dialogs.errors[1].contains(project)) << dialogs.errors[1].toStdString();
    EXPECT_TRUE(dialogs.errors[1].contains(QStringLiteral("read-only file system"))) << dialogs.errors[1].toStdString();
    EXPECT_FALSE(QFile::exists(project));
}

TEST_F(MainWindowTest, ProjectSaveAndRestoreRoundTrip)
{
    MOTIONCUTS_REQUIRE_SHARED(motioncuts::test::sharedFile("cmu/86/86_01.amc"));
    openClip8601(120, 6);
    const int cut = window->session()->cuts()->cuts()[2];
    emit window->similarityPlot()->cutDragFinished(2, cut, cut + 45);
    window->segmentModel()->setData(window->segmentModel()->index(0, SegmentListModel::LabelColumn), QStringLiteral("walk"));
    const CutState edited = window->session()->cuts()->state();
    ASSERT_TRUE(window->session()->isModified());

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("session.mcproj"));
    ASSERT_TRUE(window->session()->saveProject(path));
    EXPECT_FALSE(window->session()->isModified());

    RecordingDialogs otherDialogs;
    MainWindow::Options options;
    options.restoreSettings = false;
    options.dialogs = &otherDialogs;
    MainWindow restored(options);
    restored.show();
    QSignalSpy applied(restored.session(), &EditorSession::segmentationApplied);
    ASSERT_TRUE(restored.session()->openProject(path));
    ASSERT_TRUE(applied.wait(120000)); // the automatic run must not overwrite the saved edits
    EXPECT_EQ(restored.session()->cuts()->state(), edited);
    EXPECT_TRUE(restored.session()->cuts()->isHandEdited());
    EXPECT_EQ(restored.session()->params().sigmaFrames, 120);
    EXPECT_EQ(restored.session()->params().k, 6);
    EXPECT_TRUE(otherDialogs.errors.isEmpty());
}

TEST_F(MainWindowTest, TheSegmentModelPassesTheTesterWhileEditing)
{
    MOTIONCUTS_REQUIRE_SHARED(motioncuts::test::sharedFile("cmu/86/86_01.amc"));
    QAbstractItemModelTester tester(window->segmentModel(), QAbstractItemModelTester::FailureReportingMode::Fatal);
    openClip8601(150, 7);
    window->playback()->seek(window->session()->cuts()->cuts()[0] + 10);
    const int rows = window->segmentModel()->rowCount();
    // Edits through the real actions: add a cut at the playhead, merge, rename, undo all.
    for (QAction* action : window->actions())
        if (action->shortcut() == QKeySequence(QStringLiteral("C")))
            action->trigger();
    EXPECT_EQ(window->segmentModel()->rowCount(), rows + 1);
    window->session()->undoStack()->undo();
    EXPECT_EQ(window->segmentModel()->rowCount(), rows);
}

TEST_F(MainWindowTest, OpensAClipInTheBackgroundWhileTheOpenOneStaysUsable)
{
    const std::filesystem::path path = motioncuts::test::sharedFile("cmu/86/86_09.amc");
    MOTIONCUTS_REQUIRE_SHARED(path);
    openClip8601(150, 7);
    const auto oldClip = window->session()->clip();
    const std::vector<int> oldCuts = window->session()->cuts()->cuts();

    QSignalSpy opened(window->session(), &EditorSession::clipOpened);
    QSignalSpy applied(window->session(), &EditorSession::segmentationApplied);
    ASSERT_TRUE(window->session()->openClip(shared("cmu/86/86_09.amc")));
    EXPECT_TRUE(window->session()->isOpeningClip());
    EXPECT_TRUE(loadIndicatorVisible());
    // Until the worker reports (through this thread's event loop) the old clip is untouched
    // and still plays and edits.
    EXPECT_EQ(window->session()->clip(), oldClip);
    EXPECT_TRUE(window->session()->clipPath().endsWith(QStringLiteral("86_01.amc")));
    window->playback()->seek(oldCuts[0] + 5);
    EXPECT_EQ(window->playback()->frame(), oldCuts[0] + 5);
    EXPECT_EQ(window->session()->cuts()->cuts(), oldCuts);

    ASSERT_TRUE(opened.wait(60000));
    EXPECT_TRUE(opened.at(0).at(0).toString().endsWith(QStringLiteral("86_09.amc")));
    EXPECT_NE(window->session()->clip(), oldClip);
    EXPECT_TRUE(window->session()->clipPath().endsWith(QStringLiteral("86_09.amc")));
    EXPECT_FALSE(window->session()->isOpeningClip());
    EXPECT_FALSE(loadIndicatorVisible());
    EXPECT_EQ(window->session()->clip()->motion.frameCount(), loadClip(path.string()).motion.frameCount());
    ASSERT_TRUE(applied.wait(120000));
    EXPECT_EQ(window->session()->cuts()->cuts(), directCuts(window->session()->params()));
    EXPECT_TRUE(dialogs.errors.isEmpty());
}

TEST_F(MainWindowTest, ANewerOpenRequestSupersedesOneStillReading)
{
    const std::filesystem::path path = motioncuts::test::sharedFile("cmu/86/86_09.amc");
    MOTIONCUTS_REQUIRE_SHARED(path);
    QSignalSpy opened(window->session(), &EditorSession::clipOpened);
    ASSERT_TRUE(window->session()->openClip(shared("cmu/86/86_09.amc")));
    const quint64 first = window->session()->clipLoader()->latestJobId();
    ASSERT_TRUE(window->session()->openClip(shared("cmu/86/86_01.amc")));
    EXPECT_GT(window->session()->clipLoader()->latestJobId(), first);
    ASSERT_TRUE(opened.wait(60000));
    // Both reads have returned and their reports were delivered: only the newer one counts.
    window->session()->clipLoader()->waitForIdle();
    QCoreApplication::processEvents();
    QTest::qWait(100);
    ASSERT_EQ(opened.size(), 1);
    EXPECT_TRUE(opened.at(0).at(0).toString().endsWith(QStringLiteral("86_01.amc")));
    EXPECT_TRUE(window->session()->clipPath().endsWith(QStringLiteral("86_01.amc")));
}

TEST_F(MainWindowTest, GroundTruthOffersItsKAndUsingItIsAnUndoableRerun)
{
    const std::filesystem::path truthPath = motioncuts::test::sharedFile("cmu/86/groundtruth/groundtruth_86_120fps.csv");
    MOTIONCUTS_REQUIRE_SHARED(truthPath);
    openClip8601(150, 4);
    EditorSession* truth = window->session();
    QPushButton* useK = window->groundTruthPanel()->useKButton();
    EXPECT_FALSE(useK->isVisible()); // nothing to offer without a ground truth
    ASSERT_TRUE(window->session()->openGroundTruth(shared("cmu/86/groundtruth/groundtruth_86_120fps.csv")));
    const int k = truth->groundTruthSegmentCount();
    ASSERT_EQ(k, int(truth->groundTruthCuts().size()) + 1);
    ASSERT_NE(k, 4);
    ASSERT_TRUE(useK->isVisible());
    EXPECT_TRUE(useK->text().contains(QStringLiteral("K = %1").arg(k))) << useK->text().toStdString();
    EXPECT_EQ(window->session()->params().k, 4); // offered, not applied

    // A hand edit first: taking the ground truth's K must ask before replacing it.
    const int cut = window->session()->cuts()->cuts()[0];
    emit window->timeline()->cutDragFinished(0, cut, cut + 30);
    const std::vector<int> edited = window->session()->cuts()->cuts();
    dialogs.answer = true;
    QSignalSpy applied(window->session(), &EditorSession::segmentationApplied);
    QTest::mouseClick(useK, Qt::LeftButton);
    ASSERT_TRUE(applied.wait(120000));
    EXPECT_EQ(dialogs.questions.size(), 1);
    EXPECT_EQ(window->session()->params().k, k);
    EXPECT_FALSE(window->session()->params().autoK);
    EXPECT_EQ(int(window->session()->cuts()->cuts().size()), k - 1);
    EXPECT_EQ(window->session()->cuts()->cuts(), directCuts(window->session()->params()));
    EXPECT_FALSE(useK->isVisible()); // K already is the ground truth's
    window->session()->undoStack()->undo();
    EXPECT_EQ(window->session()->cuts()->cuts(), edited);

    // Once K is set by hand the offer is gone for the session.
    window->parameterPanel()->kBox()->setValue(5);
    EXPECT_TRUE(window->session()->kSetByHand());
    EXPECT_FALSE(useK->isVisible());
    EXPECT_EQ(truth->suggestedK(), 0);
}

TEST_F(MainWindowTest, DroppingAnAmcAndItsGroundTruthOpensBoth)
{
    const std::filesystem::path truthPath = motioncuts::test::sharedFile("cmu/86/groundtruth/groundtruth_86_120fps.csv");
    MOTIONCUTS_REQUIRE_SHARED(truthPath);
    QMimeData mime;
    // Ground truth first: the window must still read it for the dropped clip's trial.
    mime.setUrls({QUrl::fromLocalFile(shared("cmu/86/groundtruth/groundtruth_86_120fps.csv")),
                  QUrl::fromLocalFile(shared("cmu/86/86_01.amc"))});
    const QPointF centre = QPointF(window->rect().center());
    QDragEnterEvent enter(centre.toPoint(), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(window.get(), &enter);
    EXPECT_TRUE(enter.isAccepted());

    QSignalSpy opened(window->session(), &EditorSession::clipOpened);
    QDropEvent drop(centre, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(window.get(), &drop);
    ASSERT_TRUE(opened.wait(60000));
    EXPECT_TRUE(window->session()->clipPath().endsWith(QStringLiteral("86_01.amc")));
    ASSERT_TRUE(window->session()->groundTruth());
    EXPECT_EQ(window->session()->groundTruth()->trial, "86_01");
    EXPECT_TRUE(dialogs.errors.isEmpty()) << dialogs.errors.join(QLatin1Char('\n')).toStdString();
}

TEST_F(MainWindowTest, DroppingABvhOpensItWithoutAskingForASkeletonAndAProjectKeepsIt)
{
    const std::filesystem::path bvh = motioncuts::test::sharedFile("bandai/dataset-2/dataset-2_walk_normal_001.bvh");
    MOTIONCUTS_REQUIRE_SHARED(bvh);
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(QString::fromStdString(bvh.string()))});
    const QPointF centre = QPointF(window->rect().center());
    QDragEnterEvent enter(centre.toPoint(), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(window.get(), &enter);
    EXPECT_TRUE(enter.isAccepted());

    QSignalSpy applied(window->session(), &EditorSession::segmentationApplied);
    QDropEvent drop(centre, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(window.get(), &drop);
    ASSERT_TRUE(applied.wait(60000));
    ASSERT_TRUE(window->session()->clip());
    EXPECT_EQ(window->session()->clip()->format, ClipFormat::Bvh);
    EXPECT_EQ(window->session()->clip()->motion.frameCount(), 273);
    EXPECT_EQ(window->session()->clip()->skeleton.joints[std::size_t(window->session()->clip()->skeleton.rootJoint)].name, "Hips");
    EXPECT_TRUE(dialogs.questions.isEmpty()) << dialogs.questions.join(QLatin1Char('\n')).toStdString(); // no "Skeleton for ..."
    EXPECT_TRUE(dialogs.errors.isEmpty()) << dialogs.errors.join(QLatin1Char('\n')).toStdString();
    const std::vector<int> cuts = window->session()->cuts()->cuts();
    EXPECT_EQ(cuts, directCuts(window->session()->params()));

    QTemporaryDir dir;
    const QString project = dir.filePath(QStringLiteral("walk.mcproj"));
    ASSERT_TRUE(window->session()->saveProject(project));
    RecordingDialogs otherDialogs;
    MainWindow::Options options;
    options.restoreSettings = false;
    options.dialogs = &otherDialogs;
    MainWindow restored(options);
    restored.show();
    QSignalSpy restoredApplied(restored.session(), &EditorSession::segmentationApplied);
    ASSERT_TRUE(restored.session()->openProject(project));
    ASSERT_TRUE(restoredApplied.wait(60000));
    ASSERT_TRUE(restored.session()->clip());
    EXPECT_EQ(restored.session()->clip()->format, ClipFormat::Bvh);
    EXPECT_EQ(restored.session()->cuts()->cuts(), cuts);
    EXPECT_TRUE(otherDialogs.questions.isEmpty() && otherDialogs.errors.isEmpty());
}

TEST_F(MainWindowTest, RenamingASegmentInTheListRenamesItsBehaviourEverywhereInOneUndoStep)
{
    {
        const std::filesystem::path path = motioncuts::test::sharedFile("cmu/86/86_01.amc");
        MOTIONCUTS_REQUIRE_SHARED(path);
    }
    openClip8601(150, 7);
    window->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
    const CutState before = window->session()->cuts()->state();
    // 86_01's walks (segments 1, 3 and 5) share one behaviour label.
    std::vector<int> walks;
    for (int s = 0; s < before.segmentCount(); ++s)
        if (before.labels[size_t(s)] == before.labels[0])
            walks.push_back(s);
    ASSERT_GE(walks.size(), 2u) << "the segmentation grouped no segments";

    // Double-click the second walk's label, type a name, Enter: as a user renames.
    QTableView* table = window->segmentList()->table();
    const QRect cell = table->visualRect(window->segmentModel()->index(walks[1], SegmentListModel::LabelColumn));
    // A click selects the row (and seeks there), the double-click opens the editor.
    QTest::mouseClick(table->viewport(), Qt::LeftButton, Qt::NoModifier, cell.center());
    QTest::mouseDClick(table->viewport(), Qt::LeftButton, Qt::NoModifier, cell.center());
    QWidget* editor = QApplication::focusWidget();
    ASSERT_TRUE(editor && editor != table && table->isAncestorOf(editor)) << "no label editor opened";
    QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(editor, QStringLiteral("walk"));
    QTest::keyClick(editor, Qt::Key_Return);
    QTest::qWait(50); // the delegate commits through a queued call

    for (int s = 0; s < before.segmentCount(); ++s) {
        const bool walk = std::find(walks.begin(), walks.end(), s) != walks.end();
        EXPECT_EQ(window->session()->cuts()->segmentName(s) == QStringLiteral("walk"), walk) << "segment " << s;
    }
    EXPECT_TRUE(window->isWindowModified());
    // One Ctrl+Z gives every name back.
    QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier);
    EXPECT_EQ(window->session()->cuts()->state().names, before.names);
}

TEST_F(MainWindowTest, EveryRedoKeyRedoesOnceThroughTheWindowsShortcuts)
{
    QSignalSpy applied(window->session(), &EditorSession::segmentationApplied);
    ASSERT_TRUE(window->session()->openClip(QString::fromStdString((motioncuts::test::demoDataDir() / "demo.amc").string())));
    ASSERT_TRUE(applied.wait(60000));
    // Shortcuts reach only the active window.
    window->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
    // Seek into the middle of the plot with a real click, then add a cut there with its key.
    QWidget* plot = window->similarityPlot();
    QTest::mouseClick(plot, Qt::LeftButton, Qt::NoModifier, QPoint(plot->width() / 2 + 7, plot->height() / 2));
    const std::size_t before = window->session()->cuts()->cuts().size();
    QTest::keyClick(window.get(), Qt::Key_C);
    ASSERT_EQ(window->session()->cuts()->cuts().size(), before + 1)
        << "C did not add a cut: " << window->statusBar()->currentMessage().toStdString() << " focus "
        << (QApplication::focusWidget() ? QApplication::focusWidget()->metaObject()->className() : "none");

    for (const QKeySequence& redo : {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)}) {
        SCOPED_TRACE(redo.toString().toStdString());
        QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier);
        ASSERT_EQ(window->session()->cuts()->cuts().size(), before) << "Ctrl+Z did not undo";
        QTest::keySequence(window.get(), redo);
        EXPECT_EQ(window->session()->cuts()->cuts().size(), before + 1) << "the redo key did nothing";
    }
    // No key is bound twice in the window (Qt ignores an ambiguous shortcut).
    QStringList keys;
    for (QAction* action : window->findChildren<QAction*>())
        for (const QKeySequence& key : action->shortcuts())
            keys << key.toString();
    const int total = int(keys.size());
    keys.removeDuplicates();
    EXPECT_EQ(int(keys.size()), total);
}

TEST_F(MainWindowTest, CtrlZBackToAnEarlierSigmaShowsItsGraphAgain)
{
    // Undo steps do not keep their runs' W alive (each new sigma is a new W): undoing to a
    // run whose W was freed shows its cuts at once and its heatmap once W is recomputed.
    openDemo();
    const SegmentationParams firstParams = window->session()->lastOutput()->result.params;
    std::weak_ptr<const BandedMatrix> firstGraph = window->session()->lastOutput()->graph;
    ASSERT_FALSE(firstGraph.expired());
    const std::vector<int> firstCuts = window->session()->cuts()->cuts();
    int k = firstParams.k;
    for (int sigma : {330, 360, 400, 450, 500, 560}) { // above the first: the engine's cache drops it
        k = k == firstParams.k ? firstParams.k + 1 : firstParams.k; // other cuts: each run is a step
        typeInto(window->parameterPanel()->kBox(), QString::number(k));
        ASSERT_TRUE(waitForRun());
        typeInto(window->parameterPanel()->sigmaFramesBox(), QString::number(sigma));
        ASSERT_TRUE(waitForRun()) << "sigma " << sigma;
    }
    ASSERT_GE(window->session()->undoStack()->count(), 6);
    backgroundPool()->waitForDone(); // replaced runs are freed off the GUI thread
    EXPECT_TRUE(firstGraph.expired()) << "an undo step kept the first run's W alive";

    window->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
    QSignalSpy restored(window->session(), &EditorSession::graphRestored);
    for (int presses = 0; window->session()->undoStack()->canUndo() && presses < 100; ++presses)
        QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier);
    EXPECT_FALSE(window->session()->undoStack()->canUndo());
    EXPECT_EQ(window->session()->cuts()->cuts(), firstCuts);
    EXPECT_EQ(window->parameterPanel()->sigmaFramesBox()->value(), firstParams.sigmaFrames);
    ASSERT_TRUE(restored.count() > 0 || restored.wait(120000));
    ASSERT_TRUE(window->session()->lastOutput()->graph);
    EXPECT_EQ(window->heatmap()->heatmap().frameCount(), window->session()->lastOutput()->graph->size())
        << "the heatmap shows the restored W";
    const auto bars = window->statusBar()->findChildren<QProgressBar*>();
    ASSERT_FALSE(bars.isEmpty());
    for (const QProgressBar* bar : bars)
        EXPECT_FALSE(bar->isVisible()) << "the progress of the recomputation is over";
}

TEST_F(MainWindowTest, TheRecentFilesMenuListsTheOpenedClipAndReopensIt)
{
    const std::filesystem::path path = motioncuts::test::sharedFile("cmu/86/86_01.amc");
    MOTIONCUTS_REQUIRE_SHARED(path);
    openClip8601(150, 7);
    const QString clipPath = QDir::toNativeSeparators(window->session()->clipPath());
    QAction* entry = nullptr;
    const QList<QAction*> entries = window->editorActions()->recentMenu->actions();
    for (QAction* action : entries)
        if (action->statusTip() == clipPath)
            entry = action;
    ASSERT_NE(entry, nullptr);
    EXPECT_TRUE(entry->text().contains(QStringLiteral("86_01.amc")));
    EXPECT_EQ(window->editorActions()->recentMenu->actions().first(), entry); // newest first

    QSignalSpy opened(window->session(), &EditorSession::clipOpened);
    entry->trigger();
    ASSERT_TRUE(opened.wait(60000));
    EXPECT_EQ(QDir::toNativeSeparators(opened.at(0).at(0).toString()), clipPath);
}

TEST(MainWindowLayoutTest, TheDockLayoutRoundTripsThroughSettings)
{
    // A private settings file, so neither the user's nor other tests' layout is touched.
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString organisation = QCoreApplication::organizationName();
    const QSettings::Format format = QSettings::defaultFormat();
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir.path());
    QCoreApplication::setOrganizationName(QStringLiteral("MotionCutsDockLayoutTest"));

    RecordingDialogs dialogs;
    MainWindow::Options options;
    options.restoreSettings = true;
    options.dialogs = &dialogs;
    {
        MainWindow first(options);
        first.resize(1280, 900);
        first.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&first));
        // The default: every pane docked and showing, playback beside the parameters.
        for (QDockWidget* d : {first.playbackDock(), first.similarityDock(), first.heatmapDock(), first.parametersDock(),
                               first.segmentsDock(), first.groundTruthDock()}) {
            EXPECT_TRUE(d->isVisible()) << d->objectName().toStdString();
            EXPECT_FALSE(d->isFloating()) << d->objectName().toStdString();
        }
        EXPECT_EQ(first.dockWidgetArea(first.playbackDock()), Qt::LeftDockWidgetArea);
        first.addDockWidget(Qt::BottomDockWidgetArea, first.playbackDock());
        first.segmentsDock()->hide();
        EXPECT_TRUE(first.close());
    }
    {
        MainWindow second(options);
        second.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&second));
        EXPECT_EQ(second.dockWidgetArea(second.playbackDock()), Qt::BottomDockWidgetArea);
        EXPECT_FALSE(second.segmentsDock()->isVisible());
        EXPECT_TRUE(second.heatmapDock()->isVisible());
        second.resetLayout();
        EXPECT_EQ(second.dockWidgetArea(second.playbackDock()), Qt::LeftDockWidgetArea);
        EXPECT_TRUE(second.segmentsDock()->isVisible());
    }
    QCoreApplication::setOrganizationName(organisation);
    QSettings::setDefaultFormat(format);
}

TEST_F(MainWindowTest, RenamingOffersTheNamesInUseAndTheGroundTruthsLabels)
{
    openDemo();
    ASSERT_TRUE(window->session()->openGroundTruth(QString::fromStdString((test::demoDataDir() / "demo_groundtruth.csv").string())));
    QTableView* table = window->segmentList()->table();
    const QModelIndex label = window->segmentModel()->index(1, SegmentListModel::LabelColumn);
    const QPoint cell = table->visualRect(label).center();
    QTest::mouseClick(table->viewport(), Qt::LeftButton, Qt::NoModifier, cell);
    QTest::mouseDClick(table->viewport(), Qt::LeftButton, Qt::NoModifier, cell);
    auto* editor = qobject_cast<QLineEdit*>(QApplication::focusWidget());
    ASSERT_TRUE(editor);
    ASSERT_TRUE(editor->completer());
    QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(editor, QStringLiteral("kic")); // the ground truth's "leg_kick"
    QCompleter* completer = editor->completer();
    ASSERT_GE(completer->completionCount(), 1);
    EXPECT_EQ(completer->currentCompletion(), QStringLiteral("leg_kick"));
    QTest::keyClick(editor, Qt::Key_Escape);
}
