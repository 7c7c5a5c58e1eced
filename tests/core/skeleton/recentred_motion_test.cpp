// SPDX-License-Identifier: MIT
#include "core/skeleton/recentred_motion.h"

#include "core/io/bvh_reader.h"
#include "core/io/demo_clip.h"
#include "core/skeleton/forward_kinematics.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace motioncuts {
namespace {

// World position (metres, Y up) of the root joint in `row`.
glm::dvec3 rootOrigin(const Clip& clip, const Motion& motion, int row)
{
    const ForwardKinematics fk(clip.skeleton);
    std::vector<glm::dvec3> tips(size_t(fk.jointCount())), origins(size_t(fk.jointCount()));
    fk.computeFrame(motion.frame(row), motion.anglesInDegrees, tips, {}, origins);
    return origins[size_t(clip.skeleton.rootJoint)];
}

void expectRecentred(const Clip& clip)
{
    const Motion out = recentredMotion(clip.skeleton, clip.motion);
    ASSERT_EQ(out.frameCount(), clip.motion.frameCount());
    const glm::dvec3 before = rootOrigin(clip, clip.motion, 0), after = rootOrigin(clip, out, 0);
    ASSERT_GT(std::abs(before.x) + std::abs(before.z), 1e-3) << "the fixture should start away from the origin";
    EXPECT_NEAR(after.x, 0.0, 1e-9);
    EXPECT_NEAR(after.z, 0.0, 1e-9);
    EXPECT_NEAR(after.y, before.y, 1e-12); // the height is kept
    // Every frame moves by the same horizontal shift.
    for (int row = 0; row < clip.motion.frameCount(); row += std::max(1, clip.motion.frameCount() / 7)) {
        const glm::dvec3 shift = rootOrigin(clip, out, row) - rootOrigin(clip, clip.motion, row);
        EXPECT_NEAR(shift.x, after.x - before.x, 1e-9) << row;
        EXPECT_NEAR(shift.y, 0.0, 1e-12) << row;
        EXPECT_NEAR(shift.z, after.z - before.z, 1e-9) << row;
    }
}

TEST(RecentredMotion, MovesAnAcclaimRootToTheOriginKeepingItsHeight)
{
    Clip clip = makeDemoClip();
    clip.motion.values.resize(size_t(clip.motion.channelCount) * 2400); // 20 s are plenty
    // Start the demo somewhere off the origin.
    const auto offsets = clip.skeleton.channelOffsets();
    const Joint& root = clip.skeleton.joints[size_t(clip.skeleton.rootJoint)];
    for (size_t c = 0; c < root.channels.size(); ++c)
        if (root.channels[c] == Channel::TX || root.channels[c] == Channel::TZ)
            for (int row = 0; row < clip.motion.frameCount(); ++row)
                clip.motion.values[size_t(row) * size_t(clip.motion.channelCount) + size_t(offsets[0]) + c] += 12.5;
    expectRecentred(clip);
}

TEST(RecentredMotion, MovesAZUpBvhRootOverItsFloor)
{
    Clip clip = BvhReader::readFile((test::testDataDir() / "bvh/figure_z_up_cm.bvh").string());
    ASSERT_EQ(clip.skeleton.up, UpAxis::Z);
    const auto offsets = clip.skeleton.channelOffsets();
    const size_t rootChannels = size_t(offsets[size_t(clip.skeleton.rootJoint)]);
    for (int row = 0; row < clip.motion.frameCount(); ++row) {
        clip.motion.values[size_t(row) * size_t(clip.motion.channelCount) + rootChannels] += 40.0;     // X
        clip.motion.values[size_t(row) * size_t(clip.motion.channelCount) + rootChannels + 1] += 30.0; // Y, horizontal here
    }
    expectRecentred(clip);
}

TEST(RecentredMotion, RefusesAMotionOfAnotherSkeleton)
{
    const Clip clip = makeDemoClip();
    Motion empty = clip.motion;
    empty.values.clear();
    EXPECT_THROW(recentredMotion(clip.skeleton, empty), std::invalid_argument);
    Motion wrong = clip.motion;
    wrong.channelCount = 2;
    EXPECT_THROW(recentredMotion(clip.skeleton, wrong), std::invalid_argument);
}

} // namespace
} // namespace motioncuts
