// SPDX-License-Identifier: MIT
// What the status bar, the run summary and the export say about the segments on screen,
// driven with real mouse and key events: a declined automatic run leaves no trace, the
// segment count follows edits, and without a clip there is no segment at all.
#include "core/io/number_format.h"
#include "tests/ui/editor_window_fixture.h"
#include "ui/session/cut_document.h"
#include "ui/panels/parameter_panel.h"
#include "ui/views/segment_list_model.h"
#include "ui/views/timeline_widget.h"

#include <QLabel>
#include <QSpinBox>
#include <QStatusBar>
#include <QTemporaryDir>

using namespace motioncuts;
using motioncuts::test::EditorWindowFixture;

namespace {

class SegmentCountLabelTest : public EditorWindowFixture {
protected:
    /// Every text the status bar shows: the message and the permanent labels.
    QStringList statusTexts() const
    {
        QStringList texts{window->statusBar()->currentMessage()};
        for (QLabel* label : window->statusBar()->findChildren<QLabel*>())
            if (label->isVisible())
                texts << label->text();
        return texts;
    }
    QString countLabel() const
    {
        for (QLabel* label : window->statusBar()->findChildren<QLabel*>())
            if (label->text().contains(QStringLiteral("segment")))
                return label->text();
        return {};
    }
    QString summary() const
    {
        for (QLabel* label : window->parameterPanel()->findChildren<QLabel*>())
            if (label->text().contains(QStringLiteral("K = ")))
                return label->text();
        return {};
    }
    std::string metadata(const char* key) const
    {
        QTemporaryDir dir;
        for (const auto& [name, value] : window->session()->exportRequest(dir.path()).jsonMetadata)
            if (name == key)
                return value;
        return {};
    }
    /// Moves the first cut 20 px right on the timeline with the mouse.
    void dragFirstCutOnTheTimeline()
    {
        TimelineWidget* timeline = window->timeline();
        const QPoint start(int(std::lround(timeline->frameToX(window->session()->cuts()->cuts()[0]))), timeline->height() / 2);
        QTest::mousePress(timeline, Qt::LeftButton, Qt::NoModifier, start);
        for (int dx = 2; dx <= 20; dx += 2)
            QTest::mouseMove(timeline, start + QPoint(dx, 0));
        QTest::mouseRelease(timeline, Qt::LeftButton, Qt::NoModifier, start + QPoint(20, 0));
    }
};

} // namespace

TEST_F(SegmentCountLabelTest, ADeclinedRunLeavesNoTraceInTheStatusTheSummaryOrTheExport)
{
    openDemo();
    const int keptK = window->session()->params().k;
    const std::string keptNcut = shortestText(window->session()->lastOutput()->result.ncutValue);
    ASSERT_EQ(metadata("k"), std::to_string(keptK));
    dragFirstCutOnTheTimeline();
    ASSERT_TRUE(window->session()->cuts()->isHandEdited());
    const std::vector<int> edited = window->session()->cuts()->cuts();

    dialogs.answer = false; // keep my edit
    const int declinedK = keptK - 3;
    QSignalSpy applied(window->session(), &EditorSession::segmentationApplied);
    typeInto(window->parameterPanel()->kBox(), QString::number(declinedK));
    ASSERT_TRUE(applied.wait(120000));
    ASSERT_EQ(dialogs.questions.size(), 1);
    ASSERT_EQ(window->session()->cuts()->cuts(), edited);

    const QString declined = QStringLiteral("%1 segment").arg(declinedK);
    for (const QString& text : statusTexts())
        EXPECT_FALSE(text.contains(declined)) << text.toStdString();
    EXPECT_TRUE(countLabel().startsWith(QStringLiteral("%1 segment").arg(keptK))) << countLabel().toStdString();
    EXPECT_TRUE(summary().contains(QStringLiteral("K = %1").arg(keptK))) << summary().toStdString();
    EXPECT_EQ(metadata("k"), std::to_string(keptK));
    EXPECT_EQ(metadata("ncut"), keptNcut);
    EXPECT_EQ(metadata("hand_edited"), "true");
}

TEST_F(SegmentCountLabelTest, TheSegmentCountFollowsEdits)
{
    openDemo();
    const int before = window->session()->cuts()->segmentCount();
    ASSERT_TRUE(countLabel().startsWith(QStringLiteral("%1 segment").arg(before))) << countLabel().toStdString();
    // Seek into the middle of the first segment with a click, then cut there with C.
    TimelineWidget* timeline = window->timeline();
    const int middle = (window->session()->cuts()->segmentFirst(0) + window->session()->cuts()->segmentLast(0)) / 2;
    QTest::mouseClick(timeline, Qt::LeftButton, Qt::NoModifier, QPoint(int(timeline->frameToX(middle)), timeline->height() - 12));
    QTest::keyClick(window.get(), Qt::Key_C);
    ASSERT_EQ(window->session()->cuts()->segmentCount(), before + 1);
    EXPECT_TRUE(countLabel().startsWith(QStringLiteral("%1 segment").arg(before + 1))) << countLabel().toStdString();
    QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier);
    EXPECT_TRUE(countLabel().startsWith(QStringLiteral("%1 segment").arg(before))) << countLabel().toStdString();
}

TEST_F(SegmentCountLabelTest, WithoutAClipThereIsNoSegment)
{
    EXPECT_EQ(window->segmentModel()->rowCount(), 0);
    EXPECT_FALSE(countLabel().contains(QStringLiteral("1 segment"))) << countLabel().toStdString();
    openDemo();
    EXPECT_EQ(window->segmentModel()->rowCount(), window->session()->cuts()->segmentCount());
}
