// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>
#include <iosfwd>
#include <string>

namespace motioncuts::cli {

/// One updating line "LABEL  42%  ETA 0:13" for long commands, redrawn in place with '\r'.
/// Disabled (writes nothing at all) unless asked for, which commands do only when stderr is
/// a terminal: logs and pipes stay clean. Not thread-safe; callers serialise.
class TerminalProgress {
public:
    TerminalProgress(std::string label, std::ostream& terminal, bool enabled);
    ~TerminalProgress(); ///< finish()

    TerminalProgress(const TerminalProgress&) = delete;
    TerminalProgress& operator=(const TerminalProgress&) = delete;

    /// True when standard error is a terminal (isatty).
    static bool stderrIsTerminal();

    bool enabled() const { return m_enabled; }

    /// `fraction` of the work done, in [0, 1]. Redraws when the percentage changes or a
    /// second has passed (the ETA moves). Returns true, so it can serve as a ProgressCallback.
    bool update(double fraction);

    /// Writes `line` and a newline to `stream` without tearing the progress line: it is
    /// cleared first and redrawn after.
    void message(const std::string& line, std::ostream& stream);

    /// Clears the progress line; later updates draw it again.
    void finish();

private:
    void draw();
    void clear();

    std::string m_label;
    std::ostream& m_terminal;
    bool m_enabled;
    bool m_drawn = false;
    double m_fraction = 0.0;
    int m_shownPercent = -1;
    std::chrono::steady_clock::time_point m_started;
    std::chrono::steady_clock::time_point m_lastDraw;
};

} // namespace motioncuts::cli
