// SPDX-License-Identifier: MIT
#include "app/motioncuts/screenshot_runner.h"

#include "ui/main_window.h"
#include "ui/library/library_document.h"
#include "ui/session/editor_session.h"
#include "ui/views/skeleton_view.h"

#include <QCoreApplication>
#include <QDir>
#include <QPixmap>
#include <QTextStream>
#include <QTimer>

namespace motioncuts {

ScreenshotRunner::ScreenshotRunner(MainWindow* window, QString outputPath, Wait wait, int timeoutMs)
    : QObject(window)
    , m_window(window)
    , m_outputPath(std::move(outputPath))
{
    if (wait == Wait::Library)
        connect(window->library(), &LibraryDocument::updateFinished, this, [this] {
            QTimer::singleShot(600, this, &ScreenshotRunner::captureAndQuit);
        });
    else
        connect(window->session(), &EditorSession::segmentationApplied, this, [this] {
            // Give the GL view and the heatmap a few frames to paint the new state.
            QTimer::singleShot(600, this, &ScreenshotRunner::captureAndQuit);
        });
    connect(window->session(), &EditorSession::segmentationFailed, this, [this](quint64, const QString& message) {
        QTextStream(stderr) << "motioncuts: segmentation failed: " << message << '\n';
        QTimer::singleShot(300, this, &ScreenshotRunner::captureAndQuit);
    });
    connect(window->session(), &EditorSession::clipOpenFailed, this, [this](const QString&, const QString& message) {
        QTextStream(stderr) << "motioncuts: cannot open the clip: " << message << '\n';
        QTimer::singleShot(300, this, &ScreenshotRunner::captureAndQuit);
    });
    QTimer::singleShot(timeoutMs, this, [this] {
        QTextStream(stderr) << "motioncuts: no segmentation result in time; capturing anyway\n";
        captureAndQuit();
    });
}

void ScreenshotRunner::captureAndQuit()
{
    if (m_done)
        return;
    m_done = true;
    m_window->skeletonView()->finishRendering(); // drawn on its own thread
    m_window->repaint();
    const QPixmap pixmap = m_window->grab();
    const bool saved = pixmap.save(m_outputPath);
    if (saved)
        QTextStream(stdout) << "motioncuts: wrote " << QDir::toNativeSeparators(m_outputPath) << " (" << pixmap.width() << "x"
                            << pixmap.height() << ")\n";
    else
        QTextStream(stderr) << "motioncuts: cannot write " << QDir::toNativeSeparators(m_outputPath) << '\n';
    QCoreApplication::exit(saved ? 0 : 1);
}

} // namespace motioncuts
