// SPDX-License-Identifier: MIT
// `evaluate`: the paper's Fig. 7 table (every method side by side against the human ground
// truth) and, with --sweep-sigma, its Fig. 4 (precision and recall against sigma).
#include "arguments.h"
#include "clip_options.h"
#include "command.h"

#include "core/engine/segmentation_engine.h"
#include "core/eval/cut_evaluation.h"
#include "core/eval/frame_accuracy.h"
#include "core/io/ground_truth_reader.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <ostream>

namespace motioncuts::cli {

namespace {

/// Fig. 5 of the paper: the hand-tuned (K, sigma at 30 fps) per trial of subject 86.
const std::map<std::string, std::pair<int, double>> kPaperSettings = {
    {"86_01", {7, 150.0}}, {"86_05", {11, 150.0}}, {"86_07", {10, 150.0}},
    {"86_09", {6, 450.0}}, {"86_10", {6, 450.0}},  {"86_11", {8, 150.0}},
};

struct Variant {
    const char* name;
    Method method;
    FeatureSet features;
    bool refine = true; ///< windowed features: re-place the cuts on the per-frame graph
};

/// The paper's own method (its features), MotionCuts' default and the variants in between,
/// then the baselines on Barbic et al.'s quaternion features.
const Variant kVariants[] = {
    {"spectral (paper)", Method::Spectral, FeatureSet::RootDistances},
    {"exact", Method::Exact, FeatureSet::RootDistances},
    {"spectral", Method::Spectral, FeatureSet::Windowed},
    {"exact unrefined", Method::Exact, FeatureSet::Windowed, false},
    {"exact (default)", Method::Exact, FeatureSet::Windowed},
    {"pca", Method::Pca, FeatureSet::Quaternions},
    {"ppca", Method::Ppca, FeatureSet::Quaternions},
    {"gmm", Method::Gmm, FeatureSet::Quaternions},
};

std::string trialOf(const std::string& amcPath) { return std::filesystem::path(amcPath).stem().string(); }

std::string cutsText(const std::vector<int>& cuts)
{
    std::string text;
    for (size_t i = 0; i < cuts.size(); ++i)
        text += (i ? " " : "") + std::to_string(cuts[i]);
    return text.empty() ? "-" : text;
}

void printRow(std::ostream& out, const char* name, const char* features, const SegmentationResult& r,
              const GroundTruth& truth, double sourceFps)
{
    auto scored = [&](double tolerance) {
        EvaluationOptions options;
        options.toleranceSeconds = tolerance;
        options.fps = sourceFps;
        return evaluateCuts(r.cuts, truth, options);
    };
    const CutEvaluation e = scored(1.0);
    const double accuracy = frameAccuracy(r.cuts, r.labels, truth) * 100.0;
    char line[512];
    std::snprintf(line, sizeof line, "  %-17s %-14s %7.1f %3d %3zu %6.1f %6.1f %6.1f %6.1f %6.1f %6.2f %6.1f %8.4f %8.1f  %s\n", name,
                  features, r.params.sigmaFrames, r.params.k, r.cuts.size(), e.precision, e.recall, e.f1, scored(0.5).f1,
                  scored(2.0).f1, e.meanBoundaryErrorSeconds, accuracy, r.ncutValue, r.seconds * 1000.0,
                  cutsText(r.cuts).c_str());
    out << line;
}

void printHeader(std::ostream& out)
{
    out << "  method            features        sigma   K cut      P      R   F1@1 F1@.5   F1@2  err/s  acc%     Ncut       ms  cuts\n";
}

} // namespace

int runEvaluate(const std::vector<std::string>& args, std::ostream& out)
{
    const Arguments a(args, {"gt", "trial", "asf", "fps", "working-fps", "sigma", "k", "min-segment", "window"},
                      {"sweep-sigma", "no-auto"});
    if (a.positionals().empty())
        throw UsageError{"evaluate needs at least one CLIP.amc"};
    if (a.has("trial") && a.positionals().size() > 1)
        throw UsageError{"--trial names the ground truth of a single clip"};
    const std::string gtPath = a.required("gt");

    for (const std::string& amcPath : a.positionals()) {
        const std::string trial = a.value("trial").value_or(trialOf(amcPath));
        const GroundTruth truth = GroundTruthReader::read(gtPath, trial);
        const auto clip = std::make_shared<const Clip>(loadClipFrom(a, amcPath));
        SegmentationEngine engine(clip);
        const double sourceFps = clip->motion.fps;

        SegmentationParams base;
        base.workingFps = a.number("working-fps", base.workingFps);
        base.minSegmentSeconds = a.number("min-segment", base.minSegmentSeconds);
        base.featureWindowSeconds = a.number("window", base.featureWindowSeconds);
        const auto paper = kPaperSettings.find(trial);
        base.sigmaFrames = a.number("sigma", paper != kPaperSettings.end() ? paper->second.second : 150.0);
        const int paperK = a.integer("k", paper != kPaperSettings.end() ? paper->second.first : int(truth.segments.size()));
        const int truthK = int(truth.segments.size());

        out << "== " << trial << ": " << clip->motion.frameCount() << " frames at " << sourceFps << " fps, "
            << truth.cuts.size() << " true cuts:";
        for (const auto& cut : truth.cuts)
            out << ' ' << cut.frame;
        out << "\n   tolerance 1 s (and 0.5 s, 2 s) or the transition window; working rate " << base.workingFps << " fps\n";

        auto table = [&](const char* title, int k) {
            out << "-- " << title << ": sigma " << base.sigmaFrames << " frames (" << base.sigmaFrames / base.workingFps
                << " s), K " << k << '\n';
            printHeader(out);
            for (const Variant& v : kVariants) {
                SegmentationParams p = base;
                p.method = v.method;
                p.featureSet = v.features;
                p.refineCuts = v.refine;
                p.k = k;
                printRow(out, v.name, std::string(featureSetName(v.features)).c_str(), engine.run(p), truth, sourceFps);
            }
        };
        if (paper != kPaperSettings.end() || a.has("k"))
            table("paper's settings", paperK);
        if (paperK != truthK || (paper == kPaperSettings.end() && !a.has("k")))
            table("K = ground truth's segment count", truthK);

        if (!a.has("no-auto")) {
            out << "-- automatic sigma and K\n";
            printHeader(out);
            for (const FeatureSet set : {FeatureSet::Windowed, FeatureSet::RootDistances}) {
                SegmentationParams p = base;
                p.featureSet = set;
                p.autoSigma = p.autoK = true;
                printRow(out, "exact auto", std::string(featureSetName(set)).c_str(), engine.run(p), truth, sourceFps);
            }
        }

        if (a.has("sweep-sigma")) {
            out << "-- sigma sweep (Fig. 4), K " << truthK << ": precision / recall at 1 s\n";
            out << "  sigma(frames) sigma(s)   spectral(paper) P/R    exact(default) P/R\n";
            for (double sigma : {15.0, 30.0, 60.0, 90.0, 150.0, 225.0, 300.0, 450.0, 600.0, 900.0}) {
                char line[256];
                double pr[4];
                int at = 0;
                for (const Variant* v : {&kVariants[0], &kVariants[3]}) {
                    SegmentationParams p = base;
                    p.method = v->method;
                    p.featureSet = v->features;
                    p.sigmaFrames = sigma;
                    p.k = truthK;
                    EvaluationOptions options;
                    options.fps = sourceFps;
                    const CutEvaluation e = evaluateCuts(engine.run(p).cuts, truth, options);
                    pr[at++] = e.precision;
                    pr[at++] = e.recall;
                }
                std::snprintf(line, sizeof line, "  %13.0f %8.1f   %6.1f / %6.1f        %6.1f / %6.1f\n", sigma,
                              sigma / base.workingFps, pr[0], pr[1], pr[2], pr[3]);
                out << line;
            }
        }
    }
    return ExitOk;
}

} // namespace motioncuts::cli
