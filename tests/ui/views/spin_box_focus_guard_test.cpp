// SPDX-License-Identifier: MIT
// After typing a value into a spin box, Enter, Escape or a click elsewhere gives the keyboard
// back: Space plays, the arrows step through frames.
#include "tests/ui/editor_window_fixture.h"
#include "ui/panels/parameter_panel.h"
#include "ui/views/playback_controller.h"
#include "ui/views/skeleton_view.h"

#include <QDoubleSpinBox>
#include <QSpinBox>

using namespace motioncuts;
using motioncuts::test::EditorWindowFixture;

namespace {

class SpinBoxFocusGuardTest : public EditorWindowFixture {
protected:
    /// Space starts playback and Right steps one frame (after a pause).
    void expectTransportKeysWork()
    {
        PlaybackController* playback = window->playback();
        QTest::keyClick(QApplication::focusWidget() ? QApplication::focusWidget() : window.get(), Qt::Key_Space);
        EXPECT_TRUE(playback->isPlaying()) << "Space did not play; focus on "
                                           << (QApplication::focusWidget() ? QApplication::focusWidget()->metaObject()->className() : "none");
        playback->pause();
        const int frame = playback->frame();
        QTest::keyClick(QApplication::focusWidget() ? QApplication::focusWidget() : window.get(), Qt::Key_Right);
        EXPECT_EQ(playback->frame(), frame + 1) << "Right did not step";
    }
};

} // namespace

TEST_F(SpinBoxFocusGuardTest, EnterCommitsTheValueAndGivesTheKeysBack)
{
    openDemo();
    QSpinBox* k = window->parameterPanel()->kBox();
    QSignalSpy applied(window->session(), &EditorSession::segmentationApplied);
    typeInto(k, QString::number(k->value() - 1), Qt::Key_Return);
    EXPECT_EQ(window->session()->params().k, k->value());
    EXPECT_FALSE(k->hasFocus());
    expectTransportKeysWork();
    ASSERT_TRUE(applied.wait(120000));
}

TEST_F(SpinBoxFocusGuardTest, EscapeDropsWhatWasTypedAndGivesTheKeysBack)
{
    openDemo();
    QDoubleSpinBox* sigma = window->parameterPanel()->sigmaFramesBox();
    const double before = sigma->value();
    typeInto(sigma, QStringLiteral("99"), Qt::Key_Escape);
    EXPECT_EQ(sigma->value(), before);
    EXPECT_EQ(window->session()->params().sigmaFrames, before);
    EXPECT_EQ(sigma->text().toStdString(), (sigma->textFromValue(before) + sigma->suffix()).toStdString());
    EXPECT_FALSE(sigma->hasFocus());
    expectTransportKeysWork();
}

TEST_F(SpinBoxFocusGuardTest, AClickOnTheSkeletonViewGivesTheKeysBack)
{
    openDemo();
    QSpinBox* k = window->parameterPanel()->kBox();
    typeInto(k, QString::number(k->value() + 1), Qt::Key_unknown);
    ASSERT_TRUE(k->hasFocus());
    QWidget* view = window->skeletonView();
    clickAt(view, view->rect().center());
    EXPECT_FALSE(k->hasFocus());
    expectTransportKeysWork();
}

TEST_F(SpinBoxFocusGuardTest, AClickOnThePanelBackgroundGivesTheKeysBack)
{
    openDemo();
    QSpinBox* k = window->parameterPanel()->kBox();
    typeInto(k, QString::number(k->value() + 1), Qt::Key_unknown);
    ASSERT_TRUE(k->hasFocus());
    ParameterPanel* panel = window->parameterPanel();
    clickAt(panel, QPoint(panel->width() - 4, panel->height() - 4));
    EXPECT_FALSE(k->hasFocus());
    expectTransportKeysWork();
}
