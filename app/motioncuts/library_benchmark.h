// SPDX-License-Identifier: MIT
#pragma once

#include "app/motioncuts/gui_stall_meter.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTemporaryDir>

namespace motioncuts {

class MainWindow;

/// `motioncuts --benchmark-library DIR`: once the window is shown, opens DIR as a library with no library file (every
/// clip is segmented in the background), and measures what the user feels meanwhile: the
/// GUI thread's longest stall (GuiStallMeter), and the
/// clips per second of the whole update. Prints both and quits.
class LibraryBenchmark : public QObject {
    Q_OBJECT
public:
    LibraryBenchmark(MainWindow* window, const QString& folder);

private:
    MainWindow* m_window;
    QElapsedTimer m_clock;
    GuiStallMeter m_stalls;
    int m_clips = 0;
    QTemporaryDir m_scratch;
};

} // namespace motioncuts
