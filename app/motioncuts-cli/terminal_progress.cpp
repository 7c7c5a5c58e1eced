// SPDX-License-Identifier: MIT
#include "terminal_progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

#include <unistd.h>

namespace motioncuts::cli {

TerminalProgress::TerminalProgress(std::string label, std::ostream& terminal, bool enabled)
    : m_label(std::move(label))
    , m_terminal(terminal)
    , m_enabled(enabled)
    , m_started(std::chrono::steady_clock::now())
{
}

TerminalProgress::~TerminalProgress() { finish(); }

bool TerminalProgress::stderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

bool TerminalProgress::update(double fraction)
{
    if (!m_enabled)
        return true;
    m_fraction = std::clamp(std::isfinite(fraction) ? fraction : 0.0, 0.0, 1.0);
    const auto now = std::chrono::steady_clock::now();
    // Redrawing on every callback would flood a slow terminal; a percent step or a second is enough.
    if (int(m_fraction * 100.0) != m_shownPercent || now - m_lastDraw >= std::chrono::seconds(1))
        draw();
    return true;
}

void TerminalProgress::message(const std::string& line, std::ostream& stream)
{
    const bool redraw = m_drawn;
    clear();
    stream << line << '\n' << std::flush;
    if (redraw)
        draw();
}

void TerminalProgress::finish() { clear(); }

void TerminalProgress::draw()
{
    if (!m_enabled)
        return;
    m_lastDraw = std::chrono::steady_clock::now();
    m_shownPercent = int(m_fraction * 100.0);
    const double elapsed = std::chrono::duration<double>(m_lastDraw - m_started).count();
    char eta[32] = "--:--";
    // Too early an estimate jumps about; wait for 1% and half a second of history.
    if (m_fraction >= 0.01 && elapsed >= 0.5) {
        const long remaining = std::lround(elapsed * (1.0 - m_fraction) / m_fraction);
        std::snprintf(eta, sizeof eta, "%ld:%02ld", remaining / 60, remaining % 60);
    }
    char line[160];
    std::snprintf(line, sizeof line, "\r%s %3d%%  ETA %s\033[K", m_label.c_str(), m_shownPercent, eta);
    m_terminal << line << std::flush;
    m_drawn = true;
}

void TerminalProgress::clear()
{
    if (!m_drawn)
        return;
    m_terminal << "\r\033[K" << std::flush;
    m_drawn = false;
}

} // namespace motioncuts::cli
