// SPDX-License-Identifier: MIT
#include "core/io/bvh_reader.h"

#include "core/io/parse_error.h"
#include "core/skeleton/forward_kinematics.h"
#include "tests/core/io/io_test_util.h"
#include "tests/support/shared_data.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

using namespace motioncuts;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string fixture(const std::string& name) { return (test::testDataDir() / "bvh" / name).string(); }

/// File units as metres and Y up: hand computations stay in the file's numbers.
BvhReadOptions asWritten()
{
    BvhReadOptions options;
    options.metresPerUnit = 1.0;
    options.up = UpAxis::Y;
    return options;
}

struct Pose {
    std::vector<glm::dvec3> tips, origins;
    std::vector<glm::dmat3> rotations;
};

Pose pose(const Clip& clip, int row)
{
    const ForwardKinematics fk(clip.skeleton);
    Pose p;
    const size_t n = clip.skeleton.joints.size();
    p.tips.resize(n);
    p.origins.resize(n);
    p.rotations.resize(n);
    fk.computeFrame(clip.motion.frame(row), clip.motion.anglesInDegrees, p.tips, p.rotations, p.origins);
    return p;
}

glm::dvec3 origin(const Clip& clip, const Pose& p, const std::string& joint)
{
    const int index = clip.skeleton.findJoint(joint);
    EXPECT_GE(index, 0) << joint;
    return index < 0 ? glm::dvec3(std::nan("")) : p.origins[size_t(index)];
}

#define EXPECT_VEC_NEAR(actual, expected, tolerance)                                                                   \
    do {                                                                                                               \
        const glm::dvec3 a_ = (actual), e_ = (expected);                                                               \
        EXPECT_NEAR(a_.x, e_.x, tolerance) << #actual;                                                                 \
        EXPECT_NEAR(a_.y, e_.y, tolerance) << #actual;                                                                 \
        EXPECT_NEAR(a_.z, e_.z, tolerance) << #actual;                                                                 \
    } while (false)

ParseError errorOf(std::string_view text)
{
    try {
        BvhReader::parse(text, "mem.bvh");
    } catch (const ParseError& e) {
        return e;
    }
    return ParseError("", 0, 0, "no error");
}

const std::vector<Channel> kPositions = {Channel::TX, Channel::TY, Channel::TZ};

// ---------------------------------------------------------------------------------------------
// rotation_orders.bvh: a 6-channel root and six 3-channel joints, one per rotation order, each
// with a 0-channel child (half of them written `CHANNELS 0`, half without a CHANNELS line) that
// ends in an End Site.

TEST(BvhReader, RotationOrdersStructureIsAsWritten)
{
    const Clip clip = BvhReader::readFile(fixture("rotation_orders.bvh"), asWritten());
    const Skeleton& s = clip.skeleton;
    EXPECT_EQ(clip.format, ClipFormat::Bvh);
    EXPECT_EQ(clip.motionPath, fixture("rotation_orders.bvh"));
    EXPECT_TRUE(clip.skeletonPath.empty());
    ASSERT_EQ(s.joints.size(), 13u);
    EXPECT_EQ(s.joints[0].name, "Root");
    EXPECT_EQ(s.joints[0].parent, -1);
    EXPECT_EQ(s.joints[0].channels,
        (std::vector<Channel> {Channel::TX, Channel::TY, Channel::TZ, Channel::RZ, Channel::RX, Channel::RY}));
    const char* orders[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};
    const glm::dvec3 offsets[] = {{10, 0, 0}, {0, 10, 0}, {0, 0, 10}, {-10, 0, 0}, {0, -10, 0}, {0, 0, -10}};
    for (int k = 0; k < 6; ++k) {
        const Joint& rot = s.joints[size_t(1 + 2 * k)];
        const Joint& tip = s.joints[size_t(2 + 2 * k)];
        EXPECT_EQ(rot.name, std::string("Rot") + orders[k]);
        EXPECT_EQ(rot.parent, 0);
        EXPECT_EQ(rot.offset, offsets[k]);
        ASSERT_EQ(rot.channels.size(), 3u);
        for (int c = 0; c < 3; ++c)
            EXPECT_EQ(rot.channels[size_t(c)], Channel(int(Channel::RX) + (orders[k][c] - 'X'))) << orders[k];
        EXPECT_FALSE(rot.firstListedRotationFirst); // BVH: the last listed acts first
        EXPECT_FALSE(rot.endSite.has_value());
        EXPECT_EQ(tip.name, std::string("Tip") + orders[k]);
        EXPECT_EQ(tip.parent, 1 + 2 * k);
        EXPECT_EQ(tip.offset, glm::dvec3(1, 2, 3));
        EXPECT_TRUE(tip.channels.empty());
        ASSERT_TRUE(tip.endSite.has_value());
        EXPECT_EQ(*tip.endSite, glm::dvec3(0, 0, 1));
    }
    EXPECT_EQ(s.endSiteCount(), 6);
    EXPECT_EQ(s.channelCount(), 24);
    EXPECT_EQ(s.rootJoint, 0);
    EXPECT_EQ(s.findJoint("rotzxy"), 9); // lookups ignore case

    const Motion& m = clip.motion;
    EXPECT_EQ(m.frameCount(), 4);
    EXPECT_EQ(m.channelCount, 24);
    EXPECT_EQ(m.firstFrame, 1);
    EXPECT_EQ(m.frameNumber(3), 4);
    EXPECT_TRUE(m.anglesInDegrees);
    EXPECT_DOUBLE_EQ(m.fps, 30.0); // Frame Time 0.0333333
    EXPECT_EQ(m.frame(1)[0], 5.0);
    EXPECT_EQ(m.frame(1)[2], 7.0);
    EXPECT_EQ(m.frame(1)[7], -90.0);
    EXPECT_EQ(m.frame(3)[4], -35.0);
    EXPECT_EQ(m.frame(3)[23], 60.0);
}

// Frame 2: the root at (5, 6, 7) unturned; every Rot joint's three listed channels hold 90, -90,
// 180. Listed "A B C" means R = R_A(90) R_B(-90) R_C(180) on column vectors, so the child's
// offset (1, 2, 3) and the End Site (0, 0, 1) land, e.g. for Zrotation Xrotation Yrotation:
//   Ry(180) (1,2,3) = (-1,2,-3);  Rx(-90) (x,y,z) = (x,z,-y) -> (-1,-3,-2);
//   Rz(90) (x,y,z) = (-y,x,z) -> (3,-1,-2)        and (0,0,1) -> (0,0,-1) -> (0,-1,0) -> (1,0,0).
// For Xrotation Yrotation Zrotation: Rz(180) (1,2,3) = (-1,-2,3); Ry(-90) (x,y,z) = (-z,y,x)
// -> (-3,-2,-1); Rx(90) (x,y,z) = (x,-z,y) -> (-3,1,-2); the End Site goes to (-1,0,0).
TEST(BvhReader, EachRotationOrderTurnsTheChildAsBvhSays)
{
    const Clip clip = BvhReader::readFile(fixture("rotation_orders.bvh"), asWritten());
    const Pose p = pose(clip, 1);
    struct Expected {
        const char* order;
        glm::dvec3 rot, tip, end;
    };
    const Expected expected[] = {
        {"XYZ", {15, 6, 7}, {15 - 3, 6 + 1, 7 - 2}, {12 - 1, 7, 5}},
        {"XZY", {5, 16, 7}, {5 + 2, 16 + 3, 7 + 1}, {7, 19 + 1, 8}},
        {"YXZ", {5, 6, 17}, {5 + 2, 6 + 3, 17 + 1}, {7, 9 + 1, 18}},
        {"YZX", {-5, 6, 7}, {-5 - 3, 6 - 1, 7 + 2}, {-8 - 1, 5, 9}},
        {"ZXY", {5, -4, 7}, {5 + 3, -4 - 1, 7 - 2}, {8 + 1, -5, 5}},
        {"ZYX", {5, 6, -3}, {5 + 2, 6 + 3, -3 + 1}, {7, 9 + 1, -2}},
    };
    const ForwardKinematics fk(clip.skeleton);
    const JointTrajectories drawing = fk.computeDrawing(clip.motion);
    ASSERT_EQ(drawing.jointCount, 13 + 6);
    const std::vector<int> parents = fk.drawingParents();
    for (int k = 0; k < 6; ++k) {
        const Expected& e = expected[k];
        SCOPED_TRACE(e.order);
        EXPECT_VEC_NEAR(origin(clip, p, std::string("Rot") + e.order), e.rot, 1e-9);
        EXPECT_VEC_NEAR(origin(clip, p, std::string("Tip") + e.order), e.tip, 1e-9);
        // The End Sites follow the joints in the drawing, in joint order.
        EXPECT_EQ(parents[size_t(13 + k)], 2 + 2 * k);
        EXPECT_VEC_NEAR(drawing.at(1, 13 + k), e.end, 1e-9);
        EXPECT_VEC_NEAR(drawing.at(1, 2 + 2 * k), e.tip, 1e-9);
        // A joint's tip is the end of its first segment: the child for Rot, the End Site for Tip.
        EXPECT_VEC_NEAR(p.tips[size_t(1 + 2 * k)], e.tip, 1e-9);
        EXPECT_VEC_NEAR(p.tips[size_t(2 + 2 * k)], e.end, 1e-9);
    }
    // Frame 1 is the rest pose: everything at its offsets.
    EXPECT_VEC_NEAR(drawing.at(0, 2), glm::dvec3(11, 2, 3), 1e-12);
    EXPECT_VEC_NEAR(drawing.at(0, 13), glm::dvec3(11, 2, 4), 1e-12);
}

// Frame 3: only the root turns, "Zrotation Xrotation Yrotation" = 90 90 0, R = Rz(90) Rx(90):
// (x,y,z) -> Rx -> (x,-z,y) -> Rz -> (z,x,y). (The reverse product would give (-y,-z,x).)
TEST(BvhReader, RootRotationTurnsTheWholeFigure)
{
    const Clip clip = BvhReader::readFile(fixture("rotation_orders.bvh"), asWritten());
    const Pose p = pose(clip, 2);
    EXPECT_VEC_NEAR(origin(clip, p, "Root"), glm::dvec3(0, 0, 0), 1e-12);
    EXPECT_VEC_NEAR(origin(clip, p, "RotXYZ"), glm::dvec3(0, 10, 0), 1e-9);
    EXPECT_VEC_NEAR(origin(clip, p, "RotYXZ"), glm::dvec3(10, 0, 0), 1e-9);
    EXPECT_VEC_NEAR(origin(clip, p, "RotXZY"), glm::dvec3(0, 0, 10), 1e-9);
    EXPECT_VEC_NEAR(origin(clip, p, "TipXYZ"), glm::dvec3(3, 11, 2), 1e-9);
    const glm::dmat3& g = p.rotations[0];
    EXPECT_VEC_NEAR(g * glm::dvec3(1, 2, 3), glm::dvec3(3, 1, 2), 1e-12);
}

// Frame 4, angles with no symmetry: against Eigen's axis-angle products, listed order left to
// right, for every joint's world rotation and origin.
TEST(BvhReader, GenericAnglesComposeInListedOrder)
{
    const Clip clip = BvhReader::readFile(fixture("rotation_orders.bvh"), asWritten());
    const Pose p = pose(clip, 3);
    auto turn = [](char axis, double degrees) {
        const Eigen::Vector3d unit = axis == 'X' ? Eigen::Vector3d::UnitX()
            : axis == 'Y'                        ? Eigen::Vector3d::UnitY()
                                                 : Eigen::Vector3d::UnitZ();
        return Eigen::Matrix3d(Eigen::AngleAxisd(degrees * kDeg, unit));
    };
    const Eigen::Matrix3d root = turn('Z', 20) * turn('X', -35) * turn('Y', 50);
    const Eigen::Vector3d rootAt(1, 2, 3);
    const char* orders[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};
    const double angles[] = {30, 45, 60};
    for (int k = 0; k < 6; ++k) {
        SCOPED_TRACE(orders[k]);
        Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
        for (int c = 0; c < 3; ++c)
            m = m * turn(orders[k][c], angles[c]);
        const Joint& rot = clip.skeleton.joints[size_t(1 + 2 * k)];
        const Eigen::Vector3d rotAt = rootAt + root * Eigen::Vector3d(rot.offset.x, rot.offset.y, rot.offset.z);
        const Eigen::Vector3d tipAt = rotAt + root * m * Eigen::Vector3d(1, 2, 3);
        EXPECT_VEC_NEAR(p.origins[size_t(1 + 2 * k)], glm::dvec3(rotAt.x(), rotAt.y(), rotAt.z()), 1e-9);
        EXPECT_VEC_NEAR(p.origins[size_t(2 + 2 * k)], glm::dvec3(tipAt.x(), tipAt.y(), tipAt.z()), 1e-9);
        const Eigen::Matrix3d world = root * m;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(p.rotations[size_t(1 + 2 * k)][c][r], world(r, c), 1e-12);
    }
}

// ---------------------------------------------------------------------------------------------
// mixamo_crlf.bvh: CRLF, tabs and runs of spaces, names with colons, spaces and dots, positions
// on a non-root joint, -1.2e-05 / +2 / .25 / -.5 / 1E-3, 120 fps, no newline after the last line.

TEST(BvhReader, MixamoStyleNamesCrlfAndTabs)
{
    const Clip clip = BvhReader::readFile(fixture("mixamo_crlf.bvh"), asWritten());
    const Skeleton& s = clip.skeleton;
    ASSERT_EQ(s.joints.size(), 5u);
    const char* names[] = {"mixamorig:Hips", "mixamorig:Spine", "mixamorig:Head", "Left Up Leg", "Bip01 L.Foot"};
    const int parents[] = {-1, 0, 1, 0, 3};
    for (size_t j = 0; j < 5; ++j) {
        EXPECT_EQ(s.joints[j].name, names[j]);
        EXPECT_EQ(s.joints[j].parent, parents[j]);
    }
    EXPECT_EQ(s.findJoint("Bip01 L.Foot"), 4);
    EXPECT_EQ(s.joints[0].offset, glm::dvec3(0, 100, 0));
    EXPECT_EQ(s.joints[1].offset, glm::dvec3(0, 10.5, -1.2e-05));
    EXPECT_EQ(s.joints[0].channels,
        (std::vector<Channel> {Channel::TX, Channel::TY, Channel::TZ, Channel::RZ, Channel::RY, Channel::RX}));
    EXPECT_EQ(s.joints[1].channels,
        (std::vector<Channel> {Channel::TX, Channel::TY, Channel::TZ, Channel::RY, Channel::RX, Channel::RZ}));
    EXPECT_EQ(s.joints[3].channels, (std::vector<Channel> {Channel::RX, Channel::RZ, Channel::RY}));
    EXPECT_EQ(s.joints[4].channels, (std::vector<Channel> {Channel::RY, Channel::RZ, Channel::RX}));
    ASSERT_TRUE(s.joints[2].endSite && s.joints[4].endSite);
    EXPECT_EQ(*s.joints[2].endSite, glm::dvec3(0, 8.25, 0));
    EXPECT_EQ(*s.joints[4].endSite, glm::dvec3(0, -5, 12));
    EXPECT_FALSE(s.joints[0].endSite || s.joints[1].endSite || s.joints[3].endSite);

    const Motion& m = clip.motion;
    EXPECT_DOUBLE_EQ(m.fps, 120.0); // Frame Time 0.0083333
    ASSERT_EQ(m.frameCount(), 3);
    ASSERT_EQ(m.channelCount, 21);
    EXPECT_EQ(m.frame(1)[2], -1.2e-05);
    EXPECT_EQ(m.frame(1)[4], 90.0);
    const double last[]
        = {2, 98.5, 0.25, 10, -20, 5, -0.5, 12.5, 1e-3, -1.2e-05, 3.5, -4, 7, 8, 9, -10, 11, -12, 13, 14, -15};
    for (size_t c = 0; c < 21; ++c)
        EXPECT_EQ(m.frame(2)[c], last[c]) << c; // the final line has no newline
}

// A joint's position channels replace its OFFSET (Spine: offset y 10.5, channel 12 -> 12 above
// the hips, not 22.5); rotations act on the children's offsets.
TEST(BvhReader, PositionChannelsReplaceTheOffsetOnAnyJoint)
{
    const Clip clip = BvhReader::readFile(fixture("mixamo_crlf.bvh"), asWritten());
    const Pose rest = pose(clip, 0);
    EXPECT_VEC_NEAR(origin(clip, rest, "mixamorig:Hips"), glm::dvec3(0, 100, 0), 1e-12);
    EXPECT_VEC_NEAR(origin(clip, rest, "mixamorig:Spine"), glm::dvec3(0, 112, 0), 1e-12);
    EXPECT_VEC_NEAR(origin(clip, rest, "mixamorig:Head"), glm::dvec3(0, 132, 0), 1e-12);
    EXPECT_VEC_NEAR(origin(clip, rest, "Left Up Leg"), glm::dvec3(9.5, 95, 0), 1e-12);
    EXPECT_VEC_NEAR(origin(clip, rest, "Bip01 L.Foot"), glm::dvec3(9.5, 5, 0), 1e-12);
    EXPECT_VEC_NEAR(rest.tips[4], glm::dvec3(9.5, 0, 12), 1e-12); // the foot's End Site
    EXPECT_VEC_NEAR(rest.tips[2], glm::dvec3(0, 140.25, 0), 1e-12); // the head's End Site

    // Frame 2: hips at (1.5, 99, -1.2e-05), "Zrotation Yrotation Xrotation" = 0 90 0: Ry(90)
    // (x,y,z) -> (z,y,-x) turns the spine's (0,12,0) not at all and the leg's (9.5,-5,0) to (0,-5,-9.5).
    const Pose turned = pose(clip, 1);
    EXPECT_VEC_NEAR(origin(clip, turned, "mixamorig:Hips"), glm::dvec3(1.5, 99, -1.2e-05), 1e-12);
    EXPECT_VEC_NEAR(origin(clip, turned, "mixamorig:Spine"), glm::dvec3(1.5, 111, -1.2e-05), 1e-9);
    EXPECT_VEC_NEAR(origin(clip, turned, "Left Up Leg"), glm::dvec3(1.5, 94, -9.500012), 1e-9);
    EXPECT_VEC_NEAR(turned.tips[4], glm::dvec3(1.5 + 12, 94 - 90 - 5, -9.500012), 1e-9);
}

// ---------------------------------------------------------------------------------------------
// root_without_positions.bvh: a rotation-only ROOT (its OFFSET places it), a joint with three
// position channels and none for rotation, a joint with one position channel (Yposition).

TEST(BvhReader, RootWithoutPositionsStaysAtItsOffset)
{
    const Clip clip = BvhReader::readFile(fixture("root_without_positions.bvh"), asWritten());
    const Skeleton& s = clip.skeleton;
    ASSERT_EQ(s.joints.size(), 3u);
    EXPECT_EQ(s.joints[0].channels, (std::vector<Channel> {Channel::RY, Channel::RX, Channel::RZ}));
    EXPECT_EQ(s.joints[1].channels, kPositions);
    EXPECT_EQ(s.joints[2].channels, (std::vector<Channel> {Channel::TY}));
    EXPECT_EQ(s.rootJoint, 0);
    EXPECT_DOUBLE_EQ(clip.motion.fps, 30.0);
    ASSERT_EQ(clip.motion.frameCount(), 2);

    const Pose rest = pose(clip, 0);
    EXPECT_VEC_NEAR(rest.origins[0], glm::dvec3(1, 2, 3), 1e-12);
    EXPECT_VEC_NEAR(rest.origins[1], glm::dvec3(1, 7, 3), 1e-12);
    EXPECT_VEC_NEAR(rest.origins[2], glm::dvec3(4, 2, 3), 1e-12);
    // Frame 2: Yrotation 90 at the root, Slider at (2, 5, 0), Lift's Yposition 4 (its x stays 3
    // from the OFFSET). Ry(90) (x,y,z) -> (z,y,-x).
    const Pose turned = pose(clip, 1);
    EXPECT_VEC_NEAR(turned.origins[0], glm::dvec3(1, 2, 3), 1e-12);
    EXPECT_VEC_NEAR(turned.origins[1], glm::dvec3(1, 7, 1), 1e-9);
    EXPECT_VEC_NEAR(turned.tips[1], glm::dvec3(1, 8, 1), 1e-9);
    EXPECT_VEC_NEAR(turned.origins[2], glm::dvec3(1, 6, 0), 1e-9);
    EXPECT_VEC_NEAR(turned.tips[2], glm::dvec3(1, 6, -1), 1e-9);
}

// ---------------------------------------------------------------------------------------------
// Root, unit and up axis: small walking figures (Reference > Hips > legs, spine, head; 170 units
// tall in cm, 1.7 in m, 66.9 in inches, 1,700 in mm lying along X at rest, and Z up in cm).

struct FigureCase {
    const char* file;
    double metresPerUnit;
    UpAxis up;
};

class BvhFigure : public ::testing::TestWithParam<FigureCase> { };

TEST_P(BvhFigure, GuessesUnitUpAxisAndRootAndStandsUpright)
{
    const FigureCase& c = GetParam();
    const Clip clip = BvhReader::readFile(fixture(c.file));
    EXPECT_EQ(clip.skeleton.metresPerUnit, c.metresPerUnit);
    EXPECT_EQ(clip.skeleton.up, c.up);
    // The Reference joint on top never moves: the Hips are the clip's root.
    EXPECT_EQ(clip.skeleton.joints[0].name, "Reference");
    EXPECT_EQ(clip.skeleton.rootJoint, clip.skeleton.findJoint("Hips"));
    const ForwardKinematics fk(clip.skeleton);
    const JointTrajectories points = fk.computeDrawing(clip.motion);
    const int hips = clip.skeleton.findJoint("Hips"), head = clip.skeleton.findJoint("Head");
    for (int f = 0; f < points.frameCount; ++f) {
        SCOPED_TRACE(f);
        // In metres and Y up whatever the file: the head 0.65 m above the hips (spine + neck),
        // the feet's End Sites (the last two points) within 6 cm of the floor.
        EXPECT_NEAR(points.at(f, head).y - points.at(f, hips).y, 0.65, 0.015);
        double lowest = 1e9;
        for (int j = 1; j < points.jointCount; ++j) // all but the Reference joint at the origin
            lowest = std::min(lowest, points.at(f, j).y);
        EXPECT_NEAR(lowest, 0.0, 0.02);
        EXPECT_NEAR(
            std::min(points.at(f, points.jointCount - 1).y, points.at(f, points.jointCount - 2).y), lowest, 1e-9);
    }
    // Walking forward 20 cm a frame (+Z in the Y-up files, -Y in the Z-up one, +Z once turned).
    EXPECT_NEAR(points.at(3, hips).z - points.at(0, hips).z, 0.6, 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Units, BvhFigure,
    ::testing::Values(FigureCase {"figure_cm.bvh", 0.01, UpAxis::Y}, FigureCase {"figure_m.bvh", 1.0, UpAxis::Y},
        FigureCase {"figure_in.bvh", 0.0254, UpAxis::Y}, FigureCase {"figure_mm_rest_along_x.bvh", 0.001, UpAxis::Y},
        FigureCase {"figure_z_up_cm.bvh", 0.01, UpAxis::Z}),
    [](const ::testing::TestParamInfo<FigureCase>& param) {
        const std::string name = param.param.file;
        return name.substr(0, name.find('.'));
    });

TEST(BvhReader, OptionsOverrideTheGuesses)
{
    BvhReadOptions options;
    options.metresPerUnit = 0.0254;
    const Clip inches = BvhReader::readFile(fixture("figure_cm.bvh"), options);
    EXPECT_EQ(inches.skeleton.metresPerUnit, 0.0254);
    EXPECT_EQ(inches.skeleton.up, UpAxis::Y);

    options = {};
    options.up = UpAxis::Y;
    const Clip yUp = BvhReader::readFile(fixture("figure_z_up_cm.bvh"), options);
    EXPECT_EQ(yUp.skeleton.up, UpAxis::Y);
    // Taken as Y up, the figure's height along Y is its depth (~30 cm): no unit of a 1.7 m
    // person gives that, the nearest on a log scale is inches.
    EXPECT_NE(yUp.skeleton.metresPerUnit, 0.01);

    options.up = UpAxis::Z;
    options.metresPerUnit = 1.0;
    const Clip both = BvhReader::readFile(fixture("figure_cm.bvh"), options);
    EXPECT_EQ(both.skeleton.up, UpAxis::Z);
    EXPECT_EQ(both.skeleton.metresPerUnit, 1.0);
}

TEST(BvhReader, BadOptionsAreContractViolations)
{
    const std::string text = test::readAll(fixture("figure_cm.bvh"));
    for (double unit : {0.0, -0.01, std::nan(""), double(INFINITY)}) {
        BvhReadOptions options;
        options.metresPerUnit = unit;
        EXPECT_THROW(BvhReader::parse(text, "figure.bvh", options), std::invalid_argument) << unit;
    }
}

// ---------------------------------------------------------------------------------------------
// Forms seen in the wild that the fixtures above do not show.

TEST(BvhReader, BraceOnTheNameLineGluedHeaderValuesAndLowerCaseKeywords)
{
    const Clip clip
        = BvhReader::parse("hierarchy\nroot Hips {\n offset 0 0 0\n channels 3 xposition yposition zposition\n"
                           " joint Spine {\n  offset 0 1 0\n  end site {\n   offset 0 1 0\n  }\n }\n}\n"
                           "motion\nframes:2\nframe time:0.04\n0 0 0\n1 2 3\n",
            "lower.bvh", asWritten());
    ASSERT_EQ(clip.skeleton.joints.size(), 2u);
    EXPECT_EQ(clip.skeleton.joints[0].name, "Hips");
    EXPECT_EQ(clip.skeleton.joints[1].name, "Spine");
    EXPECT_TRUE(clip.skeleton.joints[1].endSite.has_value());
    EXPECT_EQ(clip.motion.frameCount(), 2);
    EXPECT_DOUBLE_EQ(clip.motion.fps, 25.0);
    EXPECT_EQ(clip.motion.frame(1)[2], 3.0);
}

TEST(BvhReader, FrameTimesThatAreNotWholeRatesAreKept)
{
    const std::string head = "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n}\nMOTION\nFrames: 1\n";
    EXPECT_NEAR(BvhReader::parse(head + "Frame Time: 0.0333667\n5\n", "ntsc.bvh").motion.fps, 29.97, 1e-3);
    EXPECT_NE(BvhReader::parse(head + "Frame Time: 0.0333667\n5\n", "ntsc.bvh").motion.fps, 30.0);
    EXPECT_DOUBLE_EQ(BvhReader::parse(head + "Frame Time: 0.016667\n5\n", "60.bvh").motion.fps, 60.0);
    EXPECT_DOUBLE_EQ(BvhReader::parse(head + "Frame Time: 2\n5\n", "slow.bvh").motion.fps, 0.5);
}

TEST(BvhReader, ZeroFramesGiveAnEmptyMotion)
{
    const Clip clip
        = BvhReader::parse("HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n}\nMOTION\nFrames: 0\n"
                           "Frame Time: 0.01\n",
            "pose.bvh");
    EXPECT_EQ(clip.motion.frameCount(), 0);
    EXPECT_EQ(clip.skeleton.rootJoint, 0);
}

// A single frame never changes: the root is the topmost joint away from its rest values.
TEST(BvhReader, SingleFrameRootIsTheTopJointOffItsRestPose)
{
    const Clip clip
        = BvhReader::parse("HIERARCHY\nROOT Ref\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\n"
                           "JOINT Hips\n{\nOFFSET 0 90 0\nCHANNELS 6 Xposition Yposition Zposition "
                           "Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 1 0\n}\n}\n}\n"
                           "MOTION\nFrames: 1\nFrame Time: 0.01\n0 0 0 0 90 0 5 0 0\n",
            "one.bvh");
    EXPECT_EQ(clip.skeleton.rootJoint, 1);
}

TEST(BvhReader, DeepHierarchyDoesNotOverflowTheStack)
{
    constexpr int kDepth = 20000;
    std::string text = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n";
    for (int d = 1; d < kDepth; ++d)
        text += "JOINT j" + std::to_string(d) + "\n{\nOFFSET 0 1 0\n";
    text += "End Site\n{\nOFFSET 0 1 0\n}\n";
    for (int d = 0; d < kDepth; ++d)
        text += "}\n";
    text += "MOTION\nFrames: 2\nFrame Time: 0.01\n0\n1\n";
    const Clip clip = BvhReader::parse(text, "deep.bvh");
    EXPECT_EQ(clip.skeleton.joints.size(), size_t(kDepth));
    EXPECT_EQ(clip.skeleton.joints.back().parent, kDepth - 2);
}

// ---------------------------------------------------------------------------------------------
// Bad input in memory (the broken files of tests/data/broken/bvh_*.bvh are checked by
// broken_file_corpus_test): what only a string can show.

TEST(BvhReader, HugeFrameCountIsRefusedBeforeAllocating)
{
    std::string text = "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n}\n"
                       "MOTION\nFrames: 2000000000\nFrame Time: 0.01\n0 0 0\n";
    const auto start = std::chrono::steady_clock::now();
    const ParseError e = errorOf(text);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
    EXPECT_EQ(e.line(), 8);
    EXPECT_NE(e.message().find("'Frames: 2000000000' cannot fit in the"), std::string::npos) << e.what();
    const ParseError beyondInt = errorOf("HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n}\n"
                                         "MOTION\nFrames: 99999999999\nFrame Time: 0.01\n0\n");
    EXPECT_EQ(beyondInt.line(), 8);
    EXPECT_EQ(beyondInt.column(), 9);
    EXPECT_NE(beyondInt.message().find("beyond"), std::string::npos) << beyondInt.what();
}

TEST(BvhReader, ExtraBraceOnTheLastHierarchyLineIsUnbalanced)
{
    const ParseError e = errorOf("HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n} }\nMOTION\nFrames: 1\n"
                                 "Frame Time: 0.01\n0\n");
    EXPECT_EQ(e.line(), 6);
    EXPECT_EQ(e.column(), 3);
    EXPECT_NE(e.message().find("unbalanced"), std::string::npos) << e.what();
}

TEST(BvhReader, UnderflowingValueIsZero)
{
    const Clip clip = BvhReader::parse("HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 2 Xrotation Yrotation\n}\nMOTION\n"
                                       "Frames: 1\nFrame Time: 0.01\n1e-400 -2.5E-310\n",
        "tiny.bvh");
    EXPECT_EQ(clip.motion.frame(0)[0], 0.0);
    EXPECT_EQ(clip.motion.frame(0)[1], -2.5e-310); // subnormal, still representable
}

TEST(BvhReader, OutOfRangeNumberSaysSo)
{
    const ParseError e = errorOf("HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 2 Xrotation Yrotation\n}\nMOTION\n"
                                 "Frames: 1\nFrame Time: 0.01\n0 1e400\n");
    EXPECT_EQ(e.line(), 10);
    EXPECT_EQ(e.column(), 3);
    EXPECT_NE(e.message().find("'1e400' is beyond 1e6"), std::string::npos) << e.what();
}

TEST(BvhReader, TruncatedHeadersNameWhatIsMissing)
{
    const std::string hierarchy = "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n}\n";
    EXPECT_NE(errorOf(hierarchy + "MOTION\n").message().find("expected 'Frames: N'"), std::string::npos);
    EXPECT_NE(errorOf(hierarchy + "MOTION\nFrames: 1\n").message().find("expected 'Frame Time: T'"), std::string::npos);
    EXPECT_NE(errorOf(hierarchy + "MOTION\nFrames:\n").message().find("needs its value"), std::string::npos);
    EXPECT_NE(errorOf(hierarchy + "MOTION\nFrames: 1\nFrame Time: 0.01 s\n0\n").message().find("unexpected 's'"),
        std::string::npos);
    EXPECT_NE(errorOf("HIERARCHY\nROOT\n{\n").message().find("ROOT needs a name"), std::string::npos);
    EXPECT_NE(
        errorOf("HIERARCHY\nROOT a\n{\nOFFSET 0 0\n").message().find("OFFSET needs three numbers"), std::string::npos);
    EXPECT_NE(errorOf("HIERARCHY\nROOT a\n{\nCHANNELS 1 Xrotation\n}\nMOTION\n").message().find("has no OFFSET"),
        std::string::npos);
    const ParseError binary = errorOf(std::string("HIERARCHY\nROOT a\0\n", 18));
    EXPECT_NE(binary.message().find("binary data"), std::string::npos);
}

TEST(BvhReader, MissingFileIsParseError) { EXPECT_THROW(BvhReader::readFile("/nonexistent/clip.bvh"), ParseError); }

// ---------------------------------------------------------------------------------------------
// Real data: the 90 Bandai Namco dataset-2 clips (30 fps, 22 joints of 6 channels, cm, Y up,
// a motionless joint_Root above the Hips).

std::vector<std::filesystem::path> bandaiFiles()
{
    std::vector<std::filesystem::path> files;
    const std::filesystem::path dir = test::sharedFile("bandai/dataset-2");
    if (!std::filesystem::is_directory(dir))
        return files;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        if (entry.path().extension() == ".bvh")
            files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

/// Counted without the reader: the non-blank lines after the "Frame Time" line.
int motionLinesAfterFrameTime(const std::filesystem::path& path, std::string& frameTimeLine)
{
    std::ifstream in(path, std::ios::binary);
    std::string line;
    bool inMotion = false;
    int count = 0;
    while (std::getline(in, line)) {
        if (!inMotion) {
            if (line.rfind("Frame Time", 0) == 0) {
                inMotion = true;
                frameTimeLine = line;
            }
            continue;
        }
        if (line.find_first_not_of(" \t\r") != std::string::npos)
            ++count;
    }
    return count;
}

TEST(BvhReader, ReadsEveryBandaiClip)
{
    MOTIONCUTS_REQUIRE_SHARED(test::sharedFile("bandai/dataset-2"));
    const std::vector<std::filesystem::path> files = bandaiFiles();
    ASSERT_EQ(files.size(), 90u);
    for (const auto& path : files) {
        SCOPED_TRACE(path.filename().string());
        const Clip clip = BvhReader::readFile(path.string());
        const Skeleton& s = clip.skeleton;
        const Motion& m = clip.motion;
        std::string frameTimeLine;
        EXPECT_EQ(m.frameCount(), motionLinesAfterFrameTime(path, frameTimeLine));
        EXPECT_EQ(frameTimeLine, "Frame Time:\t0.0333333");
        EXPECT_GE(m.frameCount(), 37);
        EXPECT_DOUBLE_EQ(m.fps, 30.0);
        ASSERT_EQ(s.joints.size(), 22u);
        EXPECT_EQ(m.channelCount, 22 * 6);
        EXPECT_EQ(s.endSiteCount(), 5); // head, hands, toes
        EXPECT_EQ(s.joints[0].name, "joint_Root");
        for (int f = 0; f < m.frameCount(); ++f)
            for (int c = 0; c < 6; ++c)
                ASSERT_EQ(m.frame(f)[size_t(c)], 0.0) << "joint_Root moves in row " << f;
        EXPECT_EQ(s.rootJoint, s.findJoint("Hips"));
        EXPECT_EQ(s.rootJoint, 1);
        EXPECT_EQ(s.metresPerUnit, 0.01);
        EXPECT_EQ(s.up, UpAxis::Y);

        const ForwardKinematics fk(s);
        const JointTrajectories points = fk.computeDrawing(m);
        const int hips = s.findJoint("Hips"), head = s.findJoint("Head");
        const int feet[] = {s.findJoint("Foot_L"), s.findJoint("Foot_R"), s.findJoint("Toes_L"), s.findJoint("Toes_R")};
        for (int f = 0; f < points.frameCount; ++f) {
            const double above = points.at(f, head).y - points.at(f, hips).y;
            ASSERT_GT(above, 0.3) << "row " << f;
            ASSERT_LT(above, 0.9) << "row " << f;
            double lowest = 1e9, lowestFoot = 1e9;
            for (int j = 1; j < points.jointCount; ++j) // the body: all but joint_Root at the origin
                lowest = std::min(lowest, points.at(f, j).y);
            for (int j : feet)
                lowestFoot = std::min(lowestFoot, points.at(f, j).y);
            // The toes' End Sites are at their joints (offset 0), so the joints are the feet:
            // the lowest of the body, on a floor at y = 0 (ankles and toes 4-20 cm up), the hips
            // a leg's length above them (0.74-0.90 m measured over all frames).
            ASSERT_LT(lowestFoot - lowest, 0.05) << "row " << f;
            ASSERT_GT(lowestFoot, 0.0) << "row " << f;
            ASSERT_LT(lowestFoot, 0.3) << "row " << f;
            ASSERT_GT(points.at(f, hips).y - lowestFoot, 0.6) << "row " << f;
            ASSERT_LT(points.at(f, hips).y - lowestFoot, 1.0) << "row " << f;
        }
    }
}

} // namespace
