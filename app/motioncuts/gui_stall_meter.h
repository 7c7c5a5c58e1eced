// SPDX-License-Identifier: MIT
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace motioncuts {

/// What a user feels while work runs: the GUI thread's longest stall, measured as the
/// largest gap between the ticks of a 5 ms timer, minus the tick.
class GuiStallMeter : public QObject {
    Q_OBJECT
public:
    explicit GuiStallMeter(QObject* parent = nullptr);

    void start();
    void stop();
    double longestStallMs() const { return double(m_longestStallNs) / 1e6; }

private:
    void tick();

    QTimer m_ticker;
    QElapsedTimer m_clock;
    qint64 m_lastTickNs = 0;
    qint64 m_longestStallNs = 0;
};

} // namespace motioncuts
