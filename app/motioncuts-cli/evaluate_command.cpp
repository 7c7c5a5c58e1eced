// SPDX-License-Identifier: MIT
// `evaluate`: the paper's Fig. 7 table (every method side by side against the human ground
// truth) and, with --sweep-sigma, its Fig. 4 (precision and recall against sigma).
#include "evaluate_command.h"

#include "json_report.h"

#include "core/engine/segmentation_engine.h"
#include "core/eval/cut_evaluation.h"
#include "core/eval/frame_accuracy.h"
#include "core/io/ground_truth_reader.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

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
    bool refine = true; ///< windowed features: re-place the cuts on the half-window graph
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

/// One method's result scored against the ground truth: a row of the table.
nlohmann::ordered_json scoreRow(const char* name, const std::string& features, const SegmentationResult& r, const GroundTruth& truth,
                        double sourceFps)
{
    auto scored = [&](double tolerance) {
        EvaluationOptions options;
        options.toleranceSeconds = tolerance;
        options.fps = sourceFps;
        return evaluateCuts(r.cuts, truth, options);
    };
    const CutEvaluation e = scored(1.0);
    return {{"method", name},
            {"features", features},
            {"sigma_frames", r.params.sigmaFrames},
            {"k", r.params.k},
            {"cut_count", r.cuts.size()},
            {"precision", e.precision},
            {"recall", e.recall},
            {"f1", e.f1},
            {"f1_at_0_5_s", scored(0.5).f1},
            {"f1_at_2_s", scored(2.0).f1},
            {"mean_boundary_error_seconds", e.meanBoundaryErrorSeconds},
            {"frame_accuracy_percent", frameAccuracy(r.cuts, r.labels, truth) * 100.0},
            {"adjusted_rand_index", adjustedRandIndex(r.cuts, r.labels, truth)},
            {"ncut", r.ncutValue},
            {"ms", r.seconds * 1000.0},
            {"cuts", r.cuts}};
}

void printRow(std::ostream& out, const nlohmann::ordered_json& row)
{
    char line[512];
    std::snprintf(line, sizeof line, "  %-17s %-14s %7.1f %3d %3zu %6.1f %6.1f %6.1f %6.1f %6.1f %6.2f %6.1f %5.2f %8.4f %8.1f  %s\n",
                  row["method"].get<std::string>().c_str(), row["features"].get<std::string>().c_str(),
                  row["sigma_frames"].get<double>(), row["k"].get<int>(), row["cut_count"].get<size_t>(),
                  row["precision"].get<double>(), row["recall"].get<double>(), row["f1"].get<double>(),
                  row["f1_at_0_5_s"].get<double>(), row["f1_at_2_s"].get<double>(),
                  row["mean_boundary_error_seconds"].get<double>(), row["frame_accuracy_percent"].get<double>(),
                  row["adjusted_rand_index"].get<double>(), row["ncut"].get<double>(), row["ms"].get<double>(), cutsText(row["cuts"].get<std::vector<int>>()).c_str());
    out << line;
}

void printHeader(std::ostream& out)
{
    out << "  method            features        sigma   K cut      P      R   F1@1 F1@.5   F1@2  err/s  acc%   ARI     Ncut       ms  cuts\n";
}

} // namespace

int runEvaluate(const EvaluateOptions& options, std::ostream& out)
{
    if (options.clipPaths.empty())
        throw UsageError{"evaluate needs at least one CLIP.amc"};
    if (!options.trial.empty() && options.clipPaths.size() > 1)
        throw UsageError{"--trial names the ground truth of a single clip"};
    const SegmentationOptions& given = options.segmentation;
    const bool text = !options.json;
    nlohmann::ordered_json clipReports = nlohmann::ordered_json::array();

    for (const std::string& amcPath : options.clipPaths) {
        const std::string trial = options.trial.empty() ? trialOf(amcPath) : options.trial;
        const GroundTruth truth = GroundTruthReader::read(options.groundTruthPath, trial);
        const auto clip = std::make_shared<const Clip>(options.clip.load(amcPath));
        SegmentationEngine engine(clip);
        const double sourceFps = clip->motion.fps;

        SegmentationParams base;
        base.workingFps = given.workingFps;
        base.minSegmentSeconds = given.minSegmentSeconds;
        base.featureWindowSeconds = given.windowSeconds;
        const auto paper = kPaperSettings.find(trial);
        base.sigmaFrames = given.givenSigmaFrames().value_or(paper != kPaperSettings.end() ? paper->second.second : 150.0);
        const int paperK = given.k.value_or(paper != kPaperSettings.end() ? paper->second.first : int(truth.segments.size()));
        const int truthK = int(truth.segments.size());

        nlohmann::ordered_json report = {{"clip", amcPath},
                                 {"trial", trial},
                                 {"frames", clip->motion.frameCount()},
                                 {"source_fps", sourceFps},
                                 {"working_fps", base.workingFps},
                                 {"true_cuts", nlohmann::ordered_json::array()},
                                 {"tables", nlohmann::ordered_json::array()}};
        for (const auto& cut : truth.cuts)
            report["true_cuts"].push_back(cut.frame);
        if (text) {
            out << "== " << trial << ": " << clip->motion.frameCount() << " frames at " << sourceFps << " fps, "
                << truth.cuts.size() << " true cuts:";
            for (const auto& cut : truth.cuts)
                out << ' ' << cut.frame;
            out << "\n   tolerance 1 s (and 0.5 s, 2 s) or the transition window; working rate " << base.workingFps << " fps\n";
        }

        auto addRow = [&](nlohmann::ordered_json& table, const nlohmann::ordered_json& row) {
            if (text)
                printRow(out, row);
            table["rows"].push_back(row);
        };
        auto table = [&](const char* title, int k) {
            nlohmann::ordered_json t = {{"title", title},
                                {"sigma_frames", base.sigmaFrames},
                                {"sigma_seconds", base.sigmaFrames / base.workingFps},
                                {"k", k},
                                {"rows", nlohmann::ordered_json::array()}};
            if (text) {
                out << "-- " << title << ": sigma " << base.sigmaFrames << " frames (" << base.sigmaFrames / base.workingFps
                    << " s), K " << k << '\n';
                printHeader(out);
            }
            for (const Variant& v : kVariants) {
                SegmentationParams p = base;
                p.method = v.method;
                p.featureSet = v.features;
                p.refineCuts = v.refine;
                p.k = k;
                addRow(t, scoreRow(v.name, std::string(featureSetName(v.features)), engine.run(p), truth, sourceFps));
            }
            report["tables"].push_back(t);
        };
        if (paper != kPaperSettings.end() || given.k)
            table("paper's settings", paperK);
        if (paperK != truthK || (paper == kPaperSettings.end() && !given.k))
            table("K = ground truth's segment count", truthK);

        if (!options.noAuto) {
            nlohmann::ordered_json t = {{"title", "automatic sigma and K"}, {"rows", nlohmann::ordered_json::array()}};
            if (text) {
                out << "-- automatic sigma and K\n";
                printHeader(out);
            }
            for (const FeatureSet set : {FeatureSet::Windowed, FeatureSet::RootDistances}) {
                SegmentationParams p = base;
                p.featureSet = set;
                p.autoSigma = p.autoK = true;
                addRow(t, scoreRow("exact auto", std::string(featureSetName(set)), engine.run(p), truth, sourceFps));
            }
            report["tables"].push_back(t);
        }

        if (options.sweepSigma) {
            const Variant* swept[] = {&kVariants[0], &kVariants[3]};
            nlohmann::ordered_json sweep = {{"k", truthK}, {"tolerance_seconds", 1.0}, {"rows", nlohmann::ordered_json::array()}};
            if (text) {
                out << "-- sigma sweep (Fig. 4), K " << truthK << ": precision / recall at 1 s\n";
                out << "  sigma(frames) sigma(s)   spectral(paper) P/R    exact(default) P/R\n";
            }
            for (double sigma : {15.0, 30.0, 60.0, 90.0, 150.0, 225.0, 300.0, 450.0, 600.0, 900.0}) {
                char line[256];
                double pr[4];
                int at = 0;
                nlohmann::ordered_json row = {{"sigma_frames", sigma}, {"sigma_seconds", sigma / base.workingFps}};
                for (const Variant* v : swept) {
                    SegmentationParams p = base;
                    p.method = v->method;
                    p.featureSet = v->features;
                    p.sigmaFrames = sigma;
                    p.k = truthK;
                    EvaluationOptions evaluation;
                    evaluation.fps = sourceFps;
                    const CutEvaluation e = evaluateCuts(engine.run(p).cuts, truth, evaluation);
                    row[v->name] = {{"precision", e.precision}, {"recall", e.recall}};
                    pr[at++] = e.precision;
                    pr[at++] = e.recall;
                }
                sweep["rows"].push_back(row);
                if (text) {
                    std::snprintf(line, sizeof line, "  %13.0f %8.1f   %6.1f / %6.1f        %6.1f / %6.1f\n", sigma,
                                  sigma / base.workingFps, pr[0], pr[1], pr[2], pr[3]);
                    out << line;
                }
            }
            report["sigma_sweep"] = sweep;
        }
        clipReports.push_back(report);
    }
    if (options.json)
        writeJsonReport(out, {{"ground_truth", options.groundTruthPath}, {"clips", clipReports}});
    return ExitOk;
}

CommandAction addEvaluateCommand(CLI::App& app)
{
    auto options = std::make_shared<EvaluateOptions>();
    CLI::App* command = app.add_subcommand(
        "evaluate", "Score every method against a ground truth (the paper's Fig. 7 table; with --sweep-sigma its Fig. 4)");
    command->add_option("clips", options->clipPaths, "Clips (.amc or .bvh; - reads one from standard input) to evaluate")->required();
    command->add_option("--gt", options->groundTruthPath,
                        "Ground truth: a cut list as segment writes it (CSV or JSON) or an ACA trial table (.txt/.csv)")
        ->required();
    command->add_option("--trial", options->trial, "The ground truth's trial for a single clip (default: the clip's file name)");
    options->clip.addTo(*command);
    options->segmentation.addSigma(*command);
    options->segmentation.addK(*command);
    options->segmentation.addWorkingFps(*command);
    options->segmentation.addMinSegment(*command);
    options->segmentation.addWindow(*command);
    // Unlike segment, evaluate's defaults follow the trial: the paper's settings where it has them.
    command->get_option("--sigma")->description("Sigma in working frames (default: the paper's for its trials, else 150)");
    command->get_option("--k")->description("Number of segments (default: the paper's for its trials, else the ground truth's)");
    command->add_flag("--sweep-sigma", options->sweepSigma, "Also precision and recall against sigma (Fig. 4)");
    command->add_flag("--no-auto", options->noAuto, "Skip the automatic sigma and K rows");
    command->add_flag("--json", options->json, "Write the tables as a JSON object");
    return [options](std::ostream& out, std::ostream&) { return runEvaluate(*options, out); };
}

} // namespace motioncuts::cli
