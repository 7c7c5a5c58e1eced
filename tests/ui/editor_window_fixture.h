// SPDX-License-Identifier: MIT
#pragma once

// A main window on the bundled demo clip, active so that its shortcuts fire, for tests that
// drive it with real mouse and key events.

#include "tests/support/shared_data.h"
#include "tests/ui/recording_dialogs.h"
#include "ui/main_window.h"
#include "ui/session/editor_session.h"
#include "ui/workers/segmentation_output.h"

#include <QAbstractSpinBox>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

#include <memory>

namespace motioncuts::test {

class EditorWindowFixture : public ::testing::Test {
protected:
    void SetUp() override
    {
        MainWindow::Options options;
        options.restoreSettings = false;
        options.dialogs = &dialogs;
        options.recoveryFolder = recoveryFolder.path(); // crash recovery on, never in the user's folder
        window = std::make_unique<MainWindow>(options);
        window->resize(1280, 900);
        window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    }

    /// Opens data/demo.amc and waits until its cuts are on screen, then activates the window.
    void openDemo()
    {
        QSignalSpy applied(window->session(), &EditorSession::segmentationApplied);
        ASSERT_TRUE(window->session()->openClip(demoClip()));
        ASSERT_TRUE(applied.wait(120000));
        window->activateWindow();
        ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
    }

    static QString demoClip() { return QString::fromStdString((demoDataDir() / "demo.amc").string()); }

    /// Replaces a spin box's text as a user does: click into it, select all, type, then `finish`.
    static void typeInto(QAbstractSpinBox* box, const QString& text, Qt::Key finish = Qt::Key_Return)
    {
        QTest::mouseClick(box, Qt::LeftButton, Qt::NoModifier, QPoint(box->width() / 3, box->height() / 2));
        QTest::keyClick(box, Qt::Key_A, Qt::ControlModifier);
        QTest::keyClicks(box, text);
        if (finish != Qt::Key_unknown)
            QTest::keyClick(box, finish);
    }

    /// Clicks at `pos` in `widget` on whatever child is there, as the window system would.
    static void clickAt(QWidget* widget, QPoint pos)
    {
        QWidget* target = widget->childAt(pos);
        if (!target)
            target = widget;
        QTest::mouseClick(target, Qt::LeftButton, Qt::NoModifier, target->mapFrom(widget, pos));
    }

    /// Waits for the next segmentation result to be applied (or declined).
    bool waitForRun()
    {
        QSignalSpy applied(window->session(), &EditorSession::segmentationApplied);
        return applied.wait(120000);
    }

    RecordingDialogs dialogs;
    QTemporaryDir recoveryFolder;
    std::unique_ptr<MainWindow> window;
};

} // namespace motioncuts::test
