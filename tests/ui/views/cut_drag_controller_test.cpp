// SPDX-License-Identifier: MIT
// Dragging cuts with the mouse on the similarity plot and the timeline (real mouse events):
// the cut follows the mouse, the drag is one undo entry, marks the clip modified and is
// protected from an automatic run like every other hand edit.
#include "tests/ui/editor_window_fixture.h"
#include "ui/editor_actions.h"
#include "ui/session/cut_document.h"
#include "ui/views/cut_drag_controller.h"
#include "ui/workers/segmentation_output.h"

#include <QAction>
#include <cmath>
#include "ui/views/similarity_plot.h"
#include "ui/views/timeline_widget.h"

#include <QUndoStack>

#include <cstdlib>

using namespace motioncuts;
using motioncuts::test::EditorWindowFixture;

namespace {

class CutDragTest : public EditorWindowFixture {
protected:
    /// Presses on cut `cut`'s handle on the plot and moves right by `pixels` in 3 px steps,
    /// checking after each step (unless `snapping`) that the document's cut is under the
    /// mouse. Returns the last x.
    QPoint dragOnPlot(int cut, int pixels, bool snapping = false)
    {
        SimilarityPlot* plot = window->similarityPlot();
        const QPoint start = plot->cutHandleCentre(cut).toPoint();
        QTest::mousePress(plot, Qt::LeftButton, Qt::NoModifier, start);
        QPoint at = start;
        for (int dx = 3; dx <= pixels; dx += 3) {
            at = start + QPoint(dx, 0);
            QTest::mouseMove(plot, at);
            if (dx > 12 && !snapping) { // past the drag threshold
                const int cutFrame = window->session()->cuts()->cuts()[size_t(cut)];
                EXPECT_LE(std::abs(cutFrame - plot->frameAtX(at.x())), 1) << "after " << dx << " px the cut stopped following";
                EXPECT_EQ(plot->overlay().cuts[size_t(cut)], cutFrame);
            }
        }
        return at;
    }
};

} // namespace

TEST_F(CutDragTest, ACutDraggedOnThePlotFollowsTheMouseAndIsOneUndoEntry)
{
    openDemo();
    ASSERT_GE(window->session()->cuts()->cuts().size(), 2u);
    const std::vector<int> before = window->session()->cuts()->cuts();
    const QPoint end = dragOnPlot(0, 60);
    // Protected and modified already while the button is down.
    EXPECT_TRUE(window->session()->cuts()->isHandEdited());
    EXPECT_TRUE(window->session()->isModified());
    QTest::mouseRelease(window->similarityPlot(), Qt::LeftButton, Qt::NoModifier, end);

    const std::vector<int> after = window->session()->cuts()->cuts();
    EXPECT_GT(after[0], before[0] + 5);
    EXPECT_EQ(window->session()->undoStack()->count(), 1);
    EXPECT_TRUE(window->isWindowModified());

    QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier);
    EXPECT_EQ(window->session()->cuts()->cuts(), before);
    EXPECT_FALSE(window->session()->isModified());
    QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    EXPECT_EQ(window->session()->cuts()->cuts(), after);
}

TEST_F(CutDragTest, AnAutomaticRunAsksBeforeReplacingACutDraggedOnThePlot)
{
    openDemo();
    const QPoint end = dragOnPlot(0, 45);
    QTest::mouseRelease(window->similarityPlot(), Qt::LeftButton, Qt::NoModifier, end);
    const std::vector<int> dragged = window->session()->cuts()->cuts();

    dialogs.answer = false; // keep my edit
    QSignalSpy applied(window->session(), &EditorSession::segmentationApplied);
    QTest::keyClick(window.get(), Qt::Key_F5);
    ASSERT_TRUE(applied.wait(120000));
    EXPECT_EQ(dialogs.questions.size(), 1);
    EXPECT_EQ(window->session()->cuts()->cuts(), dragged);
}

TEST_F(CutDragTest, EscapeDuringAPlotDragPutsTheCutBackWithoutAnUndoEntry)
{
    openDemo();
    const std::vector<int> before = window->session()->cuts()->cuts();
    const QPoint end = dragOnPlot(0, 30);
    QTest::keyClick(window->similarityPlot(), Qt::Key_Escape);
    QTest::mouseRelease(window->similarityPlot(), Qt::LeftButton, Qt::NoModifier, end);
    EXPECT_EQ(window->session()->cuts()->cuts(), before);
    EXPECT_EQ(window->session()->undoStack()->count(), 0);
    EXPECT_FALSE(window->session()->isModified());
    EXPECT_FALSE(window->session()->cuts()->isHandEdited());
}

TEST_F(CutDragTest, ACutDraggedOnTheTimelineIsOneUndoEntry)
{
    openDemo();
    TimelineWidget* timeline = window->timeline();
    const std::vector<int> before = window->session()->cuts()->cuts();
    const QPoint start(int(std::lround(timeline->frameToX(before[0]))), timeline->height() / 2);
    QTest::mousePress(timeline, Qt::LeftButton, Qt::NoModifier, start);
    for (int dx = 2; dx <= 30; dx += 2)
        QTest::mouseMove(timeline, start + QPoint(dx, 0));
    QTest::mouseRelease(timeline, Qt::LeftButton, Qt::NoModifier, start + QPoint(30, 0));
    EXPECT_EQ(window->session()->cuts()->cuts()[0], timeline->xToFrame(start.x() + 30));
    EXPECT_EQ(window->session()->undoStack()->count(), 1);
    QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier);
    EXPECT_EQ(window->session()->cuts()->cuts(), before);
}

TEST_F(CutDragTest, WithSnapOnADraggedCutLandsOnTheDeepestDipNearTheMouse)
{
    openDemo();
    QTest::keyClick(window.get(), Qt::Key_S); // Edit > Snap Cuts to Dips
    ASSERT_TRUE(window->editorActions()->snapToDips->isChecked());
    const auto run = window->session()->lastOutput();
    ASSERT_TRUE(run);
    const QPoint end = dragOnPlot(0, 45, /*snapping=*/true);
    QTest::mouseRelease(window->similarityPlot(), Qt::LeftButton, Qt::NoModifier, end);
    const int mouseFrame = window->similarityPlot()->frameAtX(end.x());
    const int cut = window->session()->cuts()->cuts()[0];
    const int radius = int(std::lround(0.5 * window->session()->clip()->motion.fps));
    EXPECT_EQ(cut, CutDragController::nearestDip(*run, mouseFrame, radius));
    EXPECT_LE(std::abs(cut - mouseFrame), radius);
    // It is the lowest point of the curve that close.
    float lowest = 2.0f, atCut = 2.0f;
    for (size_t k = 0; k + 1 < run->workingFrameNumbers.size() && k < run->neighbourSimilarity.size(); ++k) {
        const int candidate = run->workingFrameNumbers[k + 1];
        if (std::abs(candidate - mouseFrame) > radius)
            continue;
        lowest = std::min(lowest, run->neighbourSimilarity[k]);
        if (candidate == cut)
            atCut = run->neighbourSimilarity[k];
    }
    EXPECT_EQ(atCut, lowest);
    EXPECT_EQ(window->session()->undoStack()->count(), 1); // still one step
}
