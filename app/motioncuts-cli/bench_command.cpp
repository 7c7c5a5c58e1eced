// SPDX-License-Identifier: MIT
// `bench`: per-stage and end-to-end timings (medians of repeated runs) of the pipeline on a
// clip, or on a long clip spliced from several clips of one subject (--splice). With
// --write-splice FILE.amc the splice is also written as an AMC (its ASF beside it, same stem),
// so that a whole `motioncuts-cli segment` process can be measured on it (/usr/bin/time -v).
#include "bench_command.h"

#include "json_report.h"

#include "core/engine/segmentation_engine.h"
#include "core/features/feature_extractor.h"
#include "core/graph/frame_similarity.h"
#include "core/graph/motion_similarity_graph.h"
#include "core/io/amc_reader.h"
#include "core/io/amc_writer.h"
#include "core/io/asf_reader.h"
#include "core/io/clip_loader.h"
#include "core/segment/exact_ncut.h"
#include "core/segment/gmm_segmenter.h"
#include "core/segment/pca_segmenter.h"
#include "core/segment/ppca_segmenter.h"
#include "core/segment/spectral_ncut.h"
#include "core/skeleton/forward_kinematics.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <ostream>

namespace fs = std::filesystem;

namespace motioncuts::cli {

namespace {

double medianMs(int repeats, const std::function<void()>& work)
{
    std::vector<double> times;
    for (int r = 0; r < repeats; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        work();
        times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(times.begin(), times.end());
    return times[times.size() / 2];
}

long peakRssKb()
{
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("VmHWM:", 0) == 0)
            return std::stol(line.substr(6));
    return -1;
}

/// Concatenates clips of one skeleton (sorted by name, cycling) until `frames` rows.
Clip splice(const std::vector<fs::path>& amcs, int frames, double fps)
{
    Clip first = loadClip(amcs.front().string(), "", AmcReadOptions{fps});
    Clip out = first;
    out.motion.values.clear();
    out.motionPath = "splice of " + std::to_string(amcs.size()) + " clips";
    std::vector<Motion> motions{first.motion};
    for (size_t i = 1; i < amcs.size(); ++i)
        motions.push_back(AmcReader::readFile(amcs[i].string(), first.skeleton, AmcReadOptions{fps}));
    const size_t want = size_t(frames) * size_t(out.motion.channelCount);
    for (size_t i = 0; out.motion.values.size() < want; i = (i + 1) % motions.size()) {
        const auto& v = motions[i].values;
        out.motion.values.insert(out.motion.values.end(), v.begin(), v.begin() + std::min(v.size(), want - out.motion.values.size()));
    }
    out.motion.firstFrame = 1;
    return out;
}

} // namespace

int runBench(const BenchOptions& options, std::ostream& out)
{
    const SegmentationParams params = options.segmentation.params();
    const int repeats = std::max(1, options.repeats);
    const double fps = options.clip.fps;
    nlohmann::ordered_json report;

    Clip clip;
    double readMs = 0.0;
    double megabytes = 0.0;
    if (!options.splicePath.empty()) {
        std::vector<fs::path> amcs;
        for (const auto& e : fs::directory_iterator(options.splicePath))
            if (e.path().extension() == ".amc")
                amcs.push_back(e.path());
        std::sort(amcs.begin(), amcs.end());
        if (amcs.empty())
            throw std::runtime_error(options.splicePath + ": no .amc files to splice");
        clip = splice(amcs, options.frames, fps);
        if (!options.writeSplicePath.empty()) {
            const fs::path amc = options.writeSplicePath;
            AmcWriter::write(amc, clip, 0, clip.motion.frameCount() - 1, WriteOptions{true});
            AmcWriter::copyAsf(fs::path(amc).replace_extension(".asf"), clip, WriteOptions{true});
            if (options.json)
                report["wrote_splice"] = amc.string();
            else
                out << "wrote " << amc.string() << " (" << clip.motion.frameCount() << " frames)\n";
        }
    } else {
        if (options.clipPath.empty())
            throw UsageError{"bench takes one CLIP.amc, or --splice DIR --frames N"};
        const std::string& amc = options.clipPath;
        const std::string asf = options.clip.asfPath.empty() ? findAsfFor(amc) : options.clip.asfPath;
        clip.skeleton = AsfReader::readFile(asf);
        clip.skeletonPath = asf;
        clip.motionPath = amc;
        megabytes = double(fs::file_size(amc)) / 1e6;
        readMs = medianMs(repeats, [&] { clip.motion = AmcReader::readFile(amc, clip.skeleton, AmcReadOptions{fps}); });
    }
    const auto shared = std::make_shared<const Clip>(clip);

    char line[256];
    nlohmann::ordered_json stages = nlohmann::ordered_json::array();
    // Text rows are printed as each stage ends (a long bench shows its progress); JSON at the end.
    auto row = [&](const char* stage, double ms, const std::string& note = "") {
        if (options.json) {
            stages.push_back({{"stage", stage}, {"ms", ms}, {"note", note}});
            return;
        }
        std::snprintf(line, sizeof line, "  %-28s %10.3f ms  %s\n", stage, ms, note.c_str());
        out << line << std::flush;
    };
    if (options.json) {
        report["clip"] = clip.motionPath;
        report["frames"] = clip.motion.frameCount();
        report["fps"] = fps;
        report["working_fps"] = params.workingFps;
        report["sigma_frames"] = params.sigmaFrames;
        report["sigma_seconds"] = params.sigmaSeconds();
        report["k"] = params.k;
        report["features"] = std::string(featureSetName(params.featureSet));
        report["repeats"] = repeats;
    } else {
        out << "clip: " << clip.motionPath << ", " << clip.motion.frameCount() << " frames at " << fps << " fps; working "
            << params.workingFps << " fps, sigma " << params.sigmaFrames << " frames (" << params.sigmaSeconds() << " s), K "
            << params.k << ", features " << featureSetName(params.featureSet) << "; medians of " << repeats << " runs\n";
    }
    if (readMs > 0.0)
        row("read AMC", readMs, std::to_string(int(megabytes / (readMs / 1000.0))) + " MB/s");

    const ForwardKinematics fk(clip.skeleton);
    row("forward kinematics (all)", medianMs(repeats, [&] { (void)fk.computeAll(clip.motion); }));
    FeatureOptions featureOptions;
    featureOptions.workingFps = params.workingFps;
    featureOptions.windowSeconds = params.featureWindowSeconds; // as the engine does
    if (params.featureSet == FeatureSet::Windowed || params.featureSet == FeatureSet::JointAngles) {
        featureOptions.reducedEnergy = 0.99;
        featureOptions.maxReducedDimension = 48;
    }
    FeatureMatrix features;
    const double featureMs = medianMs(repeats, [&] { features = FeatureExtractor::extract(clip, params.featureSet, featureOptions); });
    row("features", featureMs, std::to_string(features.frameCount()) + " x " + std::to_string(features.dimension()));
    const int n = features.frameCount();
    const int band = MotionSimilarityGraph::bandFor(params.sigmaFrames, 1e-4, n);
    FrameSimilarity similarity;
    row("frame similarity w", medianMs(repeats, [&] { similarity = FrameSimilarity::compute(features.values, band); }),
        "band " + std::to_string(band) + ", N*band " + std::to_string(double(n) * band / 1e6) + " M");
    BandedMatrix W;
    const double graphMs = medianMs(repeats, [&] { W = MotionSimilarityGraph::build(similarity, params.sigmaFrames); });
    row("MSG W (reusing w)", graphMs, std::to_string(W.memoryBytes() / 1000000) + " MB");
    SpectralNcutParams spectral;
    spectral.minSegmentFrames = int(std::lround(params.minSegmentSeconds * features.fps));
    if (!options.skipSpectral) // the paper's solver grows faster than N*band: optional on long clips
        row("spectral ncut", medianMs(repeats, [&] { (void)SpectralNcut::segment(W, params.k, spectral); }));
    ExactNcutParams exact;
    exact.minSegmentFrames = spectral.minSegmentFrames;
    row("exact ncut (DP)", medianMs(repeats, [&] { (void)ExactNcut::segment(W, params.k, exact); }));
    if (options.baselines) {
        row("pca baseline", medianMs(repeats, [&] { (void)PcaSegmenter::segment(features.values, features.fps); }));
        row("ppca baseline", medianMs(repeats, [&] { (void)PpcaSegmenter::segment(features.values, features.fps); }));
        row("gmm baseline", medianMs(repeats, [&] { (void)GmmSegmenter::segment(features.values, features.fps, params.k); }));
    }

    row("end to end (fresh engine)", medianMs(repeats, [&] {
            SegmentationEngine engine(shared);
            (void)engine.run(params);
        }));
    SegmentationEngine engine(shared);
    (void)engine.run(params);
    int flip = 0;
    row("sigma change (cached w)", medianMs(repeats, [&] {
            SegmentationParams p = params;
            p.sigmaFrames *= 1.0 - 0.01 * ++flip; // a new sigma every run: no cached W
            (void)engine.run(p);
        }));
    row("K change (cached W)", medianMs(repeats, [&] {
            SegmentationParams p = params;
            p.k = params.k + 1 + (++flip % 3);
            (void)engine.run(p);
        }));
    if (options.json) {
        report["stages"] = stages;
        report["peak_resident_mb"] = peakRssKb() / 1024;
        writeJsonReport(out, report);
    } else {
        out << "  peak resident memory: " << peakRssKb() / 1024 << " MB\n";
    }
    return ExitOk;
}

CommandAction addBenchCommand(CLI::App& app)
{
    auto options = std::make_shared<BenchOptions>();
    CLI::App* command = app.add_subcommand("bench", "Time each stage of the pipeline and whole runs (medians of repeated runs)");
    command->add_option("clip", options->clipPath, "The clip (.amc); ignored with --splice");
    options->clip.addTo(*command, /*singleClip=*/false);
    options->segmentation.addSigma(*command);
    options->segmentation.addK(*command);
    options->segmentation.addWorkingFps(*command);
    options->segmentation.addFeatures(*command);
    command->add_option("--repeats", options->repeats, "Runs per timing")->capture_default_str();
    command->add_option("--splice", options->splicePath, "Instead of a clip: splice the .amc files of this folder (one skeleton)");
    command->add_option("--frames", options->frames, "Length of the splice in frames")->capture_default_str();
    command->add_option("--write-splice", options->writeSplicePath,
                        "Also write the splice as FILE.amc with FILE.asf beside it, to time a whole segment process on it");
    command->add_flag("--baselines", options->baselines, "Time the PCA, PPCA and GMM baselines too");
    command->add_flag("--skip-spectral", options->skipSpectral, "Skip the paper's spectral solver (slow on long clips)");
    command->add_flag("--json", options->json, "Write the timings as a JSON object");
    return [options](std::ostream& out, std::ostream&) { return runBench(*options, out); };
}

} // namespace motioncuts::cli
