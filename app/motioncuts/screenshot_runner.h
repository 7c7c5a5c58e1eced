// SPDX-License-Identifier: MIT
#pragma once

#include <QObject>
#include <QString>

namespace motioncuts {

class MainWindow;

/// `motioncuts --screenshot FILE`: waits until the clip, read in the background, is open and its
/// first segmentation is on screen (a failed open is captured as it is shown), or with
/// `--library DIR` alone until the library's background segmentation has finished, then
/// renders the whole window into FILE and quits the application (exit code 0, or 1 when the
/// segmentation failed, the image could not be written, or nothing arrived in time).
class ScreenshotRunner : public QObject {
    Q_OBJECT
public:
    enum class Wait { Segmentation, Library };
    /// `window` is not owned. Call before the window starts its segmentation.
    ScreenshotRunner(MainWindow* window, QString outputPath, Wait wait = Wait::Segmentation, int timeoutMs = 600000);

    /// Captures now (used when no clip could be opened, to still show the window).
    void captureAndQuit();

private:
    MainWindow* m_window;
    QString m_outputPath;
    bool m_done = false;
};

} // namespace motioncuts
