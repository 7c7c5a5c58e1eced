// SPDX-License-Identifier: MIT
// MSG heatmap and similarity plot speed at the size of a long clip (N = 5,000 working frames,
// band 1,400) and of an hour of capture (432,000 frames at 120 fps: N = 108,000 at 30 fps).
//   heatmap_benchmark            (sets QT_QPA_PLATFORM=offscreen itself)
// BM_HeatmapImageBuild: downsample + colour (once per graph or scale change).
// BM_MsgHeatmapPaint: one full repaint of the widget into a QImage (cached image + overlays).
// BM_SimilarityPlotPaint: one repaint of the curve during playback, zoomed in by wheel steps.
#include "core/graph/banded_matrix.h"
#include "ui/views/heatmap_image.h"
#include "ui/views/msg_heatmap.h"
#include "ui/views/similarity_plot.h"

#include <QApplication>
#include <QEventLoop>
#include <QImage>
#include <QWheelEvent>

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

using namespace motioncuts;

namespace {
std::shared_ptr<BandedMatrix> makeGraph(int n, int band)
{
    auto w = std::make_shared<BandedMatrix>(n, band);
    for (int i = 0; i < n; ++i) {
        float* row = w->upperRow(i);
        for (int o = 0; o <= band && i + o < n; ++o)
            row[o] = float(std::exp(-o / 450.0) * (((i / 700) == ((i + o) / 700)) ? 1.0 : 0.2));
    }
    return w;
}

// Twelve equal segments over `frames` (source frame numbers), ground truth on the cuts.
SegmentOverlay twelveSegments(const std::vector<int>& frames)
{
    const int n = int(frames.size());
    SegmentOverlay overlay;
    overlay.firstFrame = frames.front();
    overlay.lastFrame = frames.back();
    for (int k = 1; k < 12; ++k) overlay.cuts.push_back(frames[std::size_t(k * n / 12)]);
    overlay.groundTruthCuts = overlay.cuts;
    return overlay;
}

void BM_HeatmapImageBuild(benchmark::State& state)
{
    const auto w = makeGraph(5000, 1400);
    HeatmapImage::Options options;
    options.scale = state.range(0) ? ColourMap::Scale::Log : ColourMap::Scale::Linear;
    for (auto _ : state) {
        HeatmapImage h = HeatmapImage::build(*w, options);
        benchmark::DoNotOptimize(h.image().constBits());
    }
    state.SetLabel(state.range(0) ? "log" : "linear");
}
BENCHMARK(BM_HeatmapImageBuild)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_MsgHeatmapPaint(benchmark::State& state)
{
    const int n = int(state.range(1));
    auto w = makeGraph(n, n > 5000 ? 600 : 1400);
    std::vector<int> frames(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) frames[std::size_t(k)] = 1 + 4 * k;
    MsgHeatmap view;
    view.resize(int(state.range(0)), int(state.range(0)) - 40);
    QEventLoop built; // a large graph's image is built on the pool
    QObject::connect(&view, &MsgHeatmap::heatmapReady, &built, &QEventLoop::quit);
    view.setGraph(w, frames);
    if (std::size_t(n) * std::size_t(w->bandwidth() + 1) > MsgHeatmap::kSynchronousEntries)
        built.exec();
    view.setOverlay(twelveSegments(frames));
    QImage target(view.size(), QImage::Format_ARGB32_Premultiplied);
    view.render(&target); // first paint scales the cached image to the widget size
    int frame = 1;
    for (auto _ : state) {
        view.setPlayhead(frame += 4); // a moving playhead, as during playback
        view.render(&target);
        benchmark::DoNotOptimize(target.constBits());
    }
}
BENCHMARK(BM_MsgHeatmapPaint)->Args({800, 5000})->Args({1400, 5000})->Args({1400, 108000})->Unit(benchmark::kMillisecond);

void BM_SimilarityPlotPaint(benchmark::State& state)
{
    const int n = int(state.range(0));
    const int zoomSteps = int(state.range(1));
    std::vector<float> values(static_cast<std::size_t>(n));
    std::vector<int> frames(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
        values[std::size_t(k)] = float(0.6 + 0.3 * std::sin(k / 37.0) * std::cos(k / 1100.0));
        frames[std::size_t(k)] = 1 + 4 * k;
    }
    SimilarityPlot plot;
    plot.resize(1400, 240);
    plot.setCurve(values, frames);
    plot.setOverlay(twelveSegments(frames));
    const QPointF centre(plot.width() / 2.0, plot.height() / 2.0);
    for (int z = 0; z < zoomSteps; ++z) { // the wheel, as a user zooms in
        QWheelEvent wheel(centre, plot.mapToGlobal(centre), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                          Qt::NoScrollPhase, false);
        QApplication::sendEvent(&plot, &wheel);
    }
    QImage target(plot.size(), QImage::Format_ARGB32_Premultiplied);
    int frame = frames[std::size_t(n / 2)];
    for (auto _ : state) {
        plot.setPlayhead(frame += 4);
        plot.render(&target);
        benchmark::DoNotOptimize(target.constBits());
    }
    state.counters["visible_frames"] = plot.viewEnd() - plot.viewStart();
}
BENCHMARK(BM_SimilarityPlotPaint)->Args({5000, 0})->Args({108000, 0})->Args({108000, 10})->Args({108000, 40})
    ->Unit(benchmark::kMillisecond);
} // namespace

int main(int argc, char** argv)
{
    if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
