// SPDX-License-Identifier: MIT
#include "app/motioncuts/gui_stall_meter.h"

#include <algorithm>

namespace motioncuts {

namespace {
constexpr int TickMs = 5;
}

GuiStallMeter::GuiStallMeter(QObject* parent) : QObject(parent)
{
    m_ticker.setInterval(TickMs);
    m_ticker.setTimerType(Qt::PreciseTimer);
    connect(&m_ticker, &QTimer::timeout, this, &GuiStallMeter::tick);
}

void GuiStallMeter::start()
{
    m_clock.start();
    m_lastTickNs = 0;
    m_longestStallNs = 0;
    m_ticker.start();
}

void GuiStallMeter::stop()
{
    m_ticker.stop();
}

void GuiStallMeter::tick()
{
    const qint64 now = m_clock.nsecsElapsed();
    if (m_lastTickNs > 0)
        m_longestStallNs = std::max(m_longestStallNs, now - m_lastTickNs - qint64(TickMs) * 1000000);
    m_lastTickNs = now;
}

} // namespace motioncuts
