// SPDX-License-Identifier: MIT
// MSG heatmap speed at the size of a long clip: N = 5,000 working frames, band 1,400.
//   heatmap_benchmark            (sets QT_QPA_PLATFORM=offscreen itself)
// BM_HeatmapImageBuild: downsample + colour (once per graph or scale change).
// BM_MsgHeatmapPaint: one full repaint of the widget into a QImage (cached image + overlays).
#include "core/graph/banded_matrix.h"
#include "ui/views/heatmap_image.h"
#include "ui/views/msg_heatmap.h"

#include <QApplication>
#include <QImage>

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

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
    const int n = 5000;
    auto w = makeGraph(n, 1400);
    std::vector<int> frames(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) frames[std::size_t(k)] = 1 + 4 * k;
    MsgHeatmap view;
    view.resize(int(state.range(0)), int(state.range(0)) - 40);
    view.setGraph(w, frames);
    SegmentOverlay overlay;
    overlay.firstFrame = 1;
    overlay.lastFrame = frames.back();
    for (int k = 1; k < 12; ++k) overlay.cuts.push_back(1 + 4 * (k * n / 12));
    overlay.groundTruthCuts = overlay.cuts;
    view.setOverlay(overlay);
    QImage target(view.size(), QImage::Format_ARGB32_Premultiplied);
    view.render(&target); // first paint scales the cached image to the widget size
    int frame = 1;
    for (auto _ : state) {
        view.setPlayhead(frame += 4); // a moving playhead, as during playback
        view.render(&target);
        benchmark::DoNotOptimize(target.constBits());
    }
}
BENCHMARK(BM_MsgHeatmapPaint)->Arg(800)->Arg(1400)->Unit(benchmark::kMillisecond);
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
