// SPDX-License-Identifier: MIT
// Renders each view widget to a PNG for eyeballing (not a test):
//   motioncuts_view_snapshots [outdir]      default /tmp/motioncuts-views
// Synthetic data always; with the shared CMU data also 86_01 (skeleton via FK, and an MSG
// computed here from root-to-joint distances as in the paper). Run under xvfb-run for the
// 3D view; without GL it renders the "OpenGL 3.3 is not available" message instead.
#include "core/graph/banded_matrix.h"
#include "core/io/clip_loader.h"
#include "core/skeleton/forward_kinematics.h"
#include "synthetic_clip.h"
#include "ui/views/msg_heatmap.h"
#include "ui/views/similarity_plot.h"
#include "ui/views/skeleton_view.h"

#include <QApplication>
#include <QDir>
#include <QTest>

#include <cmath>
#include <filesystem>
#include <iostream>

using namespace motioncuts;

namespace {
struct Data {
    std::shared_ptr<BandedMatrix> w;
    std::vector<int> frames;
    std::vector<float> neighbour;
    SegmentOverlay overlay;
};

/// Paper-style MSG over working frames: W = exp(-|Fi - Fj|^2 / s^2) * exp(-|i - j| / sigma).
Data graphFromFeatures(const std::vector<std::vector<double>>& features, std::vector<int> frames, double sigma)
{
    Data d;
    const int n = int(features.size());
    const int band = std::min(n - 1, int(3 * sigma));
    d.w = std::make_shared<BandedMatrix>(n, band);
    std::vector<double> dist2;
    double mean = 0;
    int count = 0;
    for (int i = 0; i + 1 < n; ++i) {
        double s = 0;
        for (std::size_t k = 0; k < features[std::size_t(i)].size(); ++k)
            s += std::pow(features[std::size_t(i)][k] - features[std::size_t(i + 1)][k], 2);
        mean += s;
        ++count;
    }
    const double scale = std::max(1e-9, 20.0 * mean / std::max(1, count)); // a few neighbour gaps
    for (int i = 0; i < n; ++i)
        for (int o = 0; o <= band && i + o < n; ++o) {
            double s = 0;
            for (std::size_t k = 0; k < features[std::size_t(i)].size(); ++k)
                s += std::pow(features[std::size_t(i)][k] - features[std::size_t(i + o)][k], 2);
            d.w->upperRow(i)[o] = float(std::exp(-s / scale) * std::exp(-o / sigma));
        }
    for (int i = 0; i + 1 < n; ++i) d.neighbour.push_back((*d.w)(i, i + 1));
    d.neighbour.push_back(d.neighbour.empty() ? 1.0f : d.neighbour.back());
    d.frames = std::move(frames);
    return d;
}

void save(QWidget& w, const QString& path)
{
    QImage image(w.size(), QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    w.render(&image);
    image.save(path);
    std::cout << "wrote " << path.toStdString() << "\n";
}

void renderSet(const QString& dir, const QString& name, const Data& d, std::shared_ptr<const Clip> clip, int frame)
{
    SimilarityPlot plot;
    plot.resize(1000, 240);
    plot.setCurve(d.neighbour, d.frames);
    plot.setOverlay(d.overlay);
    plot.setPlayhead(frame);
    save(plot, dir + "/" + name + "_similarity_plot.png");

    MsgHeatmap heat;
    heat.resize(640, 580);
    heat.setGraph(d.w, d.frames);
    heat.setOverlay(d.overlay);
    heat.setPlayhead(frame);
    save(heat, dir + "/" + name + "_msg_heatmap.png");
    heat.setLogScale(true);
    save(heat, dir + "/" + name + "_msg_heatmap_log.png");

    SkeletonView view;
    view.resize(560, 480);
    view.show();
    (void)QTest::qWaitForWindowExposed(&view);
    view.setClip(clip);
    view.setOverlay(d.overlay);
    view.setFrame(frame);
    if (view.openGlAvailable()) {
        view.grabFramebuffer().save(dir + "/" + name + "_skeleton_view.png");
        std::cout << "wrote " << (dir + "/" + name + "_skeleton_view.png").toStdString() << "\n";
    } else {
        save(view, dir + "/" + name + "_skeleton_view_nogl.png");
    }
}
} // namespace

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    const QString dir = argc > 1 ? QString::fromLocal8Bit(argv[1]) : QStringLiteral("/tmp/motioncuts-views");
    QDir().mkpath(dir);

    {
        // Synthetic: 3 behaviours (features jump between them), 1200 frames at 30 fps.
        const int n = 1200;
        std::vector<std::vector<double>> features;
        std::vector<int> frames;
        for (int i = 0; i < n; ++i) {
            const int b = i < 380 ? 0 : (i < 820 ? 1 : 2);
            features.push_back({b * 1.0 + 0.2 * std::sin(i * 0.3), b * 0.5 + 0.2 * std::cos(i * 0.21)});
            frames.push_back(1 + 4 * i);
        }
        Data d = graphFromFeatures(features, frames, 150.0);
        d.overlay.firstFrame = 1;
        d.overlay.lastFrame = 1 + 4 * (n - 1) + 3;
        d.overlay.cuts = {1 + 4 * 380, 1 + 4 * 600, 1 + 4 * 820};
        d.overlay.labels = {0, 1, 4, 2};
        d.overlay.groundTruthCuts = {1 + 4 * 381, 1 + 4 * 818};
        d.overlay.cutMatched = {true, false, true};
        d.overlay.selectedSegment = 1;
        renderSet(dir, QStringLiteral("synthetic"), d, test::syntheticClip(d.overlay.lastFrame, 1, 0.002), 2000);
    }

    const std::filesystem::path amc = std::filesystem::path(MOTIONCUTS_SHARED_DATA_DIR) / "cmu/86/86_01.amc";
    if (std::filesystem::exists(amc)) {
        auto clip = std::make_shared<Clip>(loadClip(amc.string()));
        const JointTrajectories jt = ForwardKinematics(clip->skeleton).computeAll(clip->motion);
        std::vector<std::vector<double>> features;
        std::vector<int> frames;
        for (int f = 0; f < jt.frameCount; f += 4) { // 120 -> 30 fps
            std::vector<double> row;
            for (int j = 1; j < jt.jointCount; ++j) row.push_back(glm::length(jt.at(f, j) - jt.at(f, 0)));
            features.push_back(row);
            frames.push_back(clip->motion.frameNumber(f));
        }
        Data d = graphFromFeatures(features, frames, 150.0);
        d.overlay.firstFrame = clip->motion.firstFrame;
        d.overlay.lastFrame = clip->motion.frameNumber(clip->motion.frameCount() - 1);
        // Illustrative cuts (not a segmentation result): evenly spaced, 7 segments.
        const int len = d.overlay.lastFrame - d.overlay.firstFrame + 1;
        for (int k = 1; k < 7; ++k) d.overlay.cuts.push_back(d.overlay.firstFrame + k * len / 7);
        for (int k = 0; k < 7; ++k) d.overlay.labels.push_back(k);
        renderSet(dir, QStringLiteral("86_01"), d, clip, d.overlay.firstFrame + 600);
    } else {
        std::cout << "no shared data at " << amc << "; only synthetic snapshots\n";
    }
    return 0;
}
