// SPDX-License-Identifier: MIT
// CutDocument and the undo commands: every edit is undoable and redoable, a drag is one step.
#include "ui/add_cut_command.h"
#include "ui/cut_document.h"
#include "ui/merge_segments_command.h"
#include "ui/move_cut_command.h"
#include "ui/remove_cut_command.h"
#include "ui/rename_segment_command.h"
#include "ui/replace_cuts_command.h"
#include "ui/segmentation_output.h"

#include <QUndoStack>

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

using namespace motioncuts;

namespace {

struct Fixture {
    CutDocument document;
    QUndoStack undo;
    Fixture()
    {
        document.reset(1, 1000);
        document.setState(CutState{{200, 500, 800}, {0, 1, 2, 1}, {}});
    }
};

} // namespace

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

TEST(CutDocument, MovedCutsStayBetweenTheirNeighbours)
{
    Fixture f;
    EXPECT_EQ(f.document.moveCut(1, 100), 201);
    EXPECT_EQ(f.document.moveCut(1, 5000), 799);
    EXPECT_EQ(f.document.moveCut(0, -3), 2);
}

TEST(CutEditing, AddDeleteMergeRenameAreUndoable)
{
    Fixture f;
    const CutState original = f.document.state();

    f.undo.push(new AddCutCommand(&f.document, 650));
    EXPECT_EQ(f.document.cuts(), (std::vector<int>{200, 500, 650, 800}));
    EXPECT_EQ(f.document.segmentLabel(2), 2); // the split segment's label on both halves
    EXPECT_EQ(f.document.segmentLabel(3), 2);
    EXPECT_TRUE(f.document.isHandEdited());

    f.undo.push(new RemoveCutCommand(&f.document, 0));
    EXPECT_EQ(f.document.cuts(), (std::vector<int>{500, 650, 800}));

    f.undo.push(new MergeSegmentsCommand(&f.document, 1, 3));
    EXPECT_EQ(f.document.cuts(), (std::vector<int>{500}));

    f.undo.push(new RenameSegmentCommand(&f.document, 1, QStringLiteral("kick")));
    EXPECT_EQ(f.document.segmentName(1), QStringLiteral("kick"));

    while (f.undo.canUndo())
        f.undo.undo();
    EXPECT_EQ(f.document.state(), original);
    EXPECT_FALSE(f.document.isHandEdited());

    while (f.undo.canRedo())
        f.undo.redo();
    EXPECT_EQ(f.document.cuts(), (std::vector<int>{500}));
    EXPECT_EQ(f.document.segmentName(1), QStringLiteral("kick"));
}

TEST(CutEditing, ALiveDragIsOneUndoStep)
{
    Fixture f;
    // What MainWindow does: move live while dragging, then one command for the whole drag.
    for (int frame = 500; frame <= 560; frame += 5)
        f.document.moveCut(1, frame);
    f.document.moveCut(1, 500);
    f.undo.push(new MoveCutCommand(&f.document, 1, 500, 560));
    EXPECT_EQ(f.undo.count(), 1);
    EXPECT_EQ(f.document.cuts()[1], 560);
    f.undo.undo();
    EXPECT_EQ(f.document.cuts()[1], 500);
    f.undo.redo();
    EXPECT_EQ(f.document.cuts()[1], 560);
}

TEST(CutEditing, MergeableNudgesOfTheSameCutCollapse)
{
    Fixture f;
    f.undo.push(new MoveCutCommand(&f.document, 2, 800, 801, true));
    f.undo.push(new MoveCutCommand(&f.document, 2, 801, 802, true));
    f.undo.push(new MoveCutCommand(&f.document, 0, 200, 199, true)); // another cut: new step
    EXPECT_EQ(f.undo.count(), 2);
    f.undo.undo();
    f.undo.undo();
    EXPECT_EQ(f.document.cuts(), (std::vector<int>{200, 500, 800}));
}

TEST(CutEditing, ReplacingWithAnAutomaticResultClearsTheHandEditedFlagAndUndoRestoresEdits)
{
    Fixture f;
    f.undo.push(new RenameSegmentCommand(&f.document, 0, QStringLiteral("walk")));
    ASSERT_TRUE(f.document.isHandEdited());
    const CutState edited = f.document.state();
    f.undo.push(new ReplaceCutsCommand(&f.document, CutState{{300}, {0, 1}, {}}, true, QStringLiteral("auto")));
    EXPECT_FALSE(f.document.isHandEdited());
    EXPECT_EQ(f.document.cuts(), (std::vector<int>{300}));
    f.undo.undo();
    EXPECT_EQ(f.document.state(), edited);
    EXPECT_TRUE(f.document.isHandEdited());
}

TEST(CutEditing, MovesOfOneDragMergeAndADragBackToItsStartLeavesNoStep)
{
    Fixture f;
    for (int frame = 505; frame <= 530; frame += 5)
        f.undo.push(new MoveCutCommand(&f.document, 1, f.document.cuts()[1], frame, true, /*gesture=*/1));
    EXPECT_EQ(f.undo.count(), 1);
    f.undo.push(new MoveCutCommand(&f.document, 1, 530, 540, true, /*gesture=*/2)); // the next drag
    EXPECT_EQ(f.undo.count(), 2);
    f.undo.push(new MoveCutCommand(&f.document, 1, 540, 530, true, /*gesture=*/2)); // dragged back
    EXPECT_EQ(f.undo.count(), 1);
    EXPECT_EQ(f.document.cuts()[1], 530);
    f.undo.undo();
    EXPECT_EQ(f.document.cuts()[1], 500);
    EXPECT_FALSE(f.document.isHandEdited());
}

TEST(CutEditing, UndoingAnAutomaticResultBringsBackTheRunShownWithTheCutsBefore)
{
    Fixture f;
    auto first = std::make_shared<SegmentationOutput>();
    first->result.params.k = 4;
    f.document.setRun(first);
    auto second = std::make_shared<SegmentationOutput>();
    second->result.params.k = 2;
    f.undo.push(new ReplaceCutsCommand(&f.document, CutState{{300}, {0, 1}, {}}, true, QStringLiteral("auto"), second));
    EXPECT_EQ(f.document.run(), second);
    f.undo.push(new RenameSegmentCommand(&f.document, 0, QStringLiteral("walk"))); // a hand edit keeps the run
    EXPECT_EQ(f.document.run(), second);
    f.undo.undo();
    f.undo.undo();
    EXPECT_EQ(f.document.run(), first);
    f.undo.redo();
    EXPECT_EQ(f.document.run(), second);
}
