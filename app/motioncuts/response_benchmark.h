// SPDX-License-Identifier: MIT
#pragma once

#include "app/motioncuts/gui_stall_meter.h"

#include <QObject>
#include <QString>

#include <vector>

namespace motioncuts {

class MainWindow;

/// `motioncuts --benchmark-response CLIP [--repeat N]`: measures the time from a sigma
/// change in the parameter panel to the new cuts painted in every view (the editor's hot
/// path; target < 250 ms on 86_01.amc), prints each sample and the median, and the GUI
/// thread's longest stall over the changes (target < 50 ms), then quits. The first run's line
/// also gives the longest stall while the clip opens, until its first cuts are on screen.
class ResponseBenchmark : public QObject {
    Q_OBJECT
public:
    ResponseBenchmark(MainWindow* window, int repeats);

private:
    void next();

    MainWindow* m_window;
    int m_repeats;
    int m_sample = -1; ///< -1: waiting for the first (cold) run
    qint64 m_startNs = 0;
    double m_baseSigma = 150.0;
    std::vector<double> m_millis;
    GuiStallMeter m_openStalls; ///< from the window's event loop start to the first cuts on screen
    GuiStallMeter m_stalls;     ///< over the sigma changes
};

} // namespace motioncuts
