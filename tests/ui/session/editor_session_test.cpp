// SPDX-License-Identifier: MIT
// The editing rules, on a session without a window: the first result is not an edit, a
// new result asks before replacing hand edits and is one undo step with its parameters,
// a ground truth asked for while a clip is read belongs to that clip, projects round-trip,
// a restored session stays unsaved until saved.
#include "ui/session/editor_session.h"

#include "core/engine/segmentation_engine.h"
#include "tests/support/shared_data.h"
#include "tests/ui/recording_dialogs.h"
#include "ui/session/cut_document.h"
#include "ui/session/project_file.h"
#include "ui/workers/background_pool.h"
#include "ui/workers/segmentation_output.h"

#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QThreadPool>
#include <QUndoStack>

#include <cstring>

#include <gtest/gtest.h>

using namespace motioncuts;

namespace {

QString demo(const char* name)
{
    return QString::fromStdString((test::demoDataDir() / name).string());
}

class EditorSessionTest : public ::testing::Test {
protected:
    /// Opens the demo clip with K = `k` and waits for its first result.
    void openDemo(int k = 4)
    {
        SegmentationParams params = session.params();
        params.k = k;
        params.autoK = false;
        session.setParams(params); // no clip yet: no run
        QSignalSpy applied(&session, &EditorSession::segmentationApplied);
        ASSERT_TRUE(session.openClip(demo("demo.amc")));
        EXPECT_TRUE(session.isOpeningClip());
        ASSERT_TRUE(applied.wait(120000));
        ASSERT_TRUE(session.hasClip());
    }

    bool waitForRun()
    {
        QSignalSpy applied(&session, &EditorSession::segmentationApplied);
        return applied.wait(120000);
    }

    test::RecordingDialogs dialogs;
    EditorSession session{&dialogs};
};

} // namespace

TEST_F(EditorSessionTest, TheFirstResultIsNotAnEdit)
{
    openDemo(4);
    EXPECT_EQ(session.cuts()->segmentCount(), 4);
    EXPECT_FALSE(session.isModified());
    EXPECT_EQ(session.undoStack()->count(), 0);
    ASSERT_TRUE(session.lastOutput());
    EXPECT_EQ(session.lastOutput()->result.cuts, session.cuts()->cuts());
}

TEST_F(EditorSessionTest, ANewResultAsksBeforeReplacingHandEditsAndUndoBringsBackCutsAndParameters)
{
    openDemo(4);
    const int first = session.cuts()->cuts()[0];
    session.moveCut(0, first + 40);
    ASSERT_TRUE(session.cuts()->isHandEdited());
    const CutState edited = session.cuts()->state();
    const auto runBefore = session.lastOutput();

    // Declined: cuts, run and parameters shown stay those of the edited cuts.
    dialogs.answer = false;
    SegmentationParams five = session.params();
    five.k = 5;
    session.setParams(five);
    ASSERT_TRUE(waitForRun());
    EXPECT_EQ(dialogs.questions.size(), 1);
    EXPECT_EQ(session.cuts()->state(), edited);
    EXPECT_EQ(session.lastOutput(), runBefore);

    // Accepted: one undo step; undo restores the edits and the run's parameters.
    dialogs.answer = true;
    SegmentationParams six = session.params();
    six.k = 6;
    session.setParams(six);
    ASSERT_TRUE(waitForRun());
    EXPECT_EQ(session.cuts()->segmentCount(), 6);
    EXPECT_FALSE(session.cuts()->isHandEdited());
    EXPECT_EQ(session.params().k, 6);
    session.undoStack()->undo();
    EXPECT_EQ(session.cuts()->state(), edited);
    EXPECT_EQ(session.lastOutput(), runBefore);
    EXPECT_EQ(session.params().k, 4);
}

TEST_F(EditorSessionTest, UndoStepsDoNotKeepTheGraphsOfTheirRunsAliveAndUndoBringsAFreedOneBack)
{
    // Every new sigma is a new W (0.6 GB at an hour of capture): steps that held their runs'
    // graphs piled them up. Seven runs, each a step (K alternates, so the cuts differ).
    openDemo(4);
    std::vector<std::weak_ptr<const BandedMatrix>> graphs{session.lastOutput()->graph};
    const SegmentationParams first = session.lastOutput()->result.params;
    int k = 4;
    // Sigmas above the first run's: the engine's cache drops the smallest key first.
    for (double sigma : {330.0, 360.0, 400.0, 450.0, 500.0, 560.0}) {
        SegmentationParams params = session.params();
        params.sigmaFrames = sigma;
        params.k = k = (k == 4 ? 5 : 4);
        session.setParams(params);
        ASSERT_TRUE(waitForRun()) << "sigma " << sigma;
        ASSERT_TRUE(session.lastOutput()->graph);
        graphs.push_back(session.lastOutput()->graph);
    }
    ASSERT_EQ(session.undoStack()->count(), 6);
    backgroundPool()->waitForDone(); // replaced runs are freed on pool threads
    int alive = 0;
    for (const auto& graph : graphs)
        alive += graph.expired() ? 0 : 1;
    // What remains is the engine's cache of recent graphs (a few W's and their refinements').
    EXPECT_LE(alive, 4) << "of " << graphs.size() << " graphs";
    EXPECT_TRUE(graphs.front().expired()) << "the first run's W outlived every cache";

    // Undo to the first run: it comes back without W, and the session recomputes it.
    QSignalSpy restored(&session, &EditorSession::graphRestored);
    while (session.undoStack()->canUndo())
        session.undoStack()->undo();
    ASSERT_EQ(session.lastOutput()->result.params.sigmaFrames, first.sigmaFrames);
    ASSERT_TRUE(restored.count() > 0 || restored.wait(120000));
    const auto& graph = session.lastOutput()->graph;
    ASSERT_TRUE(graph);
    const auto fresh = SegmentationEngine(session.clip()).graph(first);
    ASSERT_EQ(graph->size(), fresh->size());
    ASSERT_EQ(graph->bandwidth(), fresh->bandwidth());
    EXPECT_EQ(std::memcmp(graph->upperRow(0), fresh->upperRow(0), fresh->memoryBytes()), 0);
    EXPECT_EQ(session.cuts()->cuts(), session.lastOutput()->result.cuts);
}

TEST_F(EditorSessionTest, EditsThatCannotBeMadeSaySoAndPushNothing)
{
    openDemo(4);
    const int cut = session.cuts()->cuts()[0];
    QSignalSpy messages(&session, &EditorSession::statusMessage);
    EXPECT_FALSE(session.addCut(cut));
    EXPECT_FALSE(session.addCut(session.cuts()->firstFrame()));
    EXPECT_FALSE(session.removeCut(-1));
    EXPECT_FALSE(session.mergeSegments(3, 4));
    EXPECT_EQ(messages.count(), 4);
    EXPECT_EQ(session.undoStack()->count(), 0);
    EXPECT_TRUE(session.addCut(cut + 10));
    EXPECT_TRUE(session.renameSegment(0, QStringLiteral("walk")));
    EXPECT_TRUE(session.mergeSegments(0, 1));
    EXPECT_EQ(session.undoStack()->count(), 3);
    EXPECT_TRUE(session.isModified());
}

TEST_F(EditorSessionTest, GroundTruthAskedForWhileReadingBelongsToTheNewClipAndScoresItsCuts)
{
    ASSERT_TRUE(session.openClip(demo("demo.amc")));
    ASSERT_TRUE(session.openGroundTruth(demo("demo_groundtruth.csv"))); // kept for the clip being read
    EXPECT_FALSE(session.groundTruth());
    ASSERT_TRUE(waitForRun());
    ASSERT_TRUE(session.groundTruth());
    EXPECT_EQ(session.groundTruthSegmentCount(), 6);
    ASSERT_TRUE(session.evaluation());
    EXPECT_EQ(session.evaluation()->reported, int(session.cuts()->cuts().size()));

    // A tighter tolerance can only lose matches.
    const int correct = session.evaluation()->correct;
    session.setToleranceSeconds(0.0);
    EXPECT_LE(session.evaluation()->correct, correct);
    EXPECT_TRUE(dialogs.errors.isEmpty()) << dialogs.errors.join('\n').toStdString();
}

TEST_F(EditorSessionTest, AProjectRoundTripsCutsNamesParametersAndGroundTruth)
{
    openDemo(4);
    ASSERT_TRUE(session.openGroundTruth(demo("demo_groundtruth.csv")));
    session.setToleranceSeconds(0.5);
    session.moveCut(1, session.cuts()->cuts()[1] - 25);
    session.renameSegment(2, QStringLiteral("punch"));
    const CutState edited = session.cuts()->state();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("demo.mcproj"));
    ASSERT_TRUE(session.saveProject(path));
    EXPECT_FALSE(session.isModified());

    test::RecordingDialogs otherDialogs;
    EditorSession other(&otherDialogs);
    QSignalSpy applied(&other, &EditorSession::segmentationApplied);
    ASSERT_TRUE(other.openProject(path));
    ASSERT_TRUE(applied.wait(120000));
    EXPECT_EQ(other.cuts()->state(), edited); // the saved cuts win over the automatic run
    EXPECT_TRUE(other.cuts()->isHandEdited());
    EXPECT_EQ(other.params().k, 4);
    EXPECT_DOUBLE_EQ(other.toleranceSeconds(), 0.5);
    ASSERT_TRUE(other.groundTruth());
    EXPECT_FALSE(other.isModified());
    EXPECT_EQ(other.projectPath(), path);
}

TEST_F(EditorSessionTest, ARestoredSessionIsUnsavedUntilSaved)
{
    openDemo(4);
    session.addCut(session.cuts()->cuts()[0] + 30);
    const ProjectFile snapshot = session.snapshot();

    test::RecordingDialogs otherDialogs;
    EditorSession restored(&otherDialogs);
    QSignalSpy applied(&restored, &EditorSession::segmentationApplied);
    ASSERT_TRUE(restored.restoreProject(snapshot, {}));
    ASSERT_TRUE(applied.wait(120000));
    EXPECT_EQ(restored.cuts()->state(), snapshot.cuts);
    EXPECT_TRUE(restored.isModified());

    // Closing it asks; "Cancel" keeps it open.
    otherDialogs.saveChoice = UserDialogs::SaveChoice::Cancel;
    EXPECT_FALSE(restored.maybeSave());
    QTemporaryDir dir;
    otherDialogs.nextFile = dir.filePath(QStringLiteral("restored"));
    ASSERT_TRUE(restored.save());
    EXPECT_FALSE(restored.isModified());
    EXPECT_TRUE(restored.projectPath().endsWith(QStringLiteral("restored.mcproj")));
}

TEST_F(EditorSessionTest, AClipThatCannotBeReadLeavesTheOpenOneAndNamesTheFile)
{
    openDemo(4);
    const CutState before = session.cuts()->state();
    QTemporaryDir dir;
    const QString broken = dir.filePath(QStringLiteral("broken.bvh"));
    {
        QFile file(broken);
        ASSERT_TRUE(file.open(QIODevice::WriteOnly));
        file.write("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n");
    }
    QSignalSpy failed(&session, &EditorSession::clipOpenFailed);
    ASSERT_TRUE(session.openClip(broken));
    ASSERT_TRUE(failed.wait(60000));
    ASSERT_EQ(dialogs.errors.size(), 1);
    EXPECT_TRUE(dialogs.errors[0].contains(QStringLiteral("broken.bvh"))) << dialogs.errors[0].toStdString();
    EXPECT_TRUE(session.clipPath().endsWith(QStringLiteral("demo.amc")));
    EXPECT_EQ(session.cuts()->state(), before);
}
