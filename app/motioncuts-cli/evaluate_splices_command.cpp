// SPDX-License-Identifier: MIT
// `evaluate-splices`: segmentation quality on seeded random splices of one subject's clips
// (known cuts at the junctions), so that settings are chosen on data other than subject 86.
#include "evaluate_splices_command.h"

#include "core/engine/parameter_suggestion.h"
#include "core/engine/segmentation_engine.h"
#include "core/eval/cut_evaluation.h"
#include "core/eval/splice_builder.h"
#include "core/io/clip_loader.h"
#include "core/segment/exact_ncut.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <numeric>
#include <ostream>
#include <random>

namespace motioncuts::cli {

namespace {

struct Score {
    std::vector<double> f1;
    std::vector<int> kError; ///< chosen K - true K (automatic K rows only)
};

double mean(const std::vector<double>& v) { return v.empty() ? NAN : std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); }

double median(std::vector<double> v)
{
    if (v.empty())
        return NAN;
    std::sort(v.begin(), v.end());
    const size_t h = v.size() / 2;
    return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

/// The rows printed, in order of first appearance.
class Table {
public:
    Score& operator[](const std::string& name)
    {
        if (!m_scores.count(name))
            m_order.push_back(name);
        return m_scores[name];
    }
    void print(std::ostream& out, const std::string& title) const
    {
        out << "-- " << title << '\n';
        out << "  setting                                                 n  meanF1  medF1  |dK|  dK<0  dK>0\n";
        for (const std::string& name : m_order) {
            const Score& s = m_scores.at(name);
            char line[256];
            if (s.kError.empty()) {
                std::snprintf(line, sizeof line, "  %-54s %3zu  %6.1f %6.1f\n", name.c_str(), s.f1.size(), mean(s.f1), median(s.f1));
            } else {
                double abs = 0.0;
                int under = 0, over = 0;
                for (int e : s.kError) {
                    abs += std::abs(e);
                    under += e < 0;
                    over += e > 0;
                }
                std::snprintf(line, sizeof line, "  %-54s %3zu  %6.1f %6.1f %5.2f %5d %5d\n", name.c_str(), s.f1.size(),
                              mean(s.f1), median(s.f1), abs / double(s.kError.size()), under, over);
            }
            out << line;
        }
    }
    void merge(const Table& other)
    {
        for (const std::string& name : other.m_order) {
            Score& s = (*this)[name];
            const Score& o = other.m_scores.at(name);
            s.f1.insert(s.f1.end(), o.f1.begin(), o.f1.end());
            s.kError.insert(s.kError.end(), o.kError.begin(), o.kError.end());
        }
    }

private:
    std::vector<std::string> m_order;
    std::map<std::string, Score> m_scores;
};

using Objective = ExactNcutParams::Objective;

/// --objective names, in the order given.
std::vector<Objective> objectiveList(const std::vector<std::string>& names)
{
    std::vector<Objective> out;
    for (const std::string& item : names) {
        if (item == "ncut")
            out.push_back(Objective::NormalizedCut);
        else if (item == "null")
            out.push_back(Objective::NullNormalizedCut);
        else if (item == "excess")
            out.push_back(Objective::ExcessCut);
        else if (item == "kkm")
            out.push_back(Objective::KernelKMeans);
        else
            throw UsageError{"--objective takes a comma list of ncut, null, excess, kkm; got " + item};
    }
    return out;
}

const char* objectiveName(Objective o)
{
    switch (o) {
    case Objective::NormalizedCut:
        return "ncut";
    case Objective::NullNormalizedCut:
        return "null-norm cut";
    case Objective::ExcessCut:
        return "excess cut";
    case Objective::KernelKMeans:
        return "kernel k-means";
    }
    return "?";
}

/// The engine's exact method with another DP objective: same features, graph and minimum
/// segment, cuts mapped back to source frame numbers.
std::vector<int> exactCuts(SegmentationEngine& engine, const Clip& clip, const SegmentationParams& params, Objective objective)
{
    const auto features = engine.features(params);
    const auto W = engine.graph(params);
    ExactNcutParams solver;
    solver.objective = objective;
    solver.minSegmentFrames = std::max(1, int(std::lround(params.minSegmentSeconds * features->fps)));
    std::vector<int> cuts;
    for (int cut : ExactNcut::segment(*W, params.k, solver).cuts)
        cuts.push_back(clip.motion.frameNumber(features->sourceRows[size_t(cut)]));
    return cuts;
}

std::string fixed(double v)
{
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

} // namespace

EvaluateSplicesOptions::EvaluateSplicesOptions()
    : fadeSeconds(SpliceOptions{}.crossFadeSeconds)
    , windowSeconds{SegmentationParams{}.featureWindowSeconds}
    , kThreshold(SuggestionOptions{}.kThreshold)
{
}

int runEvaluateSplices(const EvaluateSplicesOptions& options, std::ostream& out)
{
    if (options.folders.empty())
        throw UsageError{"evaluate-splices needs at least one subject folder (one ASF and its AMC clips)"};
    const unsigned seed = unsigned(options.seed);
    const int count = options.count;
    int minParts = 4, maxParts = 4;
    {
        const std::string& parts = options.clipsPerSplice;
        const auto dash = parts.find('-');
        try {
            minParts = std::stoi(parts.substr(0, dash));
            maxParts = dash == std::string::npos ? minParts : std::stoi(parts.substr(dash + 1));
        } catch (const std::exception&) {
            throw UsageError{"--clips-per-splice takes M or A-B"};
        }
    }
    if (count < 1 || minParts < 2 || maxParts < minParts)
        throw UsageError{"need --count >= 1 and --clips-per-splice >= 2"};
    const int maxFrames = options.maxFrames;
    SpliceOptions spliceOptions;
    spliceOptions.crossFadeSeconds = options.fadeSeconds;

    SegmentationParams base;
    base.minSegmentSeconds = options.segmentation.minSegmentSeconds;
    const std::vector<double>& windows = options.windowSeconds;
    const std::vector<double>& fixedSigmas = options.sigmaSeconds;
    // --objective: exact rows for each DP objective (default: the engine's own, through run()).
    const bool objectiveRows = !options.objectives.empty();
    const std::vector<Objective> objectives = objectiveList(options.objectives);

    // Automatic-K variants: the default, or (--sweep) a grid over both rules.
    struct AutoVariant {
        std::string name;
        SuggestionOptions options;
    };
    SuggestionOptions chosen;
    if (!options.kRule.empty()) {
        if (options.kRule == "separation")
            chosen.kRule = KRule::Separation;
        else if (options.kRule == "penalised")
            chosen.kRule = KRule::Penalised;
        else
            throw UsageError{"--k-rule is separation or penalised"};
    }
    chosen.kThreshold = options.kThreshold;
    if (!options.autoSigmas.empty())
        chosen.sigmaSeconds = options.autoSigmas;
    std::vector<AutoVariant> autos{{"auto (as configured)", chosen}};
    if (options.sweep) {
        for (double t : {0.5, 0.75, 1.0, 1.5, 2.0, 3.0}) {
            SuggestionOptions o = chosen;
            o.kRule = KRule::Separation;
            o.kThreshold = t;
            autos.push_back({"auto separation >= " + fixed(t), o});
        }
        for (double t : {0.01, 0.02, 0.03, 0.05, 0.08, 0.12}) {
            SuggestionOptions o = chosen;
            o.kRule = KRule::Penalised;
            o.kThreshold = t;
            autos.push_back({"auto penalised " + fixed(t), o});
        }
    }

    const std::vector<AutoVariant> noAutos;
    const std::vector<AutoVariant>& autoRows = options.noAuto ? noAutos : autos;

    Table all;
    for (size_t dirIndex = 0; dirIndex < options.folders.size(); ++dirIndex) {
        const std::filesystem::path dir = options.folders[dirIndex];
        std::vector<std::filesystem::path> amcs;
        for (const auto& entry : std::filesystem::directory_iterator(dir))
            if (entry.path().extension() == ".amc")
                amcs.push_back(entry.path());
        std::sort(amcs.begin(), amcs.end());
        std::vector<Clip> clips;
        for (const auto& path : amcs) {
            Clip clip = loadClip(path.string());
            if (clip.motion.frameCount() <= maxFrames)
                clips.push_back(std::move(clip));
        }
        out << "== " << dir.string() << ": " << clips.size() << " clips of <= " << maxFrames << " frames\n";
        if (int(clips.size()) < minParts) {
            out << "   skipped: fewer clips than --clips-per-splice\n";
            continue;
        }
        std::seed_seq seq{seed, unsigned(dirIndex)};
        std::mt19937 rng(seq);
        Table table;
        for (int splice = 0; splice < count; ++splice) {
            const int parts = std::uniform_int_distribution<int>(minParts, std::min(maxParts, int(clips.size())))(rng);
            std::vector<size_t> order(clips.size());
            std::iota(order.begin(), order.end(), size_t(0));
            std::shuffle(order.begin(), order.end(), rng);
            std::vector<Clip> chosenClips;
            for (int p = 0; p < parts; ++p)
                chosenClips.push_back(clips[order[size_t(p)]]);
            const Splice s = SpliceBuilder::build(chosenClips, spliceOptions);
            const GroundTruth truth = s.groundTruth();
            const int trueK = int(truth.segments.size());
            auto clip = std::make_shared<const Clip>(s.clip);
            SegmentationEngine engine(clip);
            EvaluationOptions evalOptions;
            evalOptions.fps = clip->motion.fps;
            auto f1 = [&](const std::vector<int>& cuts) { return evaluateCuts(cuts, truth, evalOptions).f1; };
            if (options.verbose)
                out << "   " << truth.trial << " (" << clip->motion.frameCount() << " frames, K " << trueK << ")\n";

            if (!options.noBaselines) {
                for (double sigma : fixedSigmas) {
                    SegmentationParams p = base;
                    p.method = Method::Spectral;
                    p.featureSet = FeatureSet::RootDistances;
                    p.sigmaFrames = sigma * p.workingFps;
                    p.k = trueK;
                    table["spectral (paper) root distances, sigma " + fixed(sigma) + " s, K=truth"].f1.push_back(f1(engine.run(p).cuts));
                }
            }
            for (double window : windows) {
                const std::string w = "window " + fixed(window) + " s: ";
                SegmentationParams p = base;
                p.featureWindowSeconds = window;
                if (!options.noBaselines || objectiveRows)
                    for (double sigma : fixedSigmas) {
                        SegmentationParams q = p;
                        q.sigmaFrames = sigma * q.workingFps;
                        q.k = trueK;
                        auto report = [&](const std::string& name, const std::vector<int>& cuts) {
                            table[w + name + ", sigma " + fixed(sigma) + " s, K=truth"].f1.push_back(f1(cuts));
                            if (!options.verbose)
                                return;
                            out << "     " << w << name << " sigma " << sigma << " s K=truth cuts:";
                            for (int c : cuts)
                                out << ' ' << c;
                            out << " (true:";
                            for (int c : s.cutFrames)
                                out << ' ' << c;
                            out << ")\n";
                        };
                        if (!objectiveRows) {
                            report("exact", engine.run(q).cuts);
                            SegmentationParams unrefined = q;
                            unrefined.refineCuts = false;
                            report("exact unrefined", engine.run(unrefined).cuts);
                        }
                        for (Objective o : objectives)
                            report(std::string("exact ") + objectiveName(o), exactCuts(engine, *clip, q, o));
                    }
                for (const AutoVariant& variant : autoRows) {
                    SegmentationParams q = p;
                    q.autoSigma = q.autoK = true;
                    const ParameterSuggestion suggestion = suggestParameters(engine, q, {}, variant.options);
                    q.autoSigma = q.autoK = false;
                    q.sigmaFrames = suggestion.sigmaFrames;
                    q.k = suggestion.k;
                    Score& score = table[w + variant.name];
                    score.f1.push_back(f1(engine.run(q).cuts));
                    score.kError.push_back(suggestion.k - trueK);
                    if (options.verbose && &variant == &autos.front())
                        out << "     " << w << suggestion.rationale << '\n';
                }
            }
        }
        table.print(out, dir.filename().string() + ": " + std::to_string(count) + " splices of " + std::to_string(minParts)
                             + (maxParts > minParts ? "-" + std::to_string(maxParts) : std::string()) + " clips, F1 at 1 s");
        all.merge(table);
    }
    if (options.folders.size() > 1)
        all.print(out, "all subjects");
    return ExitOk;
}

CommandAction addEvaluateSplicesCommand(CLI::App& app)
{
    auto options = std::make_shared<EvaluateSplicesOptions>();
    CLI::App* command = app.add_subcommand(
        "evaluate-splices", "Score segmentations on seeded random splices of each subject's clips (known cuts at the junctions)");
    command->add_option("folders", options->folders, "Subject folders, each one ASF and its AMC clips")->required();
    command->add_option("--seed", options->seed, "Random seed of the splices")->capture_default_str();
    command->add_option("--count", options->count, "Splices per folder")->capture_default_str();
    command->add_option("--clips-per-splice", options->clipsPerSplice, "Clips per splice: M, or A-B for a random count")
        ->capture_default_str();
    command->add_option("--max-frames", options->maxFrames, "Leave out clips longer than this many frames")->capture_default_str();
    command->add_option("--fade", options->fadeSeconds, "Cross-fade at each junction, in seconds")->capture_default_str();
    // Lists, unlike segment's single --window and --sigma-seconds: one row group per value.
    command->add_option("--window", options->windowSeconds, "Comma list of feature windows in seconds, one row group each")
        ->delimiter(',')
        ->expected(1)
        ->take_all()
        ->capture_default_str();
    command->add_option("--sigma-seconds", options->sigmaSeconds, "Comma list of the fixed-sigma rows' sigmas, in seconds")
        ->delimiter(',')
        ->expected(1)
        ->take_all()
        ->capture_default_str();
    options->segmentation.addMinSegment(*command);
    command->add_option("--k-rule", options->kRule, "Rule of automatic K (default: penalised)")
        ->check(CLI::IsMember({"separation", "penalised"}));
    command->add_option("--k-threshold", options->kThreshold, "Threshold of the automatic-K rule")->capture_default_str();
    command->add_option("--auto-sigmas", options->autoSigmas, "Comma list of automatic sigma's candidates, in seconds")
        ->delimiter(',')
        ->expected(1)
        ->take_all();
    command->add_option("--objective", options->objectives,
                        "Comma list of DP objectives (ncut, null, excess, kkm): exact rows for each instead of the engine's")
        ->delimiter(',')
        ->expected(1)
        ->take_all()
        ->check(CLI::IsMember({"ncut", "null", "excess", "kkm"}));
    command->add_flag("--sweep", options->sweep, "Rows for a grid of automatic-K rules and thresholds");
    command->add_flag("--no-baselines", options->noBaselines, "Skip the fixed-sigma rows");
    command->add_flag("--no-auto", options->noAuto, "Skip the automatic rows");
    command->add_flag("--verbose", options->verbose, "Print every splice's cuts");
    return [options](std::ostream& out, std::ostream&) { return runEvaluateSplices(*options, out); };
}

} // namespace motioncuts::cli
