// SPDX-License-Identifier: MIT
#include "core/features/quaternion_features.h"
#include "core/io/clip_loader.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

using namespace motioncuts;

namespace {

// root (tx ty tz rx ry rz), "arm" (rx ry), "hip" (no dofs), "hand" (rz rx), "stretch" (l only)
Clip makeClip(int frames)
{
    Clip clip;
    Skeleton& s = clip.skeleton;
    Joint root;
    root.name = "root";
    root.channels = {Channel::TX, Channel::TY, Channel::TZ, Channel::RX, Channel::RY, Channel::RZ};
    Joint arm;
    arm.name = "arm";
    arm.parent = 0;
    arm.channels = {Channel::RX, Channel::RY};
    Joint hip;
    hip.name = "hip";
    hip.parent = 0;
    Joint hand;
    hand.name = "hand";
    hand.parent = 1;
    hand.channels = {Channel::RZ, Channel::RX};
    Joint stretch;
    stretch.name = "stretch";
    stretch.parent = 3;
    stretch.channels = {Channel::Length};
    s.joints = {root, arm, hip, hand, stretch};
    clip.motion.fps = 120.0;
    clip.motion.channelCount = s.channelCount(); // 6 + 2 + 0 + 2 + 1
    clip.motion.values.assign(size_t(frames) * size_t(clip.motion.channelCount), 0.0);
    return clip;
}

double& value(Clip& clip, int row, int channel)
{
    return clip.motion.values[size_t(row) * size_t(clip.motion.channelCount) + size_t(channel)];
}

glm::dquat quatAt(const FeatureMatrix& f, int row, int joint)
{
    const auto v = f.values.row(row).segment<4>(4 * joint);
    return glm::dquat(v[0], v[1], v[2], v[3]);
}

glm::dvec3 rotate(const glm::dquat& q, glm::dvec3 v) { return q * v; }

void expectNear(glm::dvec3 a, glm::dvec3 b)
{
    EXPECT_NEAR(a.x, b.x, 1e-12);
    EXPECT_NEAR(a.y, b.y, 1e-12);
    EXPECT_NEAR(a.z, b.z, 1e-12);
}

} // namespace

TEST(QuaternionFeatures, OneQuaternionPerRotatedBoneWithNames)
{
    const FeatureMatrix f = quaternionFeatures(makeClip(4), 120.0);
    ASSERT_EQ(f.dimension(), 12); // root, arm, hand; hip and the l-only bone carry no rotation
    ASSERT_EQ(f.names.size(), 12u);
    EXPECT_EQ(f.names[0], "root.qw");
    EXPECT_EQ(f.names[4], "arm.qw");
    EXPECT_EQ(f.names[11], "hand.qz");
    EXPECT_EQ(f.frameCount(), 4);
    EXPECT_DOUBLE_EQ(f.fps, 120.0);
    // Zero angles: identity quaternions.
    for (int j = 0; j < 3; ++j) {
        EXPECT_DOUBLE_EQ(f.values(2, 4 * j), 1.0);
        EXPECT_DOUBLE_EQ(f.values.row(2).segment<3>(4 * j + 1).norm(), 0.0);
    }
}

TEST(QuaternionFeatures, ComposesDofsInFileOrderFirstAppliedFirst)
{
    Clip clip = makeClip(1);
    value(clip, 0, 6) = 90.0; // arm rx
    value(clip, 0, 7) = 90.0; // arm ry: M = Ry(90) Rx(90)
    value(clip, 0, 8) = 90.0; // hand rz
    value(clip, 0, 9) = 90.0; // hand rx: M = Rx(90) Rz(90)
    const FeatureMatrix f = quaternionFeatures(clip, 120.0);
    // Rx(90) takes y to z, then Ry(90) takes z to x.
    expectNear(rotate(quatAt(f, 0, 1), {0, 1, 0}), {1, 0, 0});
    // Rz(90) takes x to y, then Rx(90) takes y to z.
    expectNear(rotate(quatAt(f, 0, 2), {1, 0, 0}), {0, 0, 1});
    for (int j = 0; j < 3; ++j)
        EXPECT_NEAR(f.values.row(0).segment<4>(4 * j).norm(), 1.0, 1e-12);
}

TEST(QuaternionFeatures, RootRotationIncludedTranslationExcluded)
{
    Clip clip = makeClip(2);
    value(clip, 1, 0) = 123.0; // root tx
    value(clip, 1, 2) = -7.0;  // root tz
    FeatureMatrix f = quaternionFeatures(clip, 120.0);
    EXPECT_EQ(f.values.row(0), f.values.row(1));
    value(clip, 1, 5) = 30.0; // root rz
    f = quaternionFeatures(clip, 120.0);
    EXPECT_NEAR(f.values(1, 0), std::cos(M_PI / 12), 1e-12);
    EXPECT_NEAR(f.values(1, 3), std::sin(M_PI / 12), 1e-12);
}

TEST(QuaternionFeatures, RadiansAreHonoured)
{
    Clip clip = makeClip(1);
    clip.motion.anglesInDegrees = false;
    value(clip, 0, 6) = M_PI / 2; // arm rx
    const FeatureMatrix f = quaternionFeatures(clip, 120.0);
    expectNear(rotate(quatAt(f, 0, 1), {0, 1, 0}), {0, 0, 1});
}

TEST(QuaternionFeatures, TakesEveryFourthRowAt30Fps)
{
    Clip clip = makeClip(10);
    for (int row = 0; row < 10; ++row)
        value(clip, row, 3) = 10.0 * row; // root rx encodes the row
    const FeatureMatrix f = quaternionFeatures(clip, 30.0);
    ASSERT_EQ(f.sourceRows, (std::vector<int>{0, 4, 8}));
    EXPECT_DOUBLE_EQ(f.fps, 30.0);
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(f.values(i, 1), std::sin(0.5 * 10.0 * f.sourceRows[size_t(i)] * M_PI / 180.0), 1e-12);
    // Non-integer ratio: row = round(i * 120 / 50).
    EXPECT_EQ(quaternionFeatures(clip, 50.0).sourceRows, (std::vector<int>{0, 2, 5, 7}));
}

TEST(QuaternionFeatures, SignStaysContinuousAcrossAngleWrap)
{
    // rz runs 160, 170, 179, then wraps to -179 (= 181), -170: the raw quaternions of 179
    // and -179 are almost antipodal, the same rotation.
    const double angles[] = {160.0, 170.0, 179.0, -179.0, -170.0, -160.0};
    Clip clip = makeClip(6);
    for (int row = 0; row < 6; ++row)
        value(clip, row, 5) = angles[row];
    const FeatureMatrix f = quaternionFeatures(clip, 120.0);
    for (int row = 1; row < 6; ++row) {
        const Eigen::Vector4d previous = f.values.row(row - 1).segment<4>(0).transpose();
        const Eigen::Vector4d current = f.values.row(row).segment<4>(0).transpose();
        EXPECT_GE(previous.dot(current), 0.0) << "row " << row;
        EXPECT_LT((current - previous).norm(), 0.2) << "row " << row;
        // Still the rotation the file asks for, up to sign.
        const double half = angles[row] * M_PI / 360.0;
        EXPECT_NEAR(std::abs(current[0]), std::abs(std::cos(half)), 1e-12);
        EXPECT_NEAR(std::abs(current[3]), std::abs(std::sin(half)), 1e-12);
        EXPECT_NEAR(current[0] * std::sin(half), current[3] * std::cos(half), 1e-12);
    }
    EXPECT_GE(f.values(0, 0), 0.0); // the first frame starts with w >= 0
}

TEST(QuaternionFeatures, RejectsBadArguments)
{
    Clip clip = makeClip(3);
    EXPECT_THROW(quaternionFeatures(clip, 0.0), std::invalid_argument);
    EXPECT_THROW(quaternionFeatures(clip, -30.0), std::invalid_argument);
    EXPECT_THROW(quaternionFeatures(clip, std::nan("")), std::invalid_argument);
    clip.motion.channelCount -= 1;
    EXPECT_THROW(quaternionFeatures(clip, 30.0), std::invalid_argument);
}

TEST(QuaternionFeatures, EmptyMotionGivesNoRows)
{
    Clip clip = makeClip(0);
    const FeatureMatrix f = quaternionFeatures(clip, 30.0);
    EXPECT_EQ(f.frameCount(), 0);
    EXPECT_EQ(f.dimension(), 12);
}

TEST(QuaternionFeatures, RealCmuClipAt30Fps)
{
    const auto amc = test::sharedFile("cmu/86/86_01.amc");
    const auto asf = test::sharedFile("cmu/86/86.asf");
    // MOTIONCUTS_REQUIRE_SHARED's parameter is called `path` and it also writes
    // std::filesystem::path, so its argument must be spelled `path` (reported upstream).
    for (const std::filesystem::path& path : {amc, asf})
        MOTIONCUTS_REQUIRE_SHARED(path);
    const Clip clip = loadClip(amc.string(), asf.string(), AmcReadOptions{120.0});
    ASSERT_EQ(clip.motion.frameCount(), 4579);
    int rotatedBones = 0;
    for (const Joint& bone : clip.skeleton.joints)
        rotatedBones += std::any_of(bone.channels.begin(), bone.channels.end(), isRotation) ? 1 : 0;

    const FeatureMatrix f = quaternionFeatures(clip, 30.0);
    EXPECT_EQ(f.dimension(), 4 * rotatedBones);
    EXPECT_EQ(f.frameCount(), (4579 + 3) / 4); // every 4th row
    for (int i = 0; i < f.frameCount(); ++i)
        ASSERT_EQ(f.sourceRows[size_t(i)], 4 * i);
    for (int i = 0; i < f.frameCount(); ++i)
        for (int j = 0; j < rotatedBones; ++j) {
            ASSERT_NEAR(f.values.row(i).segment<4>(4 * j).norm(), 1.0, 1e-9);
            if (i > 0) {
                ASSERT_GE(f.values.row(i).segment<4>(4 * j).dot(f.values.row(i - 1).segment<4>(4 * j)), 0.0);
            }
        }

    // The root (dofs tx ty tz rx ry rz) of row 400, recomposed independently with Eigen:
    // M = Rz * Ry * Rx.
    const std::span<const double> row = clip.motion.frame(400);
    const double toRadians = M_PI / 180.0;
    const Eigen::Quaterniond expected = Eigen::AngleAxisd(row[5] * toRadians, Eigen::Vector3d::UnitZ())
                                        * Eigen::AngleAxisd(row[4] * toRadians, Eigen::Vector3d::UnitY())
                                        * Eigen::AngleAxisd(row[3] * toRadians, Eigen::Vector3d::UnitX());
    const Eigen::Vector4d got = f.values.row(100).segment<4>(0).transpose();
    const Eigen::Vector4d want(expected.w(), expected.x(), expected.y(), expected.z());
    EXPECT_NEAR(std::abs(got.dot(want)), 1.0, 1e-9);
}
