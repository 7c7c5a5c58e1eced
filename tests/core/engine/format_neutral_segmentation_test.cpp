// SPDX-License-Identifier: MIT
// The format-neutral clip model: segmentation reads only the neutral skeleton, so (1) the
// cuts measured before the model change stay, on the CMU trials and the demo, and (2) a clip
// and its BVH export segment alike (the features are rotations, not how a file writes them).
#include "core/engine/segmentation_engine.h"
#include "core/io/bvh_reader.h"
#include "core/io/bvh_writer.h"
#include "core/io/clip_loader.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace motioncuts {
namespace {

struct Pinned {
    std::string clip; ///< under the shared data folder, or "demo"
    double sigma;     ///< working frames
    int k;
    std::vector<int> cuts;
    double ncut;
};

/// The `motioncuts-cli segment` defaults of the time (windowed features over 2 s, exact Ncut,
/// refined, sigma 150 frames at the 30 fps working rate; the defaults since chosen on the
/// behaviour splices are a 1 s window and sigma 10 s). The neutral model reproduced the Acclaim-shaped model's (329cbb9) cuts and Ncut bit
/// for bit (120c1d0: 86_01 Ncut 3.187872163508556 with these cuts but the last at 4113).
/// Since then the features are the joints' rotations (matrices in the windowed set,
/// quaternions in the refinement), not the file's Euler channels: 86_01's last cut moved one
/// working frame, 86_09 at K 7 two cuts by 2 frames; the F1 of every trial is unchanged.
/// Then the refinement moved to the windowed set over half the window (chosen on the
/// splices, where it gains 4-6 points of F1 at 1 s), and every cut here moved with it.
/// The PCA's axes then came from every 15th row's covariance (half the 2 s window's
/// half-width): the cuts stayed, the Ncut values moved by 0.04-0.7 %.
const Pinned kPinned[] = {
    {"cmu/86/86_01.amc", 150, 7, {573, 1145, 1933, 2521, 3269, 4073}, 3.1367814302475869},
    {"cmu/86/86_09.amc", 150, 7, {717, 1377, 2081, 2941, 3645, 4245}, 3.2768397389127553},
    {"cmu/86/86_09.amc", 450, 5, {1077, 2081, 2965, 3705}, 2.8966192943955993},
    {"demo", 150, 6, {809, 1581, 2289, 3033, 3589}, 2.43494862963112},
};

std::shared_ptr<const Clip> open(const std::string& name)
{
    if (name == "demo")
        return std::make_shared<const Clip>(loadClip((test::demoDataDir() / "demo.amc").string()));
    return std::make_shared<const Clip>(loadClip(test::sharedFile(name).string()));
}

SegmentationParams paramsFor(double sigma, int k)
{
    SegmentationParams params;
    params.sigmaFrames = sigma;
    params.featureWindowSeconds = 2.0;
    params.k = k;
    return params;
}

class PinnedCuts : public ::testing::TestWithParam<Pinned> {};

TEST_P(PinnedCuts, CutsAndNcutAreThoseMeasured)
{
    const Pinned& pinned = GetParam();
    if (pinned.clip != "demo")
        MOTIONCUTS_REQUIRE_SHARED(test::sharedFile(pinned.clip));
    SegmentationEngine engine(open(pinned.clip));
    const SegmentationResult result = engine.run(paramsFor(pinned.sigma, pinned.k));
    EXPECT_EQ(result.cuts, pinned.cuts);
    // Float GEMMs of other vector widths (the native build) round differently.
    EXPECT_NEAR(result.ncutValue, pinned.ncut, 1e-5 * pinned.ncut);
}

INSTANTIATE_TEST_SUITE_P(AcclaimClips, PinnedCuts, ::testing::ValuesIn(kPinned));

TEST(FormatNeutralSegmentation, ABvhExportSegmentsLikeItsSource)
{
    const std::filesystem::path path = test::sharedFile("cmu/86/86_01.amc");
    MOTIONCUTS_REQUIRE_SHARED(path);
    const auto amc = std::make_shared<const Clip>(loadClip(path.string()));
    const std::string text = BvhWriter::format(*amc, 0, amc->motion.frameCount() - 1);
    const auto bvh = std::make_shared<const Clip>(BvhReader::parse(text, "86_01.bvh"));
    ASSERT_EQ(bvh->motion.frameCount(), amc->motion.frameCount());
    EXPECT_DOUBLE_EQ(bvh->skeleton.metresPerUnit, 1.0); // written in metres, guessed back

    SegmentationParams params; // today's defaults
    params.k = 7;
    const SegmentationResult fromAmc = SegmentationEngine(amc).run(params);
    const SegmentationResult fromBvh = SegmentationEngine(bvh).run(params);
    ASSERT_EQ(fromBvh.cuts.size(), fromAmc.cuts.size());
    // AMC frames count from the file's first frame, BVH frames from 1.
    const int shift = amc->motion.firstFrame - bvh->motion.firstFrame;
    const int workingFrame = int(std::lround(amc->motion.fps / params.workingFps));
    for (size_t i = 0; i < fromAmc.cuts.size(); ++i)
        EXPECT_LE(std::abs(fromBvh.cuts[i] + shift - fromAmc.cuts[i]), workingFrame) << "cut " << i;
    EXPECT_NEAR(fromBvh.ncutValue, fromAmc.ncutValue, 1e-3);
}

} // namespace
} // namespace motioncuts
