// SPDX-License-Identifier: MIT
#include "core/eval/splice_builder.h"

#include "core/io/clip_loader.h"
#include "core/skeleton/forward_kinematics.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>

namespace motioncuts {
namespace {

std::vector<Clip> subject02(const std::vector<std::string>& trials)
{
    std::vector<Clip> clips;
    for (const std::string& t : trials)
        clips.push_back(loadClip(test::sharedFile("cmu/other/02/02_" + t + ".amc").string()));
    return clips;
}

/// World positions (metres) of every joint, frames x joints.
std::vector<std::vector<glm::dvec3>> jointPositions(const Clip& clip)
{
    const ForwardKinematics fk(clip.skeleton);
    std::vector<std::vector<glm::dvec3>> out(size_t(clip.motion.frameCount()), std::vector<glm::dvec3>(size_t(fk.jointCount())));
    for (int r = 0; r < clip.motion.frameCount(); ++r)
        fk.computeFrame(clip.motion.frame(r), clip.motion.anglesInDegrees, out[size_t(r)]);
    return out;
}

/// Largest per-frame displacement of the root and of any joint over the clip, metres.
std::pair<double, double> largestSteps(const std::vector<std::vector<glm::dvec3>>& p, int from, int to)
{
    double root = 0.0, joint = 0.0;
    for (int r = std::max(1, from); r < to; ++r)
        for (size_t j = 0; j < p[size_t(r)].size(); ++j) {
            const double step = glm::length(p[size_t(r)][j] - p[size_t(r) - 1][j]);
            joint = std::max(joint, step);
            if (j == 0)
                root = std::max(root, step);
        }
    return {root, joint};
}

TEST(SpliceBuilder, LengthAndJunctionCuts)
{
    {
        const std::filesystem::path path = test::sharedFile("cmu/other/02/02_01.amc");
        MOTIONCUTS_REQUIRE_SHARED(path); // (the macro needs an argument spelled `path`)
    }
    const auto clips = subject02({"01", "03", "04"});
    SpliceOptions options;
    options.crossFadeSeconds = 0.5;
    const Splice splice = SpliceBuilder::build(clips, options);
    const int fade = 60; // 0.5 s at 120 fps
    int expected = 0;
    for (const Clip& c : clips)
        expected += c.motion.frameCount();
    expected -= 2 * fade;
    EXPECT_EQ(splice.clip.motion.frameCount(), expected);
    ASSERT_EQ(splice.cutFrames.size(), 2u);
    // Each next part starts (in rows) where the previous ended minus the overlap; the cut is
    // the blend's middle, numbered from frame 1.
    const int start1 = clips[0].motion.frameCount() - fade;
    const int start2 = start1 + clips[1].motion.frameCount() - fade;
    EXPECT_EQ(splice.cutFrames[0], 1 + start1 + fade / 2);
    EXPECT_EQ(splice.cutFrames[1], 1 + start2 + fade / 2);

    const GroundTruth truth = splice.groundTruth();
    ASSERT_EQ(truth.segments.size(), 3u);
    ASSERT_EQ(truth.cuts.size(), 2u);
    EXPECT_EQ(truth.cuts[1].frame, splice.cutFrames[1]);
    EXPECT_EQ(truth.cuts[1].windowFirst, truth.cuts[1].frame);
    EXPECT_EQ(truth.cuts[1].windowLast, truth.cuts[1].frame);
    EXPECT_EQ(truth.segments.front().firstFrame, 1);
    EXPECT_EQ(truth.segments.back().lastFrame, expected);
    EXPECT_EQ(truth.segments[1].label, "02_03");
    // Outside the blends the parts are copied (joint channels up to whole turns).
    const int copied = start1 + fade + 10; // a frame of part 2 after its blend
    const int source = copied - start1;
    const auto spliced = splice.clip.motion.frame(copied);
    const auto original = clips[1].motion.frame(source);
    const int rootChannels = int(clips[1].skeleton.joints[0].channels.size());
    for (size_t ch = size_t(rootChannels); ch < spliced.size(); ++ch)
        EXPECT_NEAR(std::remainder(spliced[ch] - original[ch], 360.0), 0.0, 1e-9) << "channel " << ch;
}

TEST(SpliceBuilder, NoPoseJumpAtJunctions)
{
    {
        const std::filesystem::path path = test::sharedFile("cmu/other/02/02_01.amc");
        MOTIONCUTS_REQUIRE_SHARED(path); // (the macro needs an argument spelled `path`)
    }
    const auto clips = subject02({"01", "03", "04", "02"});
    double normalRoot = 0.0, normalJoint = 0.0;
    for (const Clip& c : clips) {
        const auto p = jointPositions(c);
        const auto [root, joint] = largestSteps(p, 0, int(p.size()));
        normalRoot = std::max(normalRoot, root);
        normalJoint = std::max(normalJoint, joint);
    }
    const Splice splice = SpliceBuilder::build(clips);
    const auto p = jointPositions(splice.clip);
    for (int cut : splice.cutFrames) {
        const int row = cut - splice.clip.motion.firstFrame;
        const auto [root, joint] = largestSteps(p, row - 60, row + 60);
        EXPECT_LE(root, 1.25 * normalRoot) << "root jumps at the junction at frame " << cut;
        EXPECT_LE(joint, 1.25 * normalJoint) << "a joint jumps at the junction at frame " << cut;
    }

    // The check can fail: a butt joint without alignment jumps.
    SpliceOptions butt;
    butt.crossFadeSeconds = 0.0;
    butt.alignRoot = false;
    const Splice raw = SpliceBuilder::build(clips, butt);
    const auto q = jointPositions(raw.clip);
    double worst = 0.0;
    for (int cut : raw.cutFrames) {
        const int row = cut - raw.clip.motion.firstFrame;
        worst = std::max(worst, largestSteps(q, row - 2, row + 2).first);
    }
    EXPECT_GT(worst, 1.25 * normalRoot);
}

TEST(SpliceBuilder, AlignmentOnlyTurnsAboutTheVertical)
{
    {
        const std::filesystem::path path = test::sharedFile("cmu/other/02/02_01.amc");
        MOTIONCUTS_REQUIRE_SHARED(path); // (the macro needs an argument spelled `path`)
    }
    const auto clips = subject02({"03", "01"});
    const Splice splice = SpliceBuilder::build(clips);
    const int fade = 60;
    const int start = clips[0].motion.frameCount() - fade;
    const auto spliced = jointPositions(splice.clip);
    const auto original = jointPositions(clips[1]);
    // Relative to the root, every joint of a copied frame is the original turned by one yaw:
    // heights equal, horizontal distances equal, one angle for every frame and joint.
    std::optional<double> yaw;
    for (int source = fade + 5; source < clips[1].motion.frameCount(); source += 37) {
        const auto& a = original[size_t(source)];
        const auto& b = spliced[size_t(start + source)];
        for (size_t j = 1; j < a.size(); ++j) {
            const glm::dvec3 ra = a[j] - a[0], rb = b[j] - b[0];
            EXPECT_NEAR(ra.y, rb.y, 1e-6);
            EXPECT_NEAR(std::hypot(ra.x, ra.z), std::hypot(rb.x, rb.z), 1e-6);
            if (std::hypot(ra.x, ra.z) < 0.05)
                continue;
            const double turn = std::remainder(std::atan2(rb.x, rb.z) - std::atan2(ra.x, ra.z), 2.0 * std::numbers::pi);
            if (!yaw)
                yaw = turn;
            EXPECT_NEAR(std::remainder(turn - *yaw, 2.0 * std::numbers::pi), 0.0, 1e-6);
        }
    }
}

TEST(SpliceBuilder, RejectsBadInput)
{
    EXPECT_THROW(SpliceBuilder::build({}), std::invalid_argument);
    {
        const std::filesystem::path path = test::sharedFile("cmu/other/02/02_01.amc");
        MOTIONCUTS_REQUIRE_SHARED(path); // (the macro needs an argument spelled `path`)
    }
    auto clips = subject02({"01", "03"});
    SpliceOptions longFade;
    longFade.crossFadeSeconds = 10.0;
    EXPECT_THROW(SpliceBuilder::build(clips, longFade), std::invalid_argument);
    clips.push_back(loadClip(test::sharedFile("cmu/other/10/10_01.amc").string()));
    clips.back().motion.channelCount -= 1;
    EXPECT_THROW(SpliceBuilder::build(clips), std::invalid_argument);
}

} // namespace
} // namespace motioncuts
