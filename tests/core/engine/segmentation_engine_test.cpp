// SPDX-License-Identifier: MIT
#include "core/engine/segmentation_engine.h"

#include "core/skeleton/acclaim_skeleton.h"

#include "core/engine/memory_estimate.h"
#include "core/features/feature_extractor.h"
#include "core/graph/frame_similarity.h"
#include "core/graph/motion_similarity_graph.h"
#include "core/io/clip_loader.h"
#include "core/segment/behaviour_labels.h"
#include "core/segment/exact_ncut.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

namespace motioncuts {
namespace {

constexpr Method kAllMethods[] = {Method::Spectral, Method::Exact, Method::Pca, Method::Ppca, Method::Gmm};
constexpr FeatureSet kAllFeatureSets[] = {FeatureSet::RootDistances, FeatureSet::JointAngles, FeatureSet::Quaternions,
                                          FeatureSet::Windowed};

/// A root, two limbs and a tip on the upper limb (13 channels). `moving`: behaviour b (a new one every
/// `framesPerBehaviour` frames) swings the limbs at its own amplitude and rate; otherwise
/// every frame is the same pose.
std::shared_ptr<Clip> makeClip(int frames, double fps, bool moving = true, int framesPerBehaviour = 90)
{
    auto clip = std::make_shared<Clip>();
    AcclaimSkeleton acclaim;
    acclaim.lengthScale = 0.0254; // one metre per file unit
    std::vector<AcclaimBoneDefinition> bones(4);
    bones[0].name = "root";
    bones[0].dofs = {Channel::TX, Channel::TY, Channel::TZ, Channel::RX, Channel::RY, Channel::RZ};
    bones[1].name = "upper";
    bones[1].bone.id = 1;
    bones[1].parent = 0;
    bones[1].bone.direction = {0.0, 1.0, 0.0};
    bones[1].bone.length = 0.5;
    bones[1].dofs = {Channel::RX, Channel::RY, Channel::RZ};
    bones[2] = bones[1];
    bones[2].name = "lower";
    bones[2].bone.id = 2;
    bones[2].bone.direction = {0.0, -1.0, 0.0};
    bones[2].dofs = {Channel::RX, Channel::RZ};
    bones[3] = bones[1];
    bones[3].name = "tip";
    bones[3].bone.id = 3;
    bones[3].parent = 1;
    bones[3].bone.direction = {1.0, 0.0, 0.0};
    bones[3].bone.length = 0.3;
    bones[3].dofs = {Channel::RX, Channel::RZ};
    clip->skeleton = skeletonFromAcclaim("", acclaim, std::move(bones));
    const Skeleton& s = clip->skeleton;

    Motion& m = clip->motion;
    m.firstFrame = 1;
    m.fps = fps;
    m.channelCount = s.channelCount();
    m.values.assign(size_t(frames) * size_t(m.channelCount), 0.0);
    for (int f = 0; f < frames && moving; ++f) {
        const int b = f / framesPerBehaviour;
        const double t = f / fps;
        const double amplitude = 15.0 + 25.0 * (b % 3);
        const double rate = 0.5 + 0.75 * (b % 2);
        double* row = m.values.data() + size_t(f) * size_t(m.channelCount);
        row[1] = 1.0;                                                       // root height
        row[6] = amplitude * std::sin(2.0 * std::numbers::pi * rate * t);   // upper.rx
        row[8] = 10.0 * (b % 4);                                            // upper.rz: posture
        row[9] = amplitude * std::cos(2.0 * std::numbers::pi * rate * t);   // lower.rx
        row[10] = 5.0 * std::sin(0.37 * f);                                 // lower.rz: a little jitter
        row[11] = 20.0 * (b % 3) + 10.0 * std::sin(2.0 * std::numbers::pi * rate * t); // tip.rx: bends the chain
        row[12] = 3.0 * std::cos(0.53 * f);                                 // tip.rz
    }
    return clip;
}

std::shared_ptr<const Clip> demoClip()
{
    static const std::shared_ptr<const Clip> clip = std::make_shared<const Clip>(
        loadClip((test::demoDataDir() / "demo.amc").string(), (test::demoDataDir() / "demo.asf").string()));
    return clip;
}

/// The invariants every result must satisfy, whatever the input.
void expectWellFormed(const SegmentationResult& r, const Clip& clip, const std::string& what)
{
    const int first = clip.motion.firstFrame;
    const int end = first + clip.motion.frameCount();
    for (size_t c = 0; c < r.cuts.size(); ++c) {
        EXPECT_GT(r.cuts[c], c ? r.cuts[c - 1] : first) << what << ": cut " << c;
        EXPECT_LT(r.cuts[c], end) << what << ": cut " << c;
    }
    EXPECT_EQ(r.labels.size(), r.cuts.size() + 1) << what;
    EXPECT_TRUE(std::isfinite(r.ncutValue)) << what << ": Ncut " << r.ncutValue;
    EXPECT_GE(r.ncutValue, 0.0) << what;
}

bool anyWarningContains(const SegmentationResult& r, const std::string& text)
{
    for (const std::string& w : r.warnings)
        if (w.find(text) != std::string::npos)
            return true;
    return false;
}

/// Runs `params` and returns the std::invalid_argument message ("" when nothing was thrown).
std::string refusal(SegmentationEngine& engine, const SegmentationParams& params)
{
    try {
        engine.run(params);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

long peakRssKilobytes()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss;
}

// --- K against the clip's length ------------------------------------------------------------

TEST(SegmentationEngine, ClipShorterThanKMinimumSegmentsIsRefused)
{
    SegmentationEngine engine(makeClip(60, 30.0)); // 2 s at 30 fps
    for (Method method : {Method::Exact, Method::Spectral}) {
        SegmentationParams params;
        params.method = method;
        params.k = 3; // three segments of at least 1 s
        const std::string message = refusal(engine, params);
        EXPECT_NE(message.find("do not fit"), std::string::npos) << methodName(method) << ": " << message;
        EXPECT_NE(message.find("lower K"), std::string::npos) << message;
        params.k = 2; // two of 1 s fit exactly
        const SegmentationResult r = engine.run(params);
        expectWellFormed(r, engine.clip(), "K 2 on 2 s");
    }
}

TEST(SegmentationEngine, KLargerThanTheFrameCountIsRefused)
{
    SegmentationEngine engine(makeClip(10, 30.0));
    for (Method method : {Method::Exact, Method::Spectral, Method::Gmm}) {
        SegmentationParams params;
        params.method = method;
        params.minSegmentSeconds = 0.0;
        params.k = 11;
        const std::string message = refusal(engine, params);
        EXPECT_NE(message.find("more than the clip's 10 working frames"), std::string::npos)
            << methodName(method) << ": " << message;
        params.k = 10; // one frame per segment is the most there can be
        expectWellFormed(engine.run(params), engine.clip(), std::string(methodName(method)) + " K = N");
    }
    // The online baselines take no K: a large one is no error.
    SegmentationParams params;
    params.method = Method::Pca;
    params.k = 50;
    const SegmentationResult r = engine.run(params);
    expectWellFormed(r, engine.clip(), "pca");
    EXPECT_TRUE(r.cuts.empty()) << "10 frames are too few for PCA's model window";
}

TEST(SegmentationEngine, KOneGivesOneSegmentWithNcutZero)
{
    SegmentationEngine engine(makeClip(300, 30.0));
    for (Method method : {Method::Exact, Method::Spectral, Method::Gmm}) {
        SegmentationParams params;
        params.method = method;
        params.k = 1;
        const SegmentationResult r = engine.run(params);
        EXPECT_EQ(r.status, SegmentationStatus::Ok) << methodName(method);
        EXPECT_TRUE(r.cuts.empty()) << methodName(method);
        EXPECT_EQ(r.labels.size(), 1u) << methodName(method);
        EXPECT_EQ(r.ncutValue, 0.0) << methodName(method);
    }
}

TEST(SegmentationEngine, KOneFitsEvenAClipShorterThanTheMinimumSegment)
{
    SegmentationEngine engine(makeClip(12, 30.0)); // 0.4 s < minSegmentSeconds
    SegmentationParams params;
    params.featureSet = FeatureSet::JointAngles; // (a 2 s window would make all 12 frames alike)
    params.k = 1;
    const SegmentationResult r = engine.run(params);
    EXPECT_EQ(r.status, SegmentationStatus::Ok);
    EXPECT_TRUE(r.cuts.empty());
    EXPECT_EQ(r.ncutValue, 0.0);
}

// --- sigma at the extremes ------------------------------------------------------------------

TEST(SegmentationEngine, SigmaNearZeroLeavesNoEdgesAndIsDegenerate)
{
    SegmentationEngine engine(makeClip(300, 30.0));
    for (Method method : {Method::Exact, Method::Spectral}) {
        SegmentationParams params;
        params.method = method;
        params.sigmaFrames = 1e-6;
        params.k = 3;
        const SegmentationResult r = engine.run(params);
        EXPECT_EQ(r.status, SegmentationStatus::Degenerate) << methodName(method);
        EXPECT_TRUE(anyWarningContains(r, "raise sigma")) << methodName(method);
        EXPECT_TRUE(r.cuts.empty()) << methodName(method);
        expectWellFormed(r, engine.clip(), "sigma 1e-6");
    }
    // A baseline ignores sigma; its cuts stand, the Ncut on the edgeless graph is finite.
    SegmentationParams params;
    params.method = Method::Gmm;
    params.sigmaFrames = 1e-6;
    params.k = 3;
    const SegmentationResult r = engine.run(params);
    expectWellFormed(r, engine.clip(), "gmm sigma 1e-6");
    EXPECT_TRUE(anyWarningContains(r, "raise sigma"));
}

TEST(SegmentationEngine, HugeSigmaUsesTheFullBand)
{
    SegmentationEngine engine(makeClip(300, 30.0));
    for (Method method : {Method::Exact, Method::Spectral}) {
        SegmentationParams params;
        params.method = method;
        params.sigmaFrames = 1e9;
        params.k = 3;
        const SegmentationResult r = engine.run(params);
        EXPECT_NE(r.status, SegmentationStatus::Degenerate) << methodName(method);
        expectWellFormed(r, engine.clip(), "sigma 1e9");
        EXPECT_FALSE(r.cuts.empty()) << methodName(method) << ": three behaviours, K 3";
        EXPECT_EQ(engine.graph(params)->bandwidth(), 299);
    }
}

// --- inputs without structure ---------------------------------------------------------------

TEST(SegmentationEngine, IdenticalFramesAreDegenerateWithoutCuts)
{
    SegmentationEngine engine(makeClip(300, 30.0, /*moving=*/false));
    for (FeatureSet set : kAllFeatureSets)
        for (Method method : kAllMethods) {
            SegmentationParams params;
            params.method = method;
            params.featureSet = set;
            params.k = 3;
            const std::string what = std::string(methodName(method)) + "/" + std::string(featureSetName(set));
            const SegmentationResult r = engine.run(params);
            EXPECT_EQ(r.status, SegmentationStatus::Degenerate) << what;
            EXPECT_TRUE(anyWarningContains(r, "same features")) << what;
            EXPECT_TRUE(r.cuts.empty()) << what;
            expectWellFormed(r, engine.clip(), what);
        }
    SegmentationParams automatic;
    automatic.autoSigma = automatic.autoK = true;
    const SegmentationResult r = engine.run(automatic);
    EXPECT_EQ(r.status, SegmentationStatus::Degenerate);
    EXPECT_EQ(r.params.k, 1);
    EXPECT_TRUE(std::isfinite(r.params.sigmaFrames) && r.params.sigmaFrames > 0.0);
}

TEST(SegmentationEngine, SingleFrameClip)
{
    SegmentationEngine engine(makeClip(1, 30.0));
    for (Method method : kAllMethods) {
        SegmentationParams params;
        params.method = method;
        params.k = 1;
        const SegmentationResult r = engine.run(params);
        EXPECT_EQ(r.status, SegmentationStatus::Degenerate) << methodName(method);
        expectWellFormed(r, engine.clip(), std::string(methodName(method)));
        EXPECT_TRUE(r.cuts.empty());
    }
    SegmentationParams params;
    params.k = 2;
    EXPECT_NE(refusal(engine, params).find("more than the clip's 1 working frames"), std::string::npos);
}

TEST(SegmentationEngine, TwoFrameClip)
{
    SegmentationEngine engine(makeClip(2, 30.0));
    SegmentationParams params;
    params.k = 2;
    EXPECT_NE(refusal(engine, params).find("do not fit"), std::string::npos) << "two 1 s segments in 2 frames";
    params.minSegmentSeconds = 0.0;
    // Joint angles: the windowed set summarises both frames by one window, making them equal.
    params.featureSet = FeatureSet::JointAngles;
    for (Method method : {Method::Exact, Method::Spectral}) {
        params.method = method;
        const SegmentationResult r = engine.run(params);
        expectWellFormed(r, engine.clip(), std::string(methodName(method)));
        if (method == Method::Exact) { // the only 2-segment partition
            EXPECT_EQ(r.cuts, std::vector<int>{2});
        }
    }
    for (Method method : kAllMethods) {
        params.method = method;
        params.k = 1;
        const SegmentationResult r = engine.run(params);
        expectWellFormed(r, engine.clip(), std::string(methodName(method)) + " K 1");
        EXPECT_TRUE(r.cuts.empty()) << methodName(method);
    }
}

// --- every method on every feature set of the demo clip -------------------------------------

TEST(SegmentationEngine, EveryMethodAndFeatureSetOnTheDemoClip)
{
    for (FeatureSet set : kAllFeatureSets) {
        SegmentationEngine engine(demoClip());
        for (Method method : kAllMethods) {
            SegmentationParams params;
            params.method = method;
            params.featureSet = set;
            params.k = 6;
            const std::string what = std::string(methodName(method)) + "/" + std::string(featureSetName(set));
            const SegmentationResult r = engine.run(params);
            EXPECT_NE(r.status, SegmentationStatus::Cancelled) << what;
            EXPECT_NE(r.status, SegmentationStatus::Degenerate) << what;
            expectWellFormed(r, engine.clip(), what);
            if (method == Method::Exact) {
                EXPECT_EQ(r.cuts.size(), 5u) << what;
            }
        }
    }
}

// --- cancellation ---------------------------------------------------------------------------

TEST(SegmentationEngine, CancelledAtOnceReturnsCancelledAndStopsCalling)
{
    for (Method method : kAllMethods) {
        SegmentationEngine engine(demoClip());
        SegmentationParams params;
        params.method = method;
        int calls = 0;
        const SegmentationResult r = engine.run(params, [&](double) {
            ++calls;
            return false;
        });
        EXPECT_EQ(r.status, SegmentationStatus::Cancelled) << methodName(method);
        EXPECT_TRUE(r.cuts.empty());
        EXPECT_TRUE(r.labels.empty());
        EXPECT_EQ(calls, 1) << methodName(method) << ": no more work after the first 'stop'";
    }
}

TEST(SegmentationEngine, CancelledMidwayLeavesTheCacheUsable)
{
    for (Method method : {Method::Exact, Method::Spectral, Method::Gmm}) {
        SegmentationParams params;
        params.method = method;
        params.k = 6;
        SegmentationEngine engine(demoClip());
        int callsAfterStop = 0;
        bool stopped = false;
        const SegmentationResult cancelled = engine.run(params, [&](double fraction) {
            if (stopped)
                ++callsAfterStop;
            stopped = stopped || fraction > 0.5;
            return !stopped;
        });
        EXPECT_EQ(cancelled.status, SegmentationStatus::Cancelled) << methodName(method);
        EXPECT_TRUE(cancelled.cuts.empty());
        EXPECT_EQ(callsAfterStop, 0) << methodName(method);

        const SegmentationResult again = engine.run(params);
        SegmentationEngine fresh(demoClip());
        const SegmentationResult reference = fresh.run(params);
        EXPECT_EQ(again.status, reference.status) << methodName(method);
        EXPECT_EQ(again.cuts, reference.cuts) << methodName(method);
        EXPECT_DOUBLE_EQ(again.ncutValue, reference.ncutValue) << methodName(method);
    }
}

// --- automatic parameters on short clips ----------------------------------------------------

TEST(SegmentationEngine, AutomaticSigmaAndKOnAShortClip)
{
    SegmentationEngine engine(makeClip(180, 30.0)); // 6 s, two behaviours of 3 s
    SegmentationParams params;
    params.autoSigma = params.autoK = true;
    const SegmentationResult r = engine.run(params);
    EXPECT_EQ(r.status, SegmentationStatus::Ok);
    expectWellFormed(r, engine.clip(), "auto on 6 s");
    EXPECT_GE(r.params.k, 1);
    EXPECT_LE(r.params.k, 6) << "at most 6 segments of 1 s";
    EXPECT_TRUE(std::isfinite(r.params.sigmaFrames) && r.params.sigmaFrames > 0.0);
    EXPECT_TRUE(r.params.autoSigma && r.params.autoK) << "the request's flags are kept";
}

TEST(SegmentationEngine, AutomaticKOnAClipShorterThanTwoSegmentsIsOne)
{
    SegmentationEngine engine(makeClip(45, 30.0)); // 1.5 s: room for one segment of 1 s
    for (bool autoSigma : {false, true}) {
        SegmentationParams params;
        params.autoK = true;
        params.autoSigma = autoSigma;
        const SegmentationResult r = engine.run(params);
        EXPECT_EQ(r.params.k, 1);
        EXPECT_TRUE(r.cuts.empty());
        EXPECT_TRUE(anyWarningContains(r, "too short")) << "autoSigma " << autoSigma;
        expectWellFormed(r, engine.clip(), "auto K on 1.5 s");
    }
    SegmentationEngine tiny(makeClip(15, 30.0)); // 0.5 s, shorter than one minimum segment
    SegmentationParams params;
    params.autoK = params.autoSigma = true;
    const SegmentationResult r = tiny.run(params);
    EXPECT_EQ(r.params.k, 1);
    EXPECT_TRUE(std::isfinite(r.params.sigmaFrames) && r.params.sigmaFrames > 0.0);
    expectWellFormed(r, tiny.clip(), "auto on 0.5 s");
}

// --- the engine is the core pipeline --------------------------------------------------------

TEST(SegmentationEngine, EqualsDirectCoreCalls)
{
    const auto clip = demoClip();
    SegmentationParams params;
    params.method = Method::Exact;
    params.featureSet = FeatureSet::RootDistances;
    params.sigmaFrames = 90.0;
    params.k = 6;
    SegmentationEngine engine(clip);
    const SegmentationResult r = engine.run(params);

    FeatureOptions options;
    options.workingFps = params.workingFps;
    options.windowSeconds = params.featureWindowSeconds;
    const FeatureMatrix features = FeatureExtractor::extract(*clip, params.featureSet, options);
    const int band = MotionSimilarityGraph::bandFor(params.sigmaFrames, 1e-4, features.frameCount());
    const FrameSimilarity similarity = FrameSimilarity::compute(features.values, band);
    const BandedMatrix W = MotionSimilarityGraph::build(similarity, params.sigmaFrames, 1e-4);
    ExactNcutParams solver;
    solver.minSegmentFrames = int(std::lround(params.minSegmentSeconds * features.fps));
    const Segmentation direct = ExactNcut::segment(W, params.k, solver);

    ASSERT_EQ(r.cuts.size(), direct.cuts.size());
    for (size_t c = 0; c < direct.cuts.size(); ++c)
        EXPECT_EQ(r.cuts[c], clip->motion.frameNumber(features.sourceRows[size_t(direct.cuts[c])]));
    // Labels name behaviours, not segments: the segments grouped on the same features.
    EXPECT_EQ(r.labels, behaviourLabels(features.values, direct.cuts));
    EXPECT_DOUBLE_EQ(r.ncutValue, direct.ncutValue);
}

TEST(SegmentationEngine, RefinedCutsAreTheWindowRestrictedOptimumOnTheHalfWindowGraph)
{
    const auto clip = demoClip();
    SegmentationParams params; // windowed features, exact Ncut, refinement on
    params.sigmaFrames = 90.0;
    params.k = 5;
    SegmentationEngine engine(clip);
    SegmentationParams coarseOnly = params;
    coarseOnly.refineCuts = false;
    const SegmentationResult coarse = engine.run(coarseOnly);
    const SegmentationResult refined = engine.run(params);
    ASSERT_EQ(coarse.cuts.size(), 4u);
    ASSERT_EQ(refined.cuts.size(), coarse.cuts.size());

    // The same problem by hand: the exact Ncut on the graph of the windowed features over
    // half the window (on their principal axes, 99 % of the variance, at most 48), every cut
    // within one (whole) feature window of the coarse cut (working frames).
    FeatureOptions options;
    options.workingFps = params.workingFps;
    options.windowSeconds = 0.5 * params.featureWindowSeconds;
    options.reducedEnergy = 0.99;
    options.maxReducedDimension = 48;
    const FeatureMatrix fine = FeatureExtractor::extract(*clip, FeatureSet::Windowed, options);
    const int band = MotionSimilarityGraph::bandFor(params.sigmaFrames, 1e-4, fine.frameCount());
    const BandedMatrix W = MotionSimilarityGraph::build(FrameSimilarity::compute(fine.values, band), params.sigmaFrames);
    std::vector<int> rowOfFrame(std::size_t(clip->motion.frameCount()) + 1, -1);
    for (int r = 0; r < fine.frameCount(); ++r)
        rowOfFrame[std::size_t(fine.sourceRows[std::size_t(r)])] = r;
    const int radius = int(std::lround(params.featureWindowSeconds * fine.fps));
    ExactNcutParams solver;
    solver.minSegmentFrames = int(std::lround(params.minSegmentSeconds * fine.fps));
    for (int cut : coarse.cuts) {
        const int row = rowOfFrame[std::size_t(cut - clip->motion.firstFrame)];
        ASSERT_GE(row, 0);
        solver.cutWindows.emplace_back(std::max(1, row - radius), std::min(fine.frameCount() - 1, row + radius));
    }
    const Segmentation direct = ExactNcut::segment(W, params.k, solver);
    ASSERT_EQ(direct.cuts.size(), refined.cuts.size());
    for (std::size_t c = 0; c < direct.cuts.size(); ++c) {
        EXPECT_EQ(refined.cuts[c], clip->motion.frameNumber(fine.sourceRows[std::size_t(direct.cuts[c])])) << c;
        EXPECT_LE(std::abs(refined.cuts[c] - coarse.cuts[c]), params.featureWindowSeconds * clip->motion.fps + 4) << c;
    }
    // The reported Ncut is that of the refined cuts on the windowed graph the user sees.
    EXPECT_GE(refined.ncutValue, coarse.ncutValue - 1e-9);
}

TEST(SegmentationEngine, ProgressOfARefinedRunNeverGoesBack)
{
    SegmentationEngine engine(demoClip());
    SegmentationParams params; // windowed, exact, refined
    params.sigmaFrames = 90.0;
    params.k = 5;
    std::vector<double> reported;
    const SegmentationResult r = engine.run(params, [&](double f) {
        reported.push_back(f);
        return true;
    });
    ASSERT_EQ(r.status, SegmentationStatus::Ok);
    ASSERT_FALSE(reported.empty());
    for (std::size_t i = 1; i < reported.size(); ++i)
        EXPECT_GE(reported[i], reported[i - 1]) << "report " << i;
    EXPECT_LE(reported.back(), 1.0);
}

TEST(SegmentationEngine, CachedRunsEqualFreshRunsWhateverTheOrderOfSigmas)
{
    // 60 s at 30 fps: the bands of these sigmas are narrower than the clip, so w's
    // median bandwidth differs per sigma and a cached w must not leak into another sigma.
    const auto clip = makeClip(1800, 30.0, true, 300);
    SegmentationEngine cached(clip);
    for (double sigma : {30.0, 90.0, 45.0, 30.0, 150.0}) {
        SegmentationParams params;
        params.sigmaFrames = sigma;
        params.k = 6;
        const SegmentationResult r = cached.run(params);
        const SegmentationResult fresh = SegmentationEngine(clip).run(params);
        const SegmentationResult oneShot = SegmentationEngine(clip, SegmentationEngine::Caching::OneShot).run(params);
        EXPECT_EQ(r.cuts, fresh.cuts) << "sigma " << sigma;
        EXPECT_EQ(r.cuts, oneShot.cuts) << "sigma " << sigma;
        EXPECT_EQ(r.labels, fresh.labels) << "sigma " << sigma;
        EXPECT_DOUBLE_EQ(r.ncutValue, fresh.ncutValue) << "sigma " << sigma;
        // A one-shot run frees W before refining, keeping what the refined cuts' Ncut on W needs: the same bits.
        EXPECT_EQ(r.ncutValue, oneShot.ncutValue) << "sigma " << sigma;
        const std::vector<float> curve = cached.neighbourSimilarity(params);
        EXPECT_EQ(curve, SegmentationEngine(clip).neighbourSimilarity(params)) << "sigma " << sigma;
        EXPECT_EQ(curve, SegmentationEngine(clip, SegmentationEngine::Caching::OneShot).neighbourSimilarity(params));
    }
}

TEST(SegmentationEngine, ReusedLabelsAreThoseOfTheCutsTheFeaturesAndTheBehaviourCount)
{
    // The engine keeps the last run's labels; every run must still get the labels a fresh
    // engine gives, whether the cuts, the behaviour count or the features changed or not.
    const auto clip = makeClip(1800, 30.0, true, 300);
    SegmentationEngine cached(clip);
    SegmentationParams params;
    params.sigmaFrames = 90.0;
    params.k = 6;
    std::vector<SegmentationParams> sequence;
    for (double sigma : {90.0, 89.0, 88.0}) // nearby sigmas: the same cuts, labels reused
        sequence.push_back(params), sequence.back().sigmaFrames = sigma;
    sequence.push_back(params), sequence.back().behaviours = 2; // same cuts, other grouping
    sequence.push_back(params), sequence.back().k = 4;          // other cuts
    sequence.push_back(params), sequence.back().featureSet = FeatureSet::JointAngles;
    sequence.push_back(params);
    bool sawSameCuts = false, sawOtherGrouping = false;
    std::vector<int> previousCuts, previousLabels;
    for (size_t i = 0; i < sequence.size(); ++i) {
        const SegmentationResult r = cached.run(sequence[i]);
        const SegmentationResult fresh = SegmentationEngine(clip).run(sequence[i]);
        ASSERT_EQ(r.cuts, fresh.cuts) << "run " << i;
        EXPECT_EQ(r.labels, fresh.labels) << "run " << i;
        if (i > 0 && r.cuts == previousCuts) {
            sawSameCuts = true;
            sawOtherGrouping |= r.labels != previousLabels;
        }
        previousCuts = r.cuts;
        previousLabels = r.labels;
    }
    EXPECT_TRUE(sawSameCuts) << "no two consecutive runs kept their cuts: the reuse was not exercised";
    EXPECT_TRUE(sawOtherGrouping) << "behaviours = 2 on the same cuts should regroup them";
}

// --- memory budget --------------------------------------------------------------------------

constexpr int kHourAt120Fps = 432000;

TEST(SegmentationEngine, AnHourAt120FpsWithSigma600IsRefusedBeforeAllocating)
{
    const auto clip = makeClip(kHourAt120Fps, 120.0, true, 120 * 60); // ~36 MB of channels
    SegmentationEngine engine(clip);
    SegmentationParams params;
    params.workingFps = 120.0;
    params.sigmaFrames = 600.0;

    const MemoryEstimate estimate = estimateSegmentationMemory(*clip, params);
    EXPECT_EQ(estimate.workingFrames, kHourAt120Fps);
    EXPECT_EQ(estimate.band, 5527); // ceil(600 ln 1e4)
    EXPECT_GE(estimate.similarityBytes, size_t(kHourAt120Fps) * 5528 * sizeof(float));
    EXPECT_GT(estimate.totalBytes(), params.memoryBudgetBytes);

    const long before = peakRssKilobytes();
    const std::string message = refusal(engine, params);
    const long grownKilobytes = peakRssKilobytes() - before;
    EXPECT_NE(message.find("needs about"), std::string::npos) << message;
    EXPECT_NE(message.find("GB for 432000 working frames and a band of 5527"), std::string::npos) << message;
    EXPECT_NE(message.find("lower sigma or the working rate"), std::string::npos) << message;
    // The band alone would be 9.5 GB; nothing of the sort may have been touched.
    EXPECT_LT(grownKilobytes, 64 * 1024) << "peak RSS grew by " << grownKilobytes << " kB";

    // The graph entry point refuses too (after the small features, before the band).
    params.featureSet = FeatureSet::RootDistances;
    EXPECT_THROW(engine.graph(params), std::invalid_argument);
}

TEST(SegmentationEngine, AnHourAt30FpsWithSmallSigmaFitsAndRuns)
{
    // Decision: at the paper's 30 fps an hour is 108,000 working frames; sigma 1 s (30 frames)
    // gives a band of 277, about 120 MB per band matrix: within the default budget, so it runs.
    const auto clip = makeClip(kHourAt120Fps, 120.0, true, 120 * 60);
    SegmentationParams params;
    params.featureSet = FeatureSet::RootDistances;
    params.sigmaFrames = 30.0;
    params.k = 4;
    const MemoryEstimate estimate = estimateSegmentationMemory(*clip, params);
    EXPECT_EQ(estimate.workingFrames, kHourAt120Fps / 4);
    EXPECT_LT(estimate.totalBytes(), size_t(512) << 20);

    SegmentationEngine engine(clip);
    const SegmentationResult r = engine.run(params);
    EXPECT_EQ(r.status, SegmentationStatus::Ok);
    expectWellFormed(r, *clip, "an hour at 30 fps");
    EXPECT_EQ(r.cuts.size(), 3u);

    // The same hour with automatic sigma (candidates up to 20 s, a band of 5527) is refused.
    SegmentationParams automatic = params;
    automatic.autoSigma = true;
    EXPECT_GT(estimateSegmentationMemory(*clip, automatic).totalBytes(), automatic.memoryBudgetBytes);
    EXPECT_NE(refusal(engine, automatic).find("band of 5527"), std::string::npos);
}

TEST(SegmentationEngine, MemoryBudgetIsAParameter)
{
    SegmentationEngine engine(demoClip());
    SegmentationParams params;
    params.sigmaFrames = 1e9; // the full band: 1080 x 1080 floats, about 4.5 MB per matrix
    params.memoryBudgetBytes = 1 << 20;
    const std::string message = refusal(engine, params);
    EXPECT_NE(message.find("memory budget of 1.0 MB"), std::string::npos) << message;
    params.memoryBudgetBytes = SegmentationParams{}.memoryBudgetBytes;
    expectWellFormed(engine.run(params), engine.clip(), "full band within the default budget");
}

TEST(SegmentationEngine, AClipTooLongToKeepWBesideWBuildsWInPlaceAndGivesTheSameCuts)
{
    // Between the two estimates: an interactive engine cannot keep the frame similarity w next
    // to W, so it builds W in w's place (as a one-shot engine always does) instead of refusing.
    const auto clip = demoClip();
    SegmentationParams params;
    params.sigmaFrames = 1e9; // the full band: every matrix is N x N
    const std::size_t kept = estimateSegmentationMemory(*clip, params, SimilarityUse::Kept).totalBytes();
    const std::size_t inPlace = estimateSegmentationMemory(*clip, params, SimilarityUse::TurnedIntoGraph).totalBytes();
    ASSERT_LT(inPlace, kept);
    params.memoryBudgetBytes = (inPlace + kept) / 2;

    SegmentationEngine interactive(clip);
    const SegmentationResult r = interactive.run(params);
    expectWellFormed(r, *clip, "W built in place");
    SegmentationParams unlimited = params;
    unlimited.memoryBudgetBytes = SegmentationParams{}.memoryBudgetBytes;
    const SegmentationResult reference = SegmentationEngine(clip).run(unlimited);
    EXPECT_EQ(r.cuts, reference.cuts);
    EXPECT_EQ(r.labels, reference.labels);
    EXPECT_DOUBLE_EQ(r.ncutValue, reference.ncutValue);
    // The views' curve comes from the w that became W, not from a second band.
    SegmentationEngine unlimitedEngine(clip);
    EXPECT_EQ(interactive.neighbourSimilarity(params), unlimitedEngine.neighbourSimilarity(unlimited));
    // A sigma change recomputes w (none was kept) and still answers like a fresh engine.
    SegmentationParams other = params;
    other.sigmaFrames = 2e9;
    unlimited.sigmaFrames = other.sigmaFrames;
    EXPECT_EQ(interactive.run(other).cuts, SegmentationEngine(clip).run(unlimited).cuts);
    // Below the in-place estimate the run is refused, as before.
    params.memoryBudgetBytes = inPlace / 2;
    EXPECT_NE(refusal(interactive, params).find("needs about"), std::string::npos);
}

TEST(MemoryEstimate, GrowsWithFramesAndBand)
{
    const MemoryEstimate small = estimateMemory(1000, 20, FeatureSet::Windowed, 100, Method::Exact, 7, 31);
    const MemoryEstimate moreFrames = estimateMemory(2000, 20, FeatureSet::Windowed, 100, Method::Exact, 7, 31);
    const MemoryEstimate wider = estimateMemory(1000, 20, FeatureSet::Windowed, 400, Method::Exact, 7, 31);
    EXPECT_GT(moreFrames.totalBytes(), small.totalBytes());
    EXPECT_GT(wider.graphBytes, 3 * small.graphBytes);
    EXPECT_EQ(estimateMemory(10, 20, FeatureSet::Windowed, 400, Method::Exact, 7).band, 9) << "band clipped to N - 1";
    EXPECT_THROW(estimateMemory(-1, 20, FeatureSet::Windowed, 1, Method::Exact, 7), std::invalid_argument);
    EXPECT_EQ(formatBytes(1536), "1.5 kB");
    EXPECT_EQ(formatBytes(size_t(3) << 30), "3.0 GB");
}

} // namespace
} // namespace motioncuts
