// SPDX-License-Identifier: MIT
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTemporaryDir>
#include <QTimer>

namespace motioncuts {

class MainWindow;

/// `motioncuts --benchmark-library DIR`: once the window is shown, opens DIR as a library with no library file (every
/// clip is segmented in the background), and measures what the user feels meanwhile: the
/// GUI thread's longest stall (gaps between 5 ms timer ticks, minus the tick), and the
/// clips per second of the whole update. Prints both and quits.
class LibraryBenchmark : public QObject {
    Q_OBJECT
public:
    LibraryBenchmark(MainWindow* window, const QString& folder);

private:
    void tick();

    MainWindow* m_window;
    QTimer m_ticker;
    QElapsedTimer m_clock;
    qint64 m_lastTickNs = 0;
    qint64 m_longestStallNs = 0;
    int m_clips = 0;
    QTemporaryDir m_scratch;
};

} // namespace motioncuts
