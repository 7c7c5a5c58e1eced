// SPDX-License-Identifier: MIT
#include "core/skeleton/clip_conventions.h"

#include "core/io/bvh_reader.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

namespace motioncuts {
namespace {

std::string fixtureText(const std::string& name)
{
    std::ifstream in(test::testDataDir() / "bvh" / name, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// A figure read with its unit and up axis fixed, so the guesses below are computed afresh.
Clip figure(const std::string& name, UpAxis up = UpAxis::Y)
{
    BvhReadOptions options;
    options.metresPerUnit = 1.0;
    options.up = up;
    return BvhReader::parse(fixtureText(name), name, options);
}

Joint joint(const std::string& name, int parent, std::vector<Channel> channels)
{
    Joint j;
    j.name = name;
    j.parent = parent;
    j.channels = std::move(channels);
    j.translationReplacesOffset = true;
    j.firstListedRotationFirst = false;
    return j;
}

Motion motion(int channels, std::vector<double> values)
{
    Motion m;
    m.channelCount = channels;
    m.values = std::move(values);
    return m;
}

// Reference > A > A1 and Reference > B, one rotation channel each: joint order visits A1 (deep)
// before B (one step down).
Skeleton branches()
{
    Skeleton s;
    s.joints = {joint("Reference", -1, {Channel::RX}), joint("A", 0, {Channel::RX}), joint("A1", 1, {Channel::RX}),
        joint("B", 0, {Channel::RX})};
    return s;
}

TEST(TopMovingJoint, IsTheMovingJointNearestTheTop)
{
    const Skeleton s = branches();
    EXPECT_EQ(topMovingJoint(s, motion(4, {0, 0, 0, 0, 0, 0, 5, 0})), 2); // only A1 moves
    EXPECT_EQ(topMovingJoint(s, motion(4, {0, 0, 0, 0, 0, 0, 5, 7})), 3); // A1 and B: B is higher
    EXPECT_EQ(topMovingJoint(s, motion(4, {1, 0, 0, 0, 2, 0, 5, 7})), 0); // the top itself moves
    // Frames that never change: the topmost joint off its rest value.
    EXPECT_EQ(topMovingJoint(s, motion(4, {0, 1, 2, 3, 0, 1, 2, 3})), 1);
    EXPECT_EQ(topMovingJoint(s, motion(4, {0, 0, 2, 3, 0, 0, 2, 3})), 3);
    EXPECT_EQ(topMovingJoint(s, motion(4, {5, 1, 2, 3, 5, 1, 2, 3})), 0);
}

TEST(TopMovingJoint, StillOrSingleFrameClipsUseTheRestPose)
{
    Skeleton s = branches();
    EXPECT_EQ(topMovingJoint(s, motion(4, {0, 0, 0, 0})), 0); // at rest: nothing moves
    EXPECT_EQ(topMovingJoint(s, motion(4, {0, 0, 30, 0})), 2); // A1 off its rest pose
    EXPECT_EQ(topMovingJoint(s, motion(4, {0, 9, 30, 0})), 1);
    // Position channels that replace the offset are at rest when they repeat it.
    s.joints[1].channels = {Channel::TY};
    s.joints[1].offset = {0, 90, 0};
    EXPECT_EQ(topMovingJoint(s, motion(4, {0, 90, 0, 0})), 0);
    EXPECT_EQ(topMovingJoint(s, motion(4, {0, 91, 0, 0})), 1);
    EXPECT_EQ(topMovingJoint(s, motion(4, {})), 0); // no frames
    EXPECT_EQ(topMovingJoint(s, motion(3, {0, 1, 2})), 0); // a motion of another skeleton
}

TEST(ClipConventions, FigureHeightsInTheirUnits)
{
    // 170 units in cm (95 hips + 25 spine + 40 head + 10 End Site, the stance foot's End Site
    // on the floor), less a spine tilt of at most 9 degrees.
    EXPECT_NEAR(
        medianBodyHeight(figure("figure_cm.bvh").skeleton, figure("figure_cm.bvh").motion, UpAxis::Y), 170, 1.0);
    const Clip m = figure("figure_m.bvh");
    EXPECT_NEAR(medianBodyHeight(m.skeleton, m.motion, UpAxis::Y), 1.70, 0.01);
    const Clip in = figure("figure_in.bvh");
    EXPECT_NEAR(medianBodyHeight(in.skeleton, in.motion, UpAxis::Y), 170 / 2.54, 0.4);
    const Clip mm = figure("figure_mm_rest_along_x.bvh");
    EXPECT_NEAR(medianBodyHeight(mm.skeleton, mm.motion, UpAxis::Y), 1700, 10);
    const Clip z = figure("figure_z_up_cm.bvh", UpAxis::Z);
    EXPECT_NEAR(medianBodyHeight(z.skeleton, z.motion, UpAxis::Z), 170, 1.0);
    EXPECT_LT(medianBodyHeight(z.skeleton, z.motion, UpAxis::Y), 60); // its depth
}

TEST(ClipConventions, GuessesTheUnitOfAPersonsHeight)
{
    struct Case {
        const char* file;
        double unit;
    };
    for (const Case& c : {Case {"figure_cm.bvh", 0.01}, Case {"figure_m.bvh", 1.0}, Case {"figure_in.bvh", 0.0254},
             Case {"figure_mm_rest_along_x.bvh", 0.001}}) {
        const Clip clip = figure(c.file);
        EXPECT_EQ(guessMetresPerUnit(clip.skeleton, clip.motion, UpAxis::Y), c.unit) << c.file;
    }
    const Clip z = figure("figure_z_up_cm.bvh", UpAxis::Z);
    EXPECT_EQ(guessMetresPerUnit(z.skeleton, z.motion, UpAxis::Z), 0.01);
    // Nothing to measure: centimetres, the most common BVH unit.
    Clip empty = figure("figure_cm.bvh");
    empty.motion.values.clear();
    EXPECT_EQ(guessMetresPerUnit(empty.skeleton, empty.motion, UpAxis::Y), 0.01);
}

// The figure lying along X at rest stands only in its frames: from the rest pose (every
// rotation 0) the body would be 200 mm "tall" (the hips' width) and pass for centimetres.
TEST(ClipConventions, MeasuresPosedFramesNotTheRestPose)
{
    const Clip clip = figure("figure_mm_rest_along_x.bvh");
    Motion rest = clip.motion;
    for (int f = 0; f < rest.frameCount(); ++f)
        for (int c = 9; c < rest.channelCount; ++c) // all rotations; the Hips keep their place
            rest.values[size_t(f) * size_t(rest.channelCount) + size_t(c)] = 0.0;
    EXPECT_LT(medianBodyHeight(clip.skeleton, rest, UpAxis::Y), 250);
    EXPECT_NE(guessMetresPerUnit(clip.skeleton, rest, UpAxis::Y), 0.001);
    EXPECT_EQ(guessMetresPerUnit(clip.skeleton, clip.motion, UpAxis::Y), 0.001);
}

// A fixed top joint far from the body (the Reference at the world origin, the figure raised
// 10 m above it) is no part of it: counted, the figure would be 1,170 units tall (millimetres).
TEST(ClipConventions, FixedJointAboveTheRootIsNotMeasured)
{
    const std::string text = fixtureText("figure_cm.bvh");
    std::string raised;
    bool inMotion = false;
    for (size_t start = 0; start < text.size();) {
        const size_t end = text.find('\n', start);
        std::string line = text.substr(start, end - start);
        start = end == std::string::npos ? text.size() : end + 1;
        if (inMotion) { // the Hips' Yposition is the 8th value
            size_t at = 0;
            for (int k = 0; k < 7; ++k)
                at = line.find(' ', at) + 1;
            ASSERT_EQ(line.substr(at, 3), "95 ");
            line.replace(at, 2, "1095");
        }
        inMotion = inMotion || line.rfind("Frame Time", 0) == 0;
        raised += line + "\n";
    }
    BvhReadOptions options;
    options.up = UpAxis::Y;
    options.metresPerUnit = 1.0;
    const Clip clip = BvhReader::parse(raised, "raised.bvh", options);
    ASSERT_EQ(clip.skeleton.rootJoint, 1);
    ASSERT_EQ(clip.motion.frame(0)[7], 1095.0);
    EXPECT_NEAR(medianBodyHeight(clip.skeleton, clip.motion, UpAxis::Y), 170, 1.0);
    EXPECT_EQ(guessMetresPerUnit(clip.skeleton, clip.motion, UpAxis::Y), 0.01);
}

TEST(ClipConventions, DetectsTheUpAxis)
{
    for (const char* file : {"figure_cm.bvh", "figure_m.bvh", "figure_in.bvh", "figure_mm_rest_along_x.bvh"}) {
        const Clip clip = figure(file);
        EXPECT_EQ(detectUpAxis(clip.skeleton, clip.motion), UpAxis::Y) << file;
    }
    const Clip z = figure("figure_z_up_cm.bvh");
    EXPECT_EQ(detectUpAxis(z.skeleton, z.motion), UpAxis::Z);
}

TEST(ClipConventions, OnePassGuessAgreesWithTheSeparateGuesses)
{
    const Clip z = figure("figure_z_up_cm.bvh");
    const UpAndUnit detected = guessUpAndUnit(z.skeleton, z.motion);
    EXPECT_EQ(detected.up, UpAxis::Z);
    EXPECT_EQ(detected.metresPerUnit, 0.01);
    const UpAndUnit given = guessUpAndUnit(z.skeleton, z.motion, UpAxis::Y);
    EXPECT_EQ(given.up, UpAxis::Y);
    EXPECT_EQ(given.metresPerUnit, guessMetresPerUnit(z.skeleton, z.motion, UpAxis::Y));
    EXPECT_NE(given.metresPerUnit, 0.01);
    const Clip mm = figure("figure_mm_rest_along_x.bvh");
    EXPECT_EQ(guessUpAndUnit(mm.skeleton, mm.motion).metresPerUnit, 0.001);
}

TEST(ClipConventions, UnitAndAxisNames)
{
    EXPECT_EQ(metresPerUnitFromName("m"), 1.0);
    EXPECT_EQ(metresPerUnitFromName("cm"), 0.01);
    EXPECT_EQ(metresPerUnitFromName("in"), 0.0254);
    EXPECT_EQ(metresPerUnitFromName("mm"), 0.001);
    EXPECT_FALSE(metresPerUnitFromName("ft").has_value());
    EXPECT_FALSE(metresPerUnitFromName("").has_value());
    EXPECT_EQ(upAxisFromName("y"), UpAxis::Y);
    EXPECT_EQ(upAxisFromName("Z"), UpAxis::Z);
    EXPECT_FALSE(upAxisFromName("x").has_value());
}

} // namespace
} // namespace motioncuts
