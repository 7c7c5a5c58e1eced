// SPDX-License-Identifier: MIT
#include "ui/views/skeleton_poses.h"

#include "synthetic_clip.h"

#include "core/skeleton/forward_kinematics.h"

#include <gtest/gtest.h>

#include <glm/common.hpp>

#include <stdexcept>

namespace motioncuts {
namespace {

TEST(SkeletonPoses, EveryFrameIsTheDrawingForwardKinematicsGives)
{
    const auto clip = test::syntheticClip(50, 7, 0.02);
    // Turn the root a little over time, so frames differ in more than the translation.
    for (int f = 0; f < clip->motion.frameCount(); ++f)
        clip->motion.values[std::size_t(f) * std::size_t(clip->motion.channelCount) + 4] = 2.0 * f;
    const SkeletonPoses poses(clip);
    ForwardKinematics fk(clip->skeleton);
    const JointTrajectories all = fk.computeDrawing(clip->motion);
    ASSERT_EQ(poses.frameCount(), 50);
    ASSERT_EQ(poses.pointCount(), all.jointCount); // an Acclaim skeleton: every point is the body
    EXPECT_EQ(poses.firstFrame(), 7);
    EXPECT_EQ(poses.parents(), fk.drawingParents());
    EXPECT_EQ(poses.parents()[0], -1);
    // Asked in any order (the cache holds one frame): the same points.
    for (int row : {0, 49, 3, 3, 48, 0})
        for (int p = 0; p < poses.pointCount(); ++p) {
            const glm::vec3 expected(all.at(row, p));
            EXPECT_EQ(poses.at(row, p), expected) << "row " << row << " point " << p;
        }
    // Rows outside the clip are its first and last frames.
    EXPECT_EQ(poses.at(-5, 0), poses.at(0, 0));
    EXPECT_EQ(poses.at(500, 0), poses.at(49, 0));
    const int lfemur = clip->skeleton.findJoint("lfemur"), rfemur = clip->skeleton.findJoint("rfemur");
    EXPECT_TRUE(poses.leftSide()[std::size_t(lfemur)]);
    EXPECT_FALSE(poses.leftSide()[std::size_t(rfemur)]);
}

TEST(SkeletonPoses, BoundsCoverEveryFrameOfAShortClipAndASampleOfALongOne)
{
    auto bounds = [](const Clip& clip) {
        const JointTrajectories all = ForwardKinematics(clip.skeleton).computeDrawing(clip.motion);
        glm::dvec3 lo(1e30), hi(-1e30);
        for (const glm::dvec3& p : all.positions) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        return std::make_pair(glm::vec3(lo), glm::vec3(hi));
    };
    const auto shortClip = test::syntheticClip(300, 1, 0.01);
    const SkeletonPoses shortPoses(shortClip);
    EXPECT_EQ(shortPoses.boundsMin(), bounds(*shortClip).first);
    EXPECT_EQ(shortPoses.boundsMax(), bounds(*shortClip).second);

    // Longer than the sampled frames: the figure walks 1 mm a frame, so the sample's bounds
    // reach the ends of the walk (first and last frames are always visited) and the floor.
    const int frames = SkeletonPoses::kBoundsFrames * 3 + 17;
    const auto longClip = test::syntheticClip(frames, 1, 0.001);
    const SkeletonPoses longPoses(longClip);
    const auto [lo, hi] = bounds(*longClip);
    EXPECT_NEAR(longPoses.boundsMin().x, lo.x, 1e-5);
    EXPECT_NEAR(longPoses.boundsMax().x, hi.x, 1e-5);
    EXPECT_EQ(longPoses.boundsMin().y, lo.y);
    EXPECT_EQ(longPoses.boundsMax().y, hi.y);
}

TEST(SkeletonPoses, NeedsAClip)
{
    EXPECT_THROW(SkeletonPoses(nullptr), std::invalid_argument);
}

} // namespace
} // namespace motioncuts
