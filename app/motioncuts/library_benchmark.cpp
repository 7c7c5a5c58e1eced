// SPDX-License-Identifier: MIT
#include "app/motioncuts/library_benchmark.h"

#include "ui/library/library_document.h"
#include "ui/main_window.h"

#include <QCoreApplication>
#include <QTemporaryDir>
#include <QTextStream>

#include <algorithm>

namespace motioncuts {

LibraryBenchmark::LibraryBenchmark(MainWindow* window, const QString& folder)
    : QObject(window)
    , m_window(window)
{
    LibraryDocument* library = window->library();
    connect(library, &LibraryDocument::updateStarted, this, [this](int clips) {
        m_clips = clips;
        m_clock.start();
        m_stalls.start();
    });
    connect(library, &LibraryDocument::updateFinished, this, [this](const QString& summary) {
        m_stalls.stop();
        const double seconds = m_clock.nsecsElapsed() / 1e9;
        QTextStream(stdout) << "library: " << m_clips << " clips in " << QString::number(seconds, 'f', 2) << " s ("
                            << QString::number(m_clips / std::max(seconds, 1e-9), 'f', 2) << " clips/s); GUI thread's longest stall "
                            << QString::number(m_stalls.longestStallMs(), 'f', 1) << " ms (target < 50 ms); " << summary << '\n';
        QCoreApplication::exit(0);
    });
    connect(library, &LibraryDocument::failed, this, [](const QString& message) {
        QTextStream(stderr) << "motioncuts: " << message << '\n';
    });
    // Once the window is on screen (its first paint and GL set-up are not what is measured),
    // with a fresh library file, so every clip is segmented.
    QTimer::singleShot(1000, this, [this, library, folder] {
        if (!library->open(folder, m_scratch.filePath(QStringLiteral("benchmark.mclib"))))
            QCoreApplication::exit(1);
    });
}

} // namespace motioncuts
