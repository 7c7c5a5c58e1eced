// SPDX-License-Identifier: MIT
// CutState transforms, CutDocument's invariants and CutStateCommand: every edit is a pure
// state transform, undoable and redoable, and a drag is one step.
#include "ui/session/cut_document.h"
#include "ui/session/cut_state.h"
#include "ui/session/cut_state_command.h"
#include "ui/workers/segmentation_output.h"

#include <QUndoStack>

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

using namespace motioncuts;

namespace {

const CutState FourSegments{{200, 500, 800}, {0, 1, 2, 1}, {"A", "B", "C", "B"}};

struct Fixture {
    CutDocument document;
    QUndoStack undo;
    Fixture()
    {
        document.reset(1, 1000);
        document.setState(FourSegments);
    }
    void push(const CutState& after, int gesture = 0)
    {
        CutStateCommand::Options options;
        options.gesture = gesture;
        undo.push(new CutStateCommand(&document, after, QStringLiteral("edit"), options));
    }
    void pushAutomatic(const CutState& after, std::shared_ptr<const SegmentationOutput> run = nullptr)
    {
        CutStateCommand::Options options;
        options.automatic = true;
        options.run = std::move(run);
        undo.push(new CutStateCommand(&document, after, QStringLiteral("auto"), options));
    }
};

} // namespace

TEST(CutState, TransformsKeepOneLabelAndOneNamePerSegment)
{
    const CutState split = FourSegments.withCut(650);
    EXPECT_EQ(split.cuts, (std::vector<int>{200, 500, 650, 800}));
    EXPECT_EQ(split.labels, (std::vector<int>{0, 1, 2, 2, 1})); // the split segment's label on both halves
    EXPECT_EQ(split.names, (QStringList{"A", "B", "C", "C", "B"}));

    const CutState joined = FourSegments.withoutCut(0);
    EXPECT_EQ(joined.cuts, (std::vector<int>{500, 800}));
    EXPECT_EQ(joined.labels, (std::vector<int>{0, 2, 1})); // the earlier segment's label
    EXPECT_EQ(joined.names, (QStringList{"A", "C", "B"}));

    const CutState merged = FourSegments.merged(1, 3);
    EXPECT_EQ(merged.cuts, (std::vector<int>{200}));
    EXPECT_EQ(merged.labels, (std::vector<int>{0, 1}));
    EXPECT_EQ(merged.names, (QStringList{"A", "B"}));

    EXPECT_EQ(FourSegments.withCutMoved(1, 499).cuts, (std::vector<int>{200, 499, 800}));
}

TEST(CutState, RenamingASegmentRenamesItsBehaviour)
{
    const CutState renamed = FourSegments.renamed(1, QStringLiteral("walk"));
    EXPECT_EQ(renamed.names, (QStringList{"A", "walk", "C", "walk"})); // segments 1 and 3 share label 1
    EXPECT_EQ(FourSegments.segmentsLabelled(1), 2);
}

TEST(CutState, RejectsEditsThatBreakTheOrder)
{
    EXPECT_THROW((void)FourSegments.withCut(500), std::invalid_argument);
    EXPECT_THROW((void)FourSegments.withoutCut(3), std::invalid_argument);
    EXPECT_THROW((void)FourSegments.withCutMoved(1, 200), std::invalid_argument);
    EXPECT_THROW((void)FourSegments.withCutMoved(1, 800), std::invalid_argument);
    EXPECT_THROW((void)FourSegments.merged(2, 2), std::invalid_argument);
    EXPECT_THROW((void)FourSegments.merged(0, 4), std::invalid_argument);
    EXPECT_THROW((void)FourSegments.renamed(4, QStringLiteral("x")), std::invalid_argument);
}

TEST(CutDocument, RejectsCutsOutOfOrderOrOutsideTheClip)
{
    CutDocument document;
    document.reset(1, 100);
    EXPECT_THROW(document.setState(CutState{{50, 40}, {}, {}}), std::invalid_argument);
    EXPECT_THROW(document.setState(CutState{{1}, {}, {}}), std::invalid_argument);
    EXPECT_THROW(document.setState(CutState{{101}, {}, {}}), std::invalid_argument);
    document.setState(CutState{{100}, {3}, {}});
    EXPECT_EQ(document.segmentCount(), 2);
    EXPECT_EQ(document.state().names.size(), 2); // padded
}

TEST(CutDocument, ClampsACutBetweenItsNeighbours)
{
    Fixture f;
    EXPECT_EQ(f.document.clampCut(1, 100), 201);
    EXPECT_EQ(f.document.clampCut(1, 5000), 799);
    EXPECT_EQ(f.document.clampCut(0, -3), 2);
    EXPECT_FALSE(f.document.canInsertCut(500));
    EXPECT_FALSE(f.document.canInsertCut(1));
    EXPECT_TRUE(f.document.canInsertCut(1000));
}

TEST(CutStateCommand, AddDeleteMergeRenameAreUndoable)
{
    Fixture f;
    f.push(f.document.state().withCut(650));
    EXPECT_EQ(f.document.cuts(), (std::vector<int>{200, 500, 650, 800}));
    EXPECT_TRUE(f.document.isHandEdited());
    f.push(f.document.state().withoutCut(0));
    f.push(f.document.state().merged(1, 3));
    EXPECT_EQ(f.document.cuts(), (std::vector<int>{500}));
    f.push(f.document.state().renamed(1, QStringLiteral("kick")));
    EXPECT_EQ(f.document.segmentName(1), QStringLiteral("kick"));

    while (f.undo.canUndo())
        f.undo.undo();
    EXPECT_EQ(f.document.state(), FourSegments);
    EXPECT_FALSE(f.document.isHandEdited());
    while (f.undo.canRedo())
        f.undo.redo();
    EXPECT_EQ(f.document.cuts(), (std::vector<int>{500}));
    EXPECT_EQ(f.document.segmentName(1), QStringLiteral("kick"));
}

TEST(CutStateCommand, StepsOfOneGestureMergeAndAGestureBackToItsStartLeavesNone)
{
    Fixture f;
    for (int frame = 505; frame <= 530; frame += 5)
        f.push(f.document.state().withCutMoved(1, frame), /*gesture=*/1);
    EXPECT_EQ(f.undo.count(), 1);
    f.push(f.document.state().withCutMoved(1, 540), /*gesture=*/2); // the next drag
    EXPECT_EQ(f.undo.count(), 2);
    f.push(f.document.state().withCutMoved(1, 530), /*gesture=*/2); // dragged back
    EXPECT_EQ(f.undo.count(), 1);
    EXPECT_EQ(f.document.cuts()[1], 530);
    f.undo.undo();
    EXPECT_EQ(f.document.cuts()[1], 500);
    EXPECT_FALSE(f.document.isHandEdited());
    f.push(f.document.state().withCutMoved(1, 501)); // gesture 0: a step of its own each time
    f.push(f.document.state().withCutMoved(1, 502));
    EXPECT_EQ(f.undo.count(), 2); // the undone drag was dropped by the first new step
}

TEST(CutStateCommand, AnAutomaticResultClearsTheHandEditedFlagAndUndoRestoresEdits)
{
    Fixture f;
    f.push(f.document.state().renamed(0, QStringLiteral("walk")));
    ASSERT_TRUE(f.document.isHandEdited());
    const CutState edited = f.document.state();
    f.pushAutomatic(CutState{{300}, {0, 1}, {}});
    EXPECT_FALSE(f.document.isHandEdited());
    EXPECT_EQ(f.document.cuts(), (std::vector<int>{300}));
    f.undo.undo();
    EXPECT_EQ(f.document.state(), edited);
    EXPECT_TRUE(f.document.isHandEdited());
}

TEST(CutStateCommand, UndoingAnAutomaticResultBringsBackTheRunShownWithTheCutsBefore)
{
    Fixture f;
    auto first = std::make_shared<SegmentationOutput>();
    first->result.params.k = 4;
    f.document.setRun(first);
    auto second = std::make_shared<SegmentationOutput>();
    second->result.params.k = 2;
    f.pushAutomatic(CutState{{300}, {0, 1}, {}}, second);
    EXPECT_EQ(f.document.run(), second);
    f.push(f.document.state().renamed(0, QStringLiteral("walk"))); // a hand edit keeps the run
    EXPECT_EQ(f.document.run(), second);
    f.undo.undo();
    f.undo.undo();
    EXPECT_EQ(f.document.run(), first);
    f.undo.redo();
    EXPECT_EQ(f.document.run(), second);
}
