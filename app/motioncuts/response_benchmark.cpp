// SPDX-License-Identifier: MIT
#include "app/motioncuts/response_benchmark.h"

#include "ui/main_window.h"
#include "ui/session/editor_session.h"
#include "ui/panels/parameter_panel.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QTextStream>
#include <QTimer>

#include <algorithm>

namespace motioncuts {

namespace {
qint64 nowNs()
{
    static QElapsedTimer clock = [] { QElapsedTimer t; t.start(); return t; }();
    return clock.nsecsElapsed();
}
} // namespace

ResponseBenchmark::ResponseBenchmark(MainWindow* window, int repeats)
    : QObject(window)
    , m_window(window)
    , m_repeats(std::max(1, repeats))
{
    connect(window->session(), &EditorSession::segmentationApplied, this, [this] {
        // "On screen": force every view to paint the new state before stopping the clock.
        m_window->repaint();
        const double ms = double(nowNs() - m_startNs) / 1e6;
        QTextStream out(stdout);
        if (m_sample < 0) {
            m_openStalls.stop();
            out << "first run (features + graph, cold): " << QString::number(ms, 'f', 1)
                << " ms; GUI thread's longest stall while opening " << QString::number(m_openStalls.longestStallMs(), 'f', 1)
                << " ms (target < 50 ms)\n";
            m_stalls.start(); // the window's first paint and GL set-up are not what is measured
        } else {
            m_millis.push_back(ms);
            out << "sigma change " << m_sample + 1 << ": " << QString::number(ms, 'f', 1) << " ms\n";
        }
        out.flush();
        ++m_sample;
        QTimer::singleShot(50, this, &ResponseBenchmark::next);
    });
    connect(window->session(), &EditorSession::segmentationFailed, this, [](quint64, const QString& message) {
        QTextStream(stderr) << "segmentation failed: " << message << '\n';
        QCoreApplication::exit(1);
    });
    connect(window->session(), &EditorSession::clipOpenFailed, this, [](const QString&, const QString& message) {
        QTextStream(stderr) << "cannot open the clip: " << message << '\n';
        QCoreApplication::exit(1);
    });
    m_startNs = nowNs();
    m_openStalls.start();
}

void ResponseBenchmark::next()
{
    if (m_sample >= m_repeats) {
        std::vector<double> sorted = m_millis;
        std::sort(sorted.begin(), sorted.end());
        const double median = sorted[sorted.size() / 2];
        QTextStream(stdout) << "sigma change -> cuts on screen: median " << QString::number(median, 'f', 1) << " ms, min "
                            << QString::number(sorted.front(), 'f', 1) << " ms, max " << QString::number(sorted.back(), 'f', 1)
                            << " ms over " << sorted.size() << " changes (target < 250 ms); GUI thread's longest stall "
                            << QString::number(m_stalls.longestStallMs(), 'f', 1) << " ms (target < 50 ms)\n";
        QCoreApplication::exit(0);
        return;
    }
    // A new sigma every time (never one the engine has cached a graph for), as a user
    // stepping through values would: 11, 22, 33 ... frames above the start value.
    QDoubleSpinBox* sigma = m_window->parameterPanel()->sigmaFramesBox();
    if (m_sample == 0)
        m_baseSigma = m_window->session()->params().sigmaFrames;
    m_startNs = nowNs();
    sigma->setValue(m_baseSigma + 11.0 * (m_sample + 1));
}

} // namespace motioncuts
