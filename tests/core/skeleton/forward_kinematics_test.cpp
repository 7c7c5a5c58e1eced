// SPDX-License-Identifier: MIT
#include "core/skeleton/forward_kinematics.h"

#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/skeleton/acclaim_skeleton.h"
#include "tests/support/shared_data.h"

#include <Eigen/Geometry>
#include <glm/matrix.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace motioncuts {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// lengthScale 0.0254 makes one file unit one metre, so hand computations stay readable.
std::vector<AcclaimBoneDefinition> threeBones()
{
    std::vector<AcclaimBoneDefinition> bones(3);
    bones[0].name = "root";
    bones[0].dofs = {Channel::TX, Channel::TY, Channel::TZ, Channel::RX, Channel::RY, Channel::RZ};
    bones[1].name = "a";
    bones[1].parent = 0;
    bones[1].bone.direction = {1, 0, 0};
    bones[1].bone.length = 2;
    bones[1].bone.axis = {0, 0, 90}; // local x axis = world y axis
    bones[1].dofs = {Channel::RX};
    bones[2].name = "b";
    bones[2].parent = 1;
    bones[2].bone.direction = {0, 1, 0};
    bones[2].bone.length = 1;
    return bones;
}

Skeleton acclaimSkeleton(std::vector<AcclaimBoneDefinition> bones)
{
    AcclaimSkeleton acclaim;
    acclaim.lengthScale = 0.0254;
    return skeletonFromAcclaim("", acclaim, std::move(bones));
}

Skeleton threeBoneSkeleton() { return acclaimSkeleton(threeBones()); }

void expectNear(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance)
{
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

TEST(ForwardKinematics, RotatesAboutTheBoneLocalAxis)
{
    const ForwardKinematics fk(threeBoneSkeleton());
    // rx = 90 about the local x axis, which `axis 0 0 90` turns onto world +Y:
    // a's vector (2,0,0) turns to (0,0,-2); b hangs (0,1,0) off it, unrotated by b itself.
    const std::vector<double> frame = {0, 0, 0, 0, 0, 0, 90};
    std::vector<glm::dvec3> positions(3);
    std::vector<glm::dmat3> rotations(3);
    fk.computeFrame(frame, true, positions, rotations);
    expectNear(positions[0], {0, 0, 0}, 1e-12);
    expectNear(positions[1], {0, 0, -2}, 1e-12);
    expectNear(positions[2], {0, 1, -2}, 1e-12);
    // World rotation of a is Ry(90): x -> -z.
    expectNear(rotations[1] * glm::dvec3(1, 0, 0), {0, 0, -1}, 1e-12);
}

TEST(ForwardKinematics, RootTranslationAndRotationMoveEverything)
{
    const ForwardKinematics fk(threeBoneSkeleton());
    // Root turned 90 degrees about Y and moved to (1,2,3): a's vector (2,0,0) -> (0,0,-2).
    const std::vector<double> frame = {1, 2, 3, 0, 90, 0, 0};
    std::vector<glm::dvec3> positions(3);
    fk.computeFrame(frame, true, positions);
    expectNear(positions[0], {1, 2, 3}, 1e-12);
    expectNear(positions[1], {1, 2, 1}, 1e-12);
    expectNear(positions[2], {1, 3, 1}, 1e-12);
}

TEST(ForwardKinematics, RadiansEqualDegrees)
{
    const ForwardKinematics fk(threeBoneSkeleton());
    std::vector<glm::dvec3> inDegrees(3), inRadians(3);
    fk.computeFrame(std::vector<double>{0.5, 0, 0, 10, 20, 30, 40}, true, inDegrees);
    fk.computeFrame(std::vector<double>{0.5, 0, 0, 10 * kDeg, 20 * kDeg, 30 * kDeg, 40 * kDeg}, false, inRadians);
    for (int j = 0; j < 3; ++j)
        expectNear(inRadians[size_t(j)], inDegrees[size_t(j)], 1e-12);
}

TEST(ForwardKinematics, LengthDofStretchesTheBone)
{
    std::vector<AcclaimBoneDefinition> bones = threeBones();
    bones[1].dofs = {Channel::RX, Channel::Length};
    const ForwardKinematics fk(acclaimSkeleton(bones));
    std::vector<glm::dvec3> positions(3);
    fk.computeFrame(std::vector<double>{0, 0, 0, 0, 0, 0, 0, 0.5}, true, positions);
    expectNear(positions[1], {2.5, 0, 0}, 1e-12);
}

TEST(ForwardKinematics, RejectsBadInput)
{
    const ForwardKinematics fk(threeBoneSkeleton());
    std::vector<glm::dvec3> positions(3);
    EXPECT_THROW(fk.computeFrame(std::vector<double>(6, 0.0), true, positions), std::invalid_argument);
    std::vector<glm::dvec3> tooFew(2);
    EXPECT_THROW(fk.computeFrame(std::vector<double>(7, 0.0), true, tooFew), std::invalid_argument);

    Skeleton childFirst = threeBoneSkeleton();
    childFirst.joints[1].parent = 2;
    EXPECT_THROW(ForwardKinematics{childFirst}, std::invalid_argument);
    EXPECT_THROW(ForwardKinematics{Skeleton{}}, std::invalid_argument);
}

TEST(ForwardKinematics, ComputeAllCanBeCancelled)
{
    Motion motion;
    motion.channelCount = 7;
    motion.values.assign(7 * 2000, 0.0);
    const ForwardKinematics fk(threeBoneSkeleton());
    int calls = 0;
    EXPECT_THROW(fk.computeAll(motion, [&](double) { return ++calls < 2; }), OperationCancelled);
    EXPECT_EQ(calls, 2);
    const JointTrajectories all = fk.computeAll(motion);
    EXPECT_EQ(all.frameCount, 2000);
    EXPECT_EQ(all.jointCount, 3);
    expectNear(all.at(1999, 2), {2, 1, 0}, 1e-12);
}

// --- the real CMU skeleton ---------------------------------------------------------------

class CmuForwardKinematics : public ::testing::Test {
protected:
    void SetUp() override
    {
        // The macro's parameter is spelled `path`, so the argument must be too.
        for (const std::filesystem::path& path : {test::sharedFile("cmu/86/86.asf"), test::sharedFile("cmu/86/86_01.amc")})
            MOTIONCUTS_REQUIRE_SHARED(path);
        m_skeleton = AsfReader::readFile(test::sharedFile("cmu/86/86.asf").string());
        m_motion = AmcReader::readFile(test::sharedFile("cmu/86/86_01.amc").string(), m_skeleton);
    }
    Skeleton m_skeleton;
    Motion m_motion;
};

TEST_F(CmuForwardKinematics, RestPoseIsTheSumOfBoneVectors)
{
    const ForwardKinematics fk(m_skeleton);
    std::vector<glm::dvec3> positions(m_skeleton.joints.size());
    fk.computeFrame(std::vector<double>(size_t(m_skeleton.channelCount()), 0.0), true, positions);
    const double scale = m_skeleton.metresPerUnit;
    for (size_t b = 1; b < m_skeleton.joints.size(); ++b) {
        glm::dvec3 expected(0.0);
        for (int i = int(b); i > 0; i = m_skeleton.joints[size_t(i)].parent)
            expected += m_skeleton.joints[size_t(i)].acclaim->direction * m_skeleton.joints[size_t(i)].acclaim->length * scale;
        expectNear(positions[b], expected, 1e-12);
    }
}

TEST_F(CmuForwardKinematics, BoneLengthsStayConstantInEveryFrame)
{
    const ForwardKinematics fk(m_skeleton);
    const JointTrajectories joints = fk.computeAll(m_motion);
    ASSERT_EQ(joints.frameCount, 4579);
    const double scale = m_skeleton.metresPerUnit;
    double worst = 0;
    for (int f = 0; f < joints.frameCount; ++f)
        for (size_t b = 1; b < m_skeleton.joints.size(); ++b) {
            const glm::dvec3 d = joints.at(f, int(b)) - joints.at(f, m_skeleton.joints[b].parent);
            const double length = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
            // CMU directions are unit only to about 1e-6, so the exact invariant is the rest
            // length |direction| * length; it must equal length within that rounding.
            const glm::dvec3 rest = m_skeleton.joints[b].acclaim->direction * (m_skeleton.joints[b].acclaim->length * scale);
            const double restLength = std::sqrt(rest.x * rest.x + rest.y * rest.y + rest.z * rest.z);
            EXPECT_NEAR(restLength, m_skeleton.joints[b].acclaim->length * scale, 1e-6 * m_skeleton.joints[b].acclaim->length * scale);
            worst = std::max(worst, std::abs(length - restLength));
        }
    EXPECT_LT(worst, 1e-9);
}

TEST_F(CmuForwardKinematics, SubjectStandsUprightInFrameOne)
{
    const ForwardKinematics fk(m_skeleton);
    std::vector<glm::dvec3> p(m_skeleton.joints.size());
    fk.computeFrame(m_motion.frame(0), m_motion.anglesInDegrees, p);
    const double head = p[size_t(m_skeleton.findJoint("head"))].y;
    const double root = p[0].y;
    const double lfoot = p[size_t(m_skeleton.findJoint("lfoot"))].y;
    const double rfoot = p[size_t(m_skeleton.findJoint("rfoot"))].y;
    const double lhumerus = p[size_t(m_skeleton.findJoint("lhumerus"))].y; // the elbow
    EXPECT_GT(head, root + 0.4);
    EXPECT_GT(root, lfoot + 0.6);
    EXPECT_GT(root, rfoot + 0.6);
    EXPECT_GT(head, lhumerus);
    EXPECT_LT(std::abs(lfoot - rfoot), 0.1); // both feet on the floor while standing
    // An adult subject: head end to foot about 1.5 to 1.9 m.
    EXPECT_GT(head - std::min(lfoot, rfoot), 1.3);
    EXPECT_LT(head - std::min(lfoot, rfoot), 2.0);
}

/// Independent formulation with Eigen 4x4 transforms, BVH style: each bone's frame sits at
/// its parent's end, W_b = W_p * Translate(parent bone vector) * (C M C^-1), end = W_b * v_b.
std::vector<Eigen::Vector3d> eigenFk(const Skeleton& s, std::span<const double> channels)
{
    using Eigen::Affine3d;
    using Eigen::AngleAxisd;
    using Eigen::Vector3d;
    const Vector3d axes[3] = {Vector3d::UnitX(), Vector3d::UnitY(), Vector3d::UnitZ()};
    auto euler = [&](const glm::dvec3& angles, const AxisOrder& order) {
        Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
        for (int axis : order)
            r = AngleAxisd(angles[axis] * kDeg, axes[axis]).toRotationMatrix() * r;
        return r;
    };
    const double scale = s.metresPerUnit;
    std::vector<Affine3d> world(s.joints.size());
    std::vector<Vector3d> ends(s.joints.size());
    const std::vector<int> offsets = s.channelOffsets();
    for (size_t b = 0; b < s.joints.size(); ++b) {
        const Joint& joint = s.joints[b];
        const AcclaimBone& bone = *joint.acclaim;
        const Eigen::Matrix3d c = b == 0 ? euler(s.acclaim->rootOrientation, s.acclaim->rootAxisOrder) : euler(bone.axis, bone.axisOrder);
        Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
        Vector3d translation = Vector3d::Zero();
        for (size_t k = 0; k < joint.channels.size(); ++k) {
            const double v = channels[size_t(offsets[b]) + k];
            switch (joint.channels[k]) {
            case Channel::RX: m = AngleAxisd(v * kDeg, Vector3d::UnitX()).toRotationMatrix() * m; break;
            case Channel::RY: m = AngleAxisd(v * kDeg, Vector3d::UnitY()).toRotationMatrix() * m; break;
            case Channel::RZ: m = AngleAxisd(v * kDeg, Vector3d::UnitZ()).toRotationMatrix() * m; break;
            case Channel::TX: translation.x() = v; break;
            case Channel::TY: translation.y() = v; break;
            case Channel::TZ: translation.z() = v; break;
            case Channel::Length: break;
            }
        }
        Affine3d local = Affine3d::Identity();
        local.linear() = c * m * c.transpose();
        const Vector3d vec = Vector3d(bone.direction.x, bone.direction.y, bone.direction.z) * bone.length * scale;
        if (b == 0) {
            const Vector3d rootPos(s.acclaim->rootPosition.x, s.acclaim->rootPosition.y, s.acclaim->rootPosition.z);
            world[b] = Eigen::Translation3d((rootPos + translation) * scale) * local;
        } else {
            const AcclaimBone& parent = *s.joints[size_t(joint.parent)].acclaim;
            const Vector3d parentVec =
                Vector3d(parent.direction.x, parent.direction.y, parent.direction.z) * parent.length * scale;
            world[b] = world[size_t(joint.parent)] * Eigen::Translation3d(parentVec) * local;
        }
        ends[b] = world[b] * vec;
    }
    return ends;
}

TEST_F(CmuForwardKinematics, AgreesWithAnIndependentEigenComputation)
{
    const ForwardKinematics fk(m_skeleton);
    std::vector<glm::dvec3> p(m_skeleton.joints.size());
    for (int frame : {0, 1, 500, 1234, 2500, 4000, m_motion.frameCount() - 1}) {
        fk.computeFrame(m_motion.frame(frame), m_motion.anglesInDegrees, p);
        const std::vector<Eigen::Vector3d> expected = eigenFk(m_skeleton, m_motion.frame(frame));
        for (size_t b = 0; b < p.size(); ++b) {
            SCOPED_TRACE("frame " + std::to_string(frame) + " bone " + m_skeleton.joints[b].name);
            expectNear(p[b], {expected[b].x(), expected[b].y(), expected[b].z()}, 1e-9);
        }
    }
}

TEST_F(CmuForwardKinematics, SharedSinesAndCosinesGiveTheSamePose)
{
    // The joint-angle features compute sinCos() once and hand it to computeFrame: the pose, the
    // world rotations and rootRotation() must be those of the plain call.
    const ForwardKinematics fk(m_skeleton);
    const size_t bones = m_skeleton.joints.size(), channels = size_t(fk.channelCount());
    std::vector<glm::dvec3> plain(bones), shared(bones);
    std::vector<glm::dmat3> plainRotations(bones), sharedRotations(bones);
    std::vector<double> sines(channels, 0.0), cosines(channels, 1.0);
    for (int frame : {0, 777, m_motion.frameCount() - 1}) {
        fk.computeFrame(m_motion.frame(frame), m_motion.anglesInDegrees, plain, plainRotations);
        fk.sinCos(m_motion.frame(frame), m_motion.anglesInDegrees, sines, cosines);
        fk.computeFrame(m_motion.frame(frame), sines, cosines, shared, sharedRotations);
        for (size_t b = 0; b < bones; ++b) {
            EXPECT_EQ(plain[b], shared[b]) << "frame " << frame << " bone " << b;
            EXPECT_EQ(plainRotations[b], sharedRotations[b]) << "frame " << frame << " bone " << b;
        }
        EXPECT_EQ(fk.rootRotation(sines, cosines), plainRotations[0]);
        // The rotation is a rotation: orthonormal.
        const glm::dmat3 r = plainRotations[size_t(m_skeleton.findJoint("lhumerus"))];
        const glm::dmat3 identity = glm::transpose(r) * r;
        for (int c = 0; c < 3; ++c)
            for (int row = 0; row < 3; ++row)
                EXPECT_NEAR(identity[c][row], c == row ? 1.0 : 0.0, 1e-12);
    }
    std::vector<double> tooShort(channels - 1);
    EXPECT_THROW(fk.sinCos(m_motion.frame(0), true, tooShort, cosines), std::invalid_argument);
    EXPECT_THROW(fk.computeFrame(m_motion.frame(0), tooShort, cosines, shared), std::invalid_argument);
}

} // namespace
} // namespace motioncuts
