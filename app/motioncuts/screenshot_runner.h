// SPDX-License-Identifier: MIT
#pragma once

#include <QObject>
#include <QString>

namespace motioncuts {

class MainWindow;

/// `motioncuts --screenshot FILE`: waits until the clip, read in the background, is open and its
/// first segmentation is on screen (a failed open is captured as it is shown),
/// renders the whole window into FILE and quits the application (exit code 0, or 1 when the
/// segmentation failed, the image could not be written, or nothing arrived in time).
class ScreenshotRunner : public QObject {
    Q_OBJECT
public:
    /// `window` is not owned. Call before the window starts its segmentation.
    ScreenshotRunner(MainWindow* window, QString outputPath, int timeoutMs = 180000);

    /// Captures now (used when no clip could be opened, to still show the window).
    void captureAndQuit();

private:
    MainWindow* m_window;
    QString m_outputPath;
    bool m_done = false;
};

} // namespace motioncuts
