// SPDX-License-Identifier: MIT
// `evaluate-splices`: segmentation quality on seeded splices of single-behaviour clips (a
// catalogue per data set), so that settings are chosen on data other than subject 86.
#include "evaluate_splices_command.h"

#include "core/engine/parameter_suggestion.h"
#include "core/engine/segmentation_engine.h"
#include "core/library/library_behaviours.h"
#include "core/eval/behaviour_splicer.h"
#include "core/eval/cut_evaluation.h"
#include "core/eval/frame_accuracy.h"
#include "core/eval/label_contingency.h"
#include "core/eval/sample_summary.h"
#include "core/eval/splice_catalogue.h"
#include "core/segment/behaviour_labels.h"
#include "core/segment/exact_ncut.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <ostream>
#include <random>

namespace motioncuts::cli {

namespace {

/// What one setting gave on one splice.
struct Outcome {
    std::vector<int> cuts;
    std::vector<int> labels; ///< per segment; empty: every segment its own
    int k = 0;               ///< segments chosen (automatic rows)
};

/// A row of the table: a setting run on every splice.
struct Row {
    std::string name;
    bool automaticK = false; ///< the setting chose K itself: report K - true K
    std::function<Outcome(SegmentationEngine&, const Clip&, int trueK)> run;
};

struct Scores {
    std::vector<std::vector<double>> f1; ///< per tolerance, per splice
    std::vector<double> ari, accuracy;
    std::vector<int> kError;
};

std::string fixed(double v)
{
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

/// Rows in order of first appearance, scores merged over data sets.
class Table {
public:
    explicit Table(size_t tolerances) : m_tolerances(tolerances) {}

    Scores& operator[](const std::string& name)
    {
        if (!m_scores.count(name)) {
            m_order.push_back(name);
            m_scores[name].f1.resize(m_tolerances);
        }
        return m_scores[name];
    }

    void merge(const Table& other)
    {
        for (const std::string& name : other.m_order) {
            Scores& s = (*this)[name];
            const Scores& o = other.m_scores.at(name);
            for (size_t t = 0; t < m_tolerances; ++t)
                s.f1[t].insert(s.f1[t].end(), o.f1[t].begin(), o.f1[t].end());
            s.ari.insert(s.ari.end(), o.ari.begin(), o.ari.end());
            s.accuracy.insert(s.accuracy.end(), o.accuracy.begin(), o.accuracy.end());
            s.kError.insert(s.kError.end(), o.kError.begin(), o.kError.end());
        }
    }

    void print(std::ostream& out, const std::string& title, const std::vector<double>& tolerances) const
    {
        out << "-- " << title << "\n  " << pad("setting", 56) << "   n";
        for (double t : tolerances)
            out << "  " << pad("F1@" + fixed(t) + "s", t == 1.0 ? 13 : 7);
        out << "    ARI   acc  |dK|  dK<0 dK=0 dK>0\n";
        for (const std::string& name : m_order) {
            const Scores& s = m_scores.at(name);
            char cell[64];
            out << "  " << pad(name, 56);
            std::snprintf(cell, sizeof cell, " %3zu", s.f1.front().size());
            out << cell;
            for (size_t t = 0; t < tolerances.size(); ++t) {
                const SampleSummary sum = SampleSummary::of(s.f1[t]);
                if (tolerances[t] == 1.0)
                    std::snprintf(cell, sizeof cell, "  %5.1f +- %4.1f", sum.mean, sum.halfWidth95);
                else
                    std::snprintf(cell, sizeof cell, "  %7.1f", sum.mean);
                out << cell;
            }
            std::snprintf(cell, sizeof cell, "  %5.2f %5.1f", SampleSummary::of(s.ari).mean,
                          100.0 * SampleSummary::of(s.accuracy).mean);
            out << cell;
            if (!s.kError.empty()) {
                double abs = 0.0;
                int under = 0, exact = 0, over = 0;
                for (int e : s.kError) {
                    abs += std::abs(e);
                    under += e < 0;
                    exact += e == 0;
                    over += e > 0;
                }
                std::snprintf(cell, sizeof cell, " %5.2f %5d %4d %4d", abs / double(s.kError.size()), under, exact, over);
                out << cell;
            }
            out << '\n';
        }
        // The automatic rows' K error, value by value.
        for (const std::string& name : m_order) {
            const Scores& s = m_scores.at(name);
            if (s.kError.empty())
                continue;
            std::map<int, int> histogram;
            for (int e : s.kError)
                ++histogram[e];
            out << "  K - true K, " << name << ":";
            for (const auto& [e, n] : histogram)
                out << ' ' << (e > 0 ? "+" : "") << e << " x" << n;
            out << '\n';
        }
    }

private:
    static std::string pad(const std::string& s, size_t width) { return s.size() >= width ? s : s + std::string(width - s.size(), ' '); }

    size_t m_tolerances;
    std::vector<std::string> m_order;
    std::map<std::string, Scores> m_scores;
};

using Objective = ExactNcutParams::Objective;

Objective objectiveFromName(const std::string& name)
{
    if (name == "null")
        return Objective::NullNormalizedCut;
    if (name == "excess")
        return Objective::ExcessCut;
    if (name == "kkm")
        return Objective::KernelKMeans;
    return Objective::NormalizedCut;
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

/// The working rows of source frame numbers `cuts` (each the first row at or after it).
std::vector<int> workingRows(const FeatureMatrix& features, const Clip& clip, const std::vector<int>& cuts)
{
    std::vector<int> rows;
    for (int cut : cuts) {
        const int source = cut - clip.motion.firstFrame;
        rows.push_back(int(std::lower_bound(features.sourceRows.begin(), features.sourceRows.end(), source)
                           - features.sourceRows.begin()));
    }
    return rows;
}

Outcome outcomeOf(const SegmentationResult& result) { return {result.cuts, result.labels, result.segmentCount()}; }

std::pair<int, int> countRange(const std::string& text, const char* option)
{
    const auto dash = text.find('-');
    try {
        const int low = std::stoi(text.substr(0, dash));
        return {low, dash == std::string::npos ? low : std::stoi(text.substr(dash + 1))};
    } catch (const std::exception&) {
        throw UsageError{std::string(option) + " takes M or A-B"};
    }
}

/// Every row of the table, in order: the default (with true and automatic K), its variants,
/// then the paper's method and Barbič et al.'s baselines.
std::vector<Row> tableRows(const EvaluateSplicesOptions& options)
{
    SegmentationParams base;
    base.minSegmentSeconds = options.segmentation.minSegmentSeconds;
    const std::vector<double> windows = options.windowSeconds.empty() ? std::vector<double>{base.featureWindowSeconds} : options.windowSeconds;
    const std::vector<double> sigmas = options.sigmaSeconds.empty() ? std::vector<double>{base.sigmaSeconds()} : options.sigmaSeconds;

    SuggestionOptions chosen;
    if (options.kRule == "separation")
        chosen.kRule = KRule::Separation;
    else if (options.kRule == "penalised")
        chosen.kRule = KRule::Penalised;
    chosen.kThreshold = options.kThreshold;
    if (!options.autoSigmas.empty())
        chosen.sigmaSeconds = options.autoSigmas;
    std::vector<std::pair<std::string, SuggestionOptions>> autos;
    if (!options.noAuto) {
        autos.emplace_back("auto sigma and K", chosen);
        if (options.sweep) {
            for (double t : {0.5, 0.75, 1.0, 1.5, 2.0, 3.0}) {
                SuggestionOptions o = chosen;
                o.kRule = KRule::Separation;
                o.kThreshold = t;
                autos.emplace_back("auto, separation >= " + fixed(t), o);
            }
            for (double t : {0.01, 0.02, 0.03, 0.05, 0.08, 0.12}) {
                SuggestionOptions o = chosen;
                o.kRule = KRule::Penalised;
                o.kThreshold = t;
                autos.emplace_back("auto, penalised " + fixed(t), o);
            }
        }
    }

    std::vector<Row> rows;
    const bool oneWindow = windows.size() == 1 && options.windowSeconds.empty();
    for (double window : windows) {
        const std::string prefix = oneWindow ? "default" : "window " + fixed(window) + " s";
        SegmentationParams p = base;
        p.featureWindowSeconds = window;
        for (double sigma : sigmas) {
            SegmentationParams q = p;
            q.sigmaFrames = sigma * q.workingFps;
            const std::string s = ", sigma " + fixed(sigma) + " s, K=truth";
            rows.push_back({prefix + s, false, [q](SegmentationEngine& engine, const Clip&, int k) {
                                SegmentationParams r = q;
                                r.k = k;
                                return outcomeOf(engine.run(r));
                            }});
            for (double threshold : options.mergeThresholds)
                rows.push_back({prefix + ", labels merged below " + fixed(threshold) + s, false,
                                [q, threshold](SegmentationEngine& engine, const Clip& clip, int k) {
                                    SegmentationParams r = q;
                                    r.k = k;
                                    Outcome o = outcomeOf(engine.run(r));
                                    const auto features = engine.features(r);
                                    BehaviourLabelParams labels;
                                    labels.mergeThreshold = threshold;
                                    o.labels = behaviourLabels(features->values, workingRows(*features, clip, o.cuts), labels);
                                    return o;
                                }});
            if (options.unrefined)
                rows.push_back({prefix + " unrefined" + s, false, [q](SegmentationEngine& engine, const Clip&, int k) {
                                    SegmentationParams r = q;
                                    r.k = k;
                                    r.refineCuts = false;
                                    return outcomeOf(engine.run(r));
                                }});
            for (const std::string& name : options.objectives)
                rows.push_back({prefix + ", exact " + name + s, false,
                                [q, objective = objectiveFromName(name)](SegmentationEngine& engine, const Clip& clip, int k) {
                                    SegmentationParams r = q;
                                    r.k = k;
                                    std::vector<int> cuts = exactCuts(engine, clip, r, objective);
                                    return Outcome{cuts, {}, k};
                                }});
        }
        // Not a structured binding: clang before 16 cannot capture one in a lambda.
        for (const bool refine : {true, false}) {
            if (!refine && !options.unrefined)
                continue;
            SegmentationParams a = p;
            a.refineCuts = refine;
            for (const auto& autoRow : autos)
                rows.push_back({prefix + (refine ? ", " : " unrefined, ") + autoRow.first, true,
                                [a, suggestion = autoRow.second](SegmentationEngine& engine, const Clip&, int) {
                                    SegmentationParams q = a;
                                    q.autoSigma = q.autoK = true;
                                    const ParameterSuggestion chosenParams = suggestParameters(engine, q, {}, suggestion);
                                    q.autoSigma = q.autoK = false;
                                    q.sigmaFrames = chosenParams.sigmaFrames;
                                    q.k = chosenParams.k;
                                    return outcomeOf(engine.run(q));
                                }});
        }
    }
    if (!options.noBaselines) {
        for (double sigma : sigmas)
            for (Method method : {Method::Spectral, Method::Exact}) {
                SegmentationParams q = base;
                q.method = method;
                q.featureSet = FeatureSet::RootDistances;
                q.sigmaFrames = sigma * q.workingFps;
                rows.push_back({std::string("paper features, ") + (method == Method::Spectral ? "spectral (paper)" : "exact")
                                    + ", sigma " + fixed(sigma) + " s, K=truth",
                                false, [q](SegmentationEngine& engine, const Clip&, int k) {
                                    SegmentationParams r = q;
                                    r.k = k;
                                    return outcomeOf(engine.run(r));
                                }});
            }
        for (Method method : {Method::Pca, Method::Ppca, Method::Gmm}) {
            SegmentationParams q = base;
            q.method = method;
            q.featureSet = FeatureSet::Quaternions;
            const bool automatic = method != Method::Gmm;
            rows.push_back({std::string(method == Method::Pca ? "PCA" : method == Method::Ppca ? "PPCA" : "GMM")
                                + " (Barbic et al.), " + (automatic ? "own K" : "K=truth"),
                            automatic, [q](SegmentationEngine& engine, const Clip&, int k) {
                                SegmentationParams r = q;
                                r.k = k;
                                return outcomeOf(engine.run(r));
                            }});
        }
    }
    return rows;
}

/// The ARI over a whole library of splices: every frame's library-wide label (segments cut at
/// cuts[c]) against the name of its behaviour (behaviours of one name are one class in every
/// splice).
double libraryAri(const std::vector<std::vector<int>>& cuts, const std::vector<std::vector<int>>& labels,
                  const std::vector<const GroundTruth*>& truths)
{
    std::map<std::string, int> classes;
    int labelCount = 0;
    for (size_t c = 0; c < truths.size(); ++c) {
        for (const GroundTruthSegment& s : truths[c]->segments)
            classes.emplace(s.label, int(classes.size()));
        for (int l : labels[c])
            labelCount = std::max(labelCount, l + 1);
    }
    Eigen::MatrixXd total = Eigen::MatrixXd::Zero(labelCount, int(classes.size()));
    for (size_t c = 0; c < truths.size(); ++c) {
        const Eigen::MatrixXd overlap = labelContingency(cuts[c], labels[c], *truths[c]);
        // labelContingency numbers this splice's classes in order of first appearance.
        std::map<std::string, int> local;
        for (const GroundTruthSegment& s : truths[c]->segments)
            local.emplace(s.label, int(local.size()));
        for (const auto& [name, column] : local)
            total.block(0, classes.at(name), overlap.rows(), 1) += overlap.col(column);
    }
    return adjustedRandIndex(total);
}

/// Behaviour labels across libraries: the data set's splices taken `size` at a time, each
/// library grouped at once (LibraryBehaviours::groupClips, as `motioncuts-cli library` does)
/// on the true cuts, at each merge threshold and with the true number of behaviours.
void printLibraryScores(const std::vector<std::shared_ptr<const Clip>>& clips, const std::vector<GroundTruth>& truths,
                        const EvaluateSplicesOptions& options, std::ostream& out)
{
    const size_t size = size_t(options.librarySize);
    std::vector<double> thresholds = options.libraryThresholds;
    std::vector<std::vector<double>> ari(thresholds.size() + 1);
    for (size_t first = 0; first + size <= clips.size(); first += size) {
        std::vector<std::shared_ptr<const Clip>> library(clips.begin() + long(first), clips.begin() + long(first + size));
        std::vector<std::vector<int>> cuts;
        std::vector<const GroundTruth*> truthOf;
        std::map<std::string, int> names;
        for (size_t c = first; c < first + size; ++c) {
            truthOf.push_back(&truths[c]);
            cuts.emplace_back();
            for (const GroundTruthCut& cut : truths[c].cuts)
                cuts.back().push_back(cut.frame);
            for (const GroundTruthSegment& s : truths[c].segments)
                names.emplace(s.label, 0);
        }
        for (size_t t = 0; t <= thresholds.size(); ++t) {
            BehaviourLabelParams labels;
            if (t < thresholds.size())
                labels.mergeThreshold = thresholds[t];
            else
                labels.behaviours = int(names.size());
            ari[t].push_back(libraryAri(cuts, LibraryBehaviours::groupClips(library, cuts, SegmentationParams{}, labels), truthOf));
        }
    }
    if (ari[0].empty())
        return;
    out << "   behaviour labels across libraries of " << size << " splices (" << ari[0].size()
        << " libraries, true cuts), mean ARI over libraries:\n";
    for (size_t t = 0; t <= thresholds.size(); ++t) {
        const SampleSummary summary = SampleSummary::of(ari[t]);
        char line[160];
        std::snprintf(line, sizeof line, "     %-40s %.3f +- %.3f\n",
                      t < thresholds.size() ? ("merged below " + fixed(thresholds[t])).c_str() : "true number of behaviours",
                      summary.mean, summary.halfWidth95);
        out << line;
    }
}

} // namespace

EvaluateSplicesOptions::EvaluateSplicesOptions()
    : minRunSeconds(BehaviourSpliceOptions{}.minRunSeconds)
    , maxTakeSeconds(BehaviourSpliceOptions{}.maxTakeSeconds)
    , fadeSeconds(SpliceOptions{}.crossFadeSeconds)
    , kThreshold(SuggestionOptions{}.kThreshold)
{
}

int runEvaluateSplices(const EvaluateSplicesOptions& options, std::ostream& out)
{
    if (options.catalogues.empty())
        throw UsageError{"evaluate-splices needs at least one catalogue (clip,skeleton,behaviour,reason CSV)"};
    const auto [minBehaviours, maxBehaviours] = countRange(options.behavioursPerSplice, "--behaviours");
    if (options.count < 1 || minBehaviours < 2 || maxBehaviours < minBehaviours)
        throw UsageError{"need --count >= 1 and --behaviours >= 2"};
    BehaviourSpliceOptions spliceOptions;
    spliceOptions.minBehaviours = minBehaviours;
    spliceOptions.maxBehaviours = maxBehaviours;
    spliceOptions.recurrence = options.recurrence;
    spliceOptions.minRunSeconds = options.minRunSeconds;
    spliceOptions.maxTakeSeconds = options.maxTakeSeconds;
    spliceOptions.splice.crossFadeSeconds = options.fadeSeconds;

    const std::vector<Row> rows = tableRows(options);
    Table all(options.tolerances.size());
    for (size_t setIndex = 0; setIndex < options.catalogues.size(); ++setIndex) {
        const SpliceCatalogue catalogue = SpliceCatalogue::read(options.catalogues[setIndex], options.root);
        const BehaviourSplicer splicer = BehaviourSplicer::fromCatalogue(catalogue, spliceOptions);
        out << "== " << catalogue.name << ": " << splicer.clipCount() << " clips of " << splicer.behaviourCount()
            << " behaviours\n";
        if (!splicer.canSplice()) {
            out << "   skipped: no skeleton has clips of " << minBehaviours << " behaviours\n";
            continue;
        }
        std::seed_seq seq{unsigned(options.seed), unsigned(setIndex)};
        std::mt19937 rng(seq);
        Table table(options.tolerances.size());
        double seconds = 0.0;
        std::vector<std::shared_ptr<const Clip>> clips;
        std::vector<GroundTruth> truths;
        for (int n = 0; n < options.count; ++n) {
            const BehaviourSplice splice = splicer.next(rng);
            const GroundTruth& truth = splice.truth;
            const int trueK = int(truth.segments.size());
            seconds += splice.clip.motion.durationSeconds();
            auto clip = std::make_shared<const Clip>(splice.clip);
            clips.push_back(clip);
            truths.push_back(truth);
            SegmentationEngine engine(clip);
            if (options.verbose)
                out << "   " << truth.trial << " (" << clip->motion.frameCount() << " frames, K " << trueK << ", "
                    << splice.sameBehaviourJunctions << " junctions inside behaviours)\n";
            for (const Row& row : rows) {
                const Outcome o = row.run(engine, *clip, trueK);
                Scores& s = table[row.name];
                for (size_t t = 0; t < options.tolerances.size(); ++t) {
                    EvaluationOptions eval;
                    eval.fps = clip->motion.fps;
                    eval.toleranceSeconds = options.tolerances[t];
                    s.f1[t].push_back(evaluateCuts(o.cuts, truth, eval).f1);
                }
                std::vector<int> labels = o.labels;
                if (labels.size() != o.cuts.size() + 1) {
                    labels.resize(o.cuts.size() + 1);
                    for (size_t i = 0; i < labels.size(); ++i)
                        labels[i] = int(i);
                }
                s.ari.push_back(adjustedRandIndex(o.cuts, labels, truth));
                s.accuracy.push_back(frameAccuracy(o.cuts, labels, truth));
                if (row.automaticK)
                    s.kError.push_back(int(o.cuts.size()) + 1 - trueK);
                if (options.verbose) {
                    out << "     " << row.name << ":";
                    for (int c : o.cuts)
                        out << ' ' << c;
                    out << " (true:";
                    for (const GroundTruthCut& c : truth.cuts)
                        out << ' ' << c.frame;
                    out << ")\n";
                }
            }
        }
        char title[160];
        std::snprintf(title, sizeof title, "%s: %d splices of %d-%d behaviours (%.0f s of motion, seed %d), mean over splices",
                      catalogue.name.c_str(), options.count, minBehaviours, maxBehaviours, seconds, options.seed);
        table.print(out, title, options.tolerances);
        if (options.librarySize > 0)
            printLibraryScores(clips, truths, options, out);
        all.merge(table);
    }
    if (options.catalogues.size() > 1)
        all.print(out, "all data sets", options.tolerances);
    return ExitOk;
}

CommandAction addEvaluateSplicesCommand(CLI::App& app)
{
    auto options = std::make_shared<EvaluateSplicesOptions>();
    CLI::App* command = app.add_subcommand(
        "evaluate-splices",
        "Score segmentations on seeded splices of single-behaviour clips (cuts where the behaviour changes)");
    command->add_option("catalogues", options->catalogues, "Catalogues (CSV: clip,skeleton,behaviour,reason), one data set each")
        ->required()
        ->check(CLI::ExistingFile);
    command->add_option("--root", options->root, "Folder the catalogues' clip paths are relative to")
        ->capture_default_str()
        ->check(CLI::ExistingDirectory);
    command->add_option("--seed", options->seed, "Random seed of the splices")->capture_default_str();
    command->add_option("--count", options->count, "Splices per data set")->capture_default_str()->check(CLI::PositiveNumber);
    command->add_option("--behaviours", options->behavioursPerSplice, "Behaviours per splice: M, or A-B for a random count")
        ->capture_default_str();
    command->add_option("--recurrence", options->recurrence, "Chance that a run repeats an earlier behaviour")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 1.0));
    command->add_option("--library", options->librarySize,
                        "Also group the splices N at a time as one library each (true cuts) and score the labels")
        ->check(CLI::PositiveNumber);
    command->add_option("--library-thresholds", options->libraryThresholds, "Comma list of the library rows' merge thresholds")
        ->delimiter(',')
        ->capture_default_str();
    command->add_option("--merge-threshold", options->mergeThresholds,
                        "Comma list of behaviour-label merge thresholds: a row of the default's labels for each")
        ->delimiter(',')
        ->expected(1)
        ->take_all()
        ->check(CLI::NonNegativeNumber);
    command->add_option("--min-run", options->minRunSeconds, "Takes of one behaviour are glued to at least this many seconds")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    command->add_option("--max-take", options->maxTakeSeconds, "A longer take gives a random excerpt this many seconds long")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    command->add_option("--fade", options->fadeSeconds, "Cross-fade at each junction, in seconds")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    command->add_option("--tolerance", options->tolerances, "Comma list of F1 tolerances in seconds, one column each")
        ->delimiter(',')
        ->expected(1)
        ->take_all()
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    // Lists, unlike segment's single --window and --sigma-seconds: one row group per value.
    command->add_option("--window", options->windowSeconds, "Comma list of feature windows in seconds, one row group each")
        ->delimiter(',')
        ->expected(1)
        ->take_all();
    command->add_option("--sigma-seconds", options->sigmaSeconds, "Comma list of the fixed-sigma rows' sigmas, in seconds")
        ->delimiter(',')
        ->expected(1)
        ->take_all();
    options->segmentation.addMinSegment(*command);
    command->add_option("--k-rule", options->kRule, "Rule of automatic K (default: penalised)")
        ->check(CLI::IsMember({"separation", "penalised"}));
    command->add_option("--k-threshold", options->kThreshold, "Threshold of the automatic-K rule")->capture_default_str();
    command->add_option("--auto-sigmas", options->autoSigmas, "Comma list of automatic sigma's candidates, in seconds")
        ->delimiter(',')
        ->expected(1)
        ->take_all();
    command->add_option("--objective", options->objectives,
                        "Comma list of DP objectives (ncut, null, excess, kkm): extra exact rows for each")
        ->delimiter(',')
        ->expected(1)
        ->take_all()
        ->check(CLI::IsMember({"ncut", "null", "excess", "kkm"}));
    command->add_flag("--sweep", options->sweep, "Rows for a grid of automatic-K rules and thresholds");
    command->add_flag("--unrefined", options->unrefined, "Rows for the default without cut refinement (true and automatic K)");
    command->add_flag("--no-baselines", options->noBaselines, "Skip the paper's method and Barbic et al.'s baselines");
    command->add_flag("--no-auto", options->noAuto, "Skip the automatic-K rows");
    command->add_flag("--verbose", options->verbose, "Print every splice's cuts");
    return [options](std::ostream& out, std::ostream&) { return runEvaluateSplices(*options, out); };
}

} // namespace motioncuts::cli
