// SPDX-License-Identifier: MIT
// The quality the segmentation engine promises on the paper's two CMU trials (issue 3's
// targets), measured end to end on the real clips against the human ground truth: F1 at
// 1 s tolerance (or inside the transition window), one-to-one matching.
#include "core/engine/segmentation_engine.h"
#include "core/eval/cut_evaluation.h"
#include "core/io/clip_loader.h"
#include "core/io/ground_truth_reader.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace motioncuts {
namespace {

struct Trial {
    std::string name;
    double paperSigma;
    int truthK;
};

class PaperTargets : public ::testing::TestWithParam<Trial> {
protected:
    void SetUp() override
    {
        const std::filesystem::path path = test::sharedFile("cmu/86/" + GetParam().name + ".amc");
        MOTIONCUTS_REQUIRE_SHARED(path);
        clip = std::make_shared<const Clip>(loadClip(path.string()));
        truth = GroundTruthReader::read(test::sharedFile("cmu/86/groundtruth/groundtruth_86_120fps.csv").string(),
                                        GetParam().name);
        engine = std::make_unique<SegmentationEngine>(clip);
    }

    double f1(const SegmentationParams& params)
    {
        EvaluationOptions options;
        options.fps = clip->motion.fps;
        return evaluateCuts(engine->run(params).cuts, truth, options).f1;
    }

    SegmentationParams paperSettings() const
    {
        SegmentationParams p; // the default method and features
        p.sigmaFrames = GetParam().paperSigma;
        p.k = GetParam().truthK;
        return p;
    }

    std::shared_ptr<const Clip> clip;
    GroundTruth truth;
    std::unique_ptr<SegmentationEngine> engine;
};

TEST_P(PaperTargets, DefaultMethodReaches90AtThePaperSigmaWithTheTrueK)
{
    ASSERT_EQ(int(truth.segments.size()), GetParam().truthK);
    EXPECT_GE(f1(paperSettings()), 90.0);
}

TEST_P(PaperTargets, AutomaticSigmaAndKReach85)
{
    SegmentationParams p;
    p.autoSigma = p.autoK = true;
    EXPECT_GE(f1(p), 85.0);
}

TEST_P(PaperTargets, DefaultMethodBeatsEveryBaseline)
{
    const double ours = f1(paperSettings());
    for (Method baseline : {Method::Pca, Method::Ppca, Method::Gmm}) {
        SegmentationParams p = paperSettings();
        p.method = baseline;
        p.featureSet = FeatureSet::Quaternions; // Barbic et al.'s features
        EXPECT_GT(ours, f1(p)) << methodName(baseline);
    }
    SegmentationParams paper = paperSettings();
    paper.method = Method::Spectral;
    paper.featureSet = FeatureSet::RootDistances;
    EXPECT_GT(ours, f1(paper)) << "the paper's own method";
}

INSTANTIATE_TEST_SUITE_P(Cmu86, PaperTargets,
                         ::testing::Values(Trial{"86_01", 150.0, 7}, Trial{"86_09", 450.0, 5}),
                         [](const ::testing::TestParamInfo<Trial>& trial) { return trial.param.name; });

} // namespace
} // namespace motioncuts
