// SPDX-License-Identifier: MIT
#include "core/skeleton/interpolated_motion.h"

#include "core/io/bvh_reader.h"
#include "core/io/demo_clip.h"
#include "core/skeleton/forward_kinematics.h"
#include "tests/support/shared_data.h"

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace motioncuts {
namespace {

const Clip& demo()
{
    static const Clip clip = makeDemoClip();
    return clip;
}

double maxDifference(const glm::dmat3& a, const glm::dmat3& b)
{
    double d = 0.0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            d = std::max(d, std::abs(a[c][r] - b[c][r]));
    return d;
}

std::vector<glm::dmat3> localRotations(const ForwardKinematics& fk, const Motion& motion, int row)
{
    std::vector<glm::dmat3> rotations(size_t(fk.jointCount()));
    fk.computeLocalRotations(motion.frame(row), motion.anglesInDegrees, rotations);
    return rotations;
}

TEST(InterpolatedMotion, DownsamplingByAWholeRatioKeepsSourceRowsExactly)
{
    const Motion& m = demo().motion;
    const Motion out = interpolatedMotion(demo().skeleton, m, 0, 1199, 30.0);
    ASSERT_EQ(out.frameCount(), 300); // floor(1199 / 4) + 1
    EXPECT_EQ(out.fps, 30.0);
    EXPECT_EQ(out.firstFrame, 1);
    for (int k : {0, 1, 150, 299})
        for (int c = 0; c < m.channelCount; ++c)
            ASSERT_EQ(out.frame(k)[size_t(c)], m.frame(4 * k)[size_t(c)]) << "frame " << k << " channel " << c;
}

TEST(InterpolatedMotion, FrameCountFollowsTheRange)
{
    const Motion& m = demo().motion;
    EXPECT_EQ(interpolatedMotion(demo().skeleton, m, 100, 219, 50.0).frameCount(), 50);  // floor(119 * 50 / 120) + 1
    EXPECT_EQ(interpolatedMotion(demo().skeleton, m, 10, 20, 240.0).frameCount(), 21);   // 10 rows of gaps, doubled
    EXPECT_EQ(interpolatedMotion(demo().skeleton, m, 5, 5, 24.0).frameCount(), 1);
}

TEST(InterpolatedMotion, InBetweenFramesSlerpRotationsAndLerpTranslations)
{
    const Clip& clip = demo();
    const ForwardKinematics fk(clip.skeleton);
    const int first = 2000;
    const Motion out = interpolatedMotion(clip.skeleton, clip.motion, first, first + 30, 360.0); // 3 frames per row
    ASSERT_EQ(out.frameCount(), 91);
    const auto offsets = clip.skeleton.channelOffsets();
    int checkedJoints = 0;
    for (int k : {1, 2, 44, 89}) {
        const int row = first + k / 3;
        const double w = (k % 3) / 3.0;
        const auto a = localRotations(fk, clip.motion, row), b = localRotations(fk, clip.motion, row + 1);
        const auto got = localRotations(fk, out, k);
        for (size_t j = 0; j < clip.skeleton.joints.size(); ++j) {
            const Joint& joint = clip.skeleton.joints[j];
            const auto rotations = std::count_if(joint.channels.begin(), joint.channels.end(), isRotation);
            if (rotations != 3 || j == 0)
                continue; // joints[0] carries the up turn too; joints with fewer dofs interpolate their angles
            const glm::dmat3 expected = glm::mat3_cast(glm::slerp(glm::quat_cast(a[j]), glm::quat_cast(b[j]), w));
            EXPECT_LT(maxDifference(got[j], expected), 1e-9) << joint.name << " frame " << k;
            ++checkedJoints;
        }
        // The root's translation channels are linear in time.
        const Joint& root = clip.skeleton.joints[size_t(clip.skeleton.rootJoint)];
        for (size_t c = 0; c < root.channels.size(); ++c) {
            if (!isTranslation(root.channels[c]))
                continue;
            const size_t ch = size_t(offsets[size_t(clip.skeleton.rootJoint)]) + c;
            EXPECT_NEAR(out.frame(k)[ch], (1 - w) * clip.motion.frame(row)[ch] + w * clip.motion.frame(row + 1)[ch], 1e-9);
        }
    }
    EXPECT_GT(checkedJoints, 8);
}

TEST(InterpolatedMotion, EveryBvhRotationOrderSlerps)
{
    const Clip clip = BvhReader::readFile((test::testDataDir() / "bvh/rotation_orders.bvh").string());
    const ForwardKinematics fk(clip.skeleton);
    const Motion out = interpolatedMotion(clip.skeleton, clip.motion, 0, clip.motion.frameCount() - 1, clip.motion.fps * 4);
    for (int k = 0; k < out.frameCount(); ++k) {
        const int row = std::min(k / 4, clip.motion.frameCount() - 1);
        const int next = std::min(row + 1, clip.motion.frameCount() - 1);
        const double w = (k % 4) / 4.0;
        const auto a = localRotations(fk, clip.motion, row), b = localRotations(fk, clip.motion, next);
        const auto got = localRotations(fk, out, k);
        for (size_t j = 1; j < clip.skeleton.joints.size(); ++j) {
            if (clip.skeleton.joints[j].channels.size() != 3)
                continue;
            const glm::dmat3 expected = glm::mat3_cast(glm::slerp(glm::quat_cast(a[j]), glm::quat_cast(b[j]), w));
            EXPECT_LT(maxDifference(got[j], expected), 1e-9) << clip.skeleton.joints[j].name << " frame " << k;
        }
    }
}

TEST(InterpolatedMotion, RefusesBadRangesAndRates)
{
    const Motion& m = demo().motion;
    EXPECT_THROW(interpolatedMotion(demo().skeleton, m, 10, 9, 30.0), std::invalid_argument);
    EXPECT_THROW(interpolatedMotion(demo().skeleton, m, 0, m.frameCount(), 30.0), std::invalid_argument);
    EXPECT_THROW(interpolatedMotion(demo().skeleton, m, 0, 10, 0.0), std::invalid_argument);
    EXPECT_THROW(interpolatedMotion(demo().skeleton, m, 0, 10, std::nan("")), std::invalid_argument);
    Motion wrong = m;
    wrong.channelCount = 3;
    EXPECT_THROW(interpolatedMotion(demo().skeleton, wrong, 0, 1, 30.0), std::invalid_argument);
}

} // namespace
} // namespace motioncuts
