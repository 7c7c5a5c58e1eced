// SPDX-License-Identifier: MIT
// The parameter panel driven with the keyboard and mouse: undoing an automatic run brings back
// the parameters shown with its cuts, automatic sigma/K show the values chosen, and a new
// working rate keeps sigma's seconds.
#include "tests/ui/editor_window_fixture.h"
#include "ui/session/cut_document.h"
#include "ui/panels/parameter_panel.h"
#include "ui/views/timeline_widget.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSpinBox>
#include <QUndoStack>

using namespace motioncuts;
using motioncuts::test::EditorWindowFixture;

namespace {

class ParameterPanelTest : public EditorWindowFixture {
protected:
    /// The panel's spin box with this suffix and number of decimals.
    QDoubleSpinBox* box(const char* suffix, int decimals) const
    {
        for (QDoubleSpinBox* b : window->parameterPanel()->findChildren<QDoubleSpinBox*>())
            if (b->suffix() == QLatin1String(suffix) && b->decimals() == decimals)
                return b;
        return nullptr;
    }
    QDoubleSpinBox* sigmaSecondsBox() const { return box(" s", 2); }
    QCheckBox* checkBox(const QString& text) const
    {
        for (QCheckBox* b : window->parameterPanel()->findChildren<QCheckBox*>())
            if (b->text() == text)
                return b;
        return nullptr;
    }
    /// The panel's run summary ("σ = … · Ncut = … · K = … · … ms").
    QString summary() const
    {
        for (QLabel* label : window->parameterPanel()->findChildren<QLabel*>())
            if (label->text().contains(QStringLiteral("K = ")))
                return label->text();
        return {};
    }
    /// Clicks the timeline (seeks, and takes the keyboard focus as any click outside does).
    void clickTimeline()
    {
        TimelineWidget* timeline = window->timeline();
        QTest::mouseClick(timeline, Qt::LeftButton, Qt::NoModifier, QPoint(timeline->width() / 5, timeline->height() - 12));
    }
};

} // namespace

TEST_F(ParameterPanelTest, UndoingARunBringsBackTheParametersShownWithItsCuts)
{
    openDemo();
    QSpinBox* k = window->parameterPanel()->kBox();
    const int oldK = k->value();
    const std::vector<int> oldCuts = window->session()->cuts()->cuts();
    const QString oldSummary = summary();
    ASSERT_TRUE(oldSummary.contains(QStringLiteral("K = %1").arg(oldK))) << oldSummary.toStdString();

    const int newK = oldK - 2;
    QSignalSpy applied(window->session(), &EditorSession::segmentationApplied);
    typeInto(k, QString::number(newK));
    ASSERT_TRUE(applied.wait(120000));
    ASSERT_EQ(int(window->session()->cuts()->cuts().size()), newK - 1);
    ASSERT_TRUE(summary().contains(QStringLiteral("K = %1").arg(newK)));

    clickTimeline();
    QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier);
    EXPECT_EQ(window->session()->cuts()->cuts(), oldCuts);
    EXPECT_EQ(k->value(), oldK);
    EXPECT_EQ(window->session()->params().k, oldK);
    EXPECT_EQ(summary().toStdString(), oldSummary.toStdString());
    EXPECT_EQ(window->session()->lastOutput()->result.params.k, oldK);

    QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    EXPECT_EQ(k->value(), newK);
    EXPECT_TRUE(summary().contains(QStringLiteral("K = %1").arg(newK)));
    QTest::qWait(300);
    EXPECT_EQ(applied.size(), 1) << "undo or redo started a run";
}

TEST_F(ParameterPanelTest, AutomaticSigmaAndKShowTheValuesChosen)
{
    openDemo();
    QCheckBox* autoSigma = checkBox(ParameterPanel::tr("Choose sigma automatically"));
    QCheckBox* autoK = checkBox(ParameterPanel::tr("Choose K automatically"));
    ASSERT_TRUE(autoSigma && autoK);
    QSignalSpy applied(window->session(), &EditorSession::segmentationApplied);
    QTest::mouseClick(autoSigma, Qt::LeftButton, Qt::NoModifier, QPoint(8, autoSigma->height() / 2));
    QTest::mouseClick(autoK, Qt::LeftButton, Qt::NoModifier, QPoint(8, autoK->height() / 2));
    ASSERT_TRUE(autoSigma->isChecked() && autoK->isChecked());
    while (!window->session()->lastOutput() || !window->session()->lastOutput()->result.params.autoK || !window->session()->lastOutput()->result.params.autoSigma)
        ASSERT_TRUE(applied.wait(120000));
    const SegmentationParams chosen = window->session()->lastOutput()->result.params;
    QDoubleSpinBox* sigmaFrames = window->parameterPanel()->sigmaFramesBox();
    EXPECT_FALSE(sigmaFrames->isEnabled());
    EXPECT_EQ(sigmaFrames->value(), std::round(chosen.sigmaFrames));
    EXPECT_NEAR(sigmaSecondsBox()->value(), chosen.sigmaSeconds(), 0.006);
    EXPECT_FALSE(window->parameterPanel()->kBox()->isEnabled());
    EXPECT_EQ(window->parameterPanel()->kBox()->value(), chosen.k);
    EXPECT_EQ(int(window->session()->cuts()->cuts().size()), chosen.k - 1);
}

TEST_F(ParameterPanelTest, ANewWorkingRateKeepsSigmaInSeconds)
{
    openDemo();
    QDoubleSpinBox* rate = box(" fps", 0);
    QDoubleSpinBox* seconds = sigmaSecondsBox();
    ASSERT_TRUE(rate && seconds);
    const double before = window->session()->params().sigmaSeconds();
    ASSERT_NEAR(seconds->value(), before, 1e-9);
    const double newRate = rate->value() * 4.0;
    typeInto(rate, QString::number(newRate));
    EXPECT_EQ(window->session()->params().workingFps, newRate);
    EXPECT_NEAR(window->session()->params().sigmaSeconds(), before, 0.5 / newRate);
    EXPECT_NEAR(seconds->value(), before, 0.006);
    EXPECT_EQ(window->parameterPanel()->sigmaFramesBox()->value(), std::round(before * newRate));
}
