// SPDX-License-Identifier: MIT
// The editor on small screens: it fits a 1280x720 screen, at 1024x640 no pane overlaps
// another or is squeezed below what it needs (the frame counter stays readable), and height
// beyond that goes to the skeleton view, not the similarity plot.
#include "tests/ui/editor_window_fixture.h"
#include "ui/views/similarity_plot.h"
#include "ui/views/skeleton_view.h"

#include <QDockWidget>
#include <QLabel>
#include <QLayout>

#include <string>

using namespace motioncuts;
using motioncuts::test::EditorWindowFixture;

namespace {

class MainWindowSizeTest : public EditorWindowFixture {
protected:
    void resizeTo(int width, int height)
    {
        window->resize(width, height);
        // Let the window system and the dock layout settle.
        QTest::qWait(200);
        QCoreApplication::processEvents();
    }

    QLabel* frameCounter() const
    {
        for (QLabel* label : window->playbackDock()->findChildren<QLabel*>())
            if (label->text().startsWith(QStringLiteral("frame")))
                return label;
        return nullptr;
    }

    QList<QDockWidget*> docks() const
    {
        return {window->playbackDock(), window->similarityDock(), window->heatmapDock(),
                window->parametersDock(), window->segmentsDock(), window->groundTruthDock()};
    }
};

} // namespace

TEST_F(MainWindowSizeTest, FitsA1280x720Screen)
{
    const QSize minimum = window->layout()->totalMinimumSize();
    std::string panes;
    for (QDockWidget* dock : docks())
        panes += " " + dock->objectName().toStdString() + " " + std::to_string(dock->minimumSizeHint().width()) + "x"
            + std::to_string(dock->minimumSizeHint().height());
    for (QWidget* w : window->findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly))
        if (w->isVisible())
            panes += " | " + std::string(w->metaObject()->className()) + " " + std::to_string(w->minimumSizeHint().width()) + "x"
                + std::to_string(w->minimumSizeHint().height()) + " min " + std::to_string(w->minimumWidth());
    panes += " | window " + std::to_string(window->minimumSizeHint().width()) + " layout " + std::to_string(minimum.width());
    // A 720-pixel screen keeps ~60 px for a panel and the title bar.
    EXPECT_LE(minimum.width(), 1024) << panes;
    EXPECT_LE(minimum.height(), 640) << panes;
}

TEST_F(MainWindowSizeTest, At1024x640NoPaneOverlapsAndTheFrameCounterIsReadable)
{
    openDemo();
    resizeTo(1024, 640);
    EXPECT_EQ(window->width(), 1024);
    EXPECT_EQ(window->height(), 640);
    const QList<QDockWidget*> all = docks();
    for (QDockWidget* dock : all) {
        SCOPED_TRACE(dock->objectName().toStdString());
        ASSERT_TRUE(dock->isVisible());
        // Inside the window, and not squeezed below the size its contents need.
        EXPECT_TRUE(window->rect().contains(dock->geometry())) << dock->geometry().x() << "," << dock->geometry().y() << " "
                                                               << dock->width() << "x" << dock->height();
        const QSize need = dock->minimumSizeHint();
        EXPECT_GE(dock->width(), need.width());
        EXPECT_GE(dock->height(), need.height());
        for (QDockWidget* other : all) {
            if (other != dock) {
                EXPECT_FALSE(dock->geometry().intersects(other->geometry())) << "overlaps " << other->objectName().toStdString();
            }
        }
    }
    QLabel* counter = frameCounter();
    ASSERT_NE(counter, nullptr);
    EXPECT_TRUE(counter->isVisible());
    EXPECT_GE(counter->width(), counter->sizeHint().width()); // the whole text, not clipped
    const QRect inDock(counter->mapTo(window->playbackDock(), QPoint(0, 0)), counter->size());
    EXPECT_TRUE(window->playbackDock()->rect().contains(inDock));
}

TEST_F(MainWindowSizeTest, ExtraHeightGoesToTheSkeletonViewNotThePlot)
{
    openDemo();
    resizeTo(1280, 700);
    const int plot = window->similarityPlot()->height();
    const int skeleton = window->skeletonView()->height();
    resizeTo(1280, 1000);
    const int plotGain = window->similarityPlot()->height() - plot;
    const int skeletonGain = window->skeletonView()->height() - skeleton;
    EXPECT_GT(skeletonGain, 150);
    EXPECT_LT(plotGain, skeletonGain / 2) << "plot +" << plotGain << " px, skeleton +" << skeletonGain << " px";
}
