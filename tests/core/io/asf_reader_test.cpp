// SPDX-License-Identifier: MIT
#include "core/io/asf_reader.h"

#include "core/io/parse_error.h"
#include "tests/core/io/io_test_util.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

using namespace motioncuts;
using motioncuts::test::TempDir;

namespace {

std::string fixture(const std::string& name) { return (test::testDataDir() / "asf" / name).string(); }

std::string errorOf(std::string_view text)
{
    try {
        AsfReader::parse(text, "mem.asf");
    } catch (const ParseError& e) {
        return e.what();
    }
    return "no error";
}

TEST(AsfReader, ReadsMinimalFixture)
{
    const Skeleton s = AsfReader::readFile(fixture("minimal.asf"));
    EXPECT_EQ(s.acclaim->version, "1.10");
    EXPECT_EQ(s.name, "Minimal");
    EXPECT_DOUBLE_EQ(s.acclaim->lengthScale, 0.45);
    EXPECT_TRUE(s.acclaim->anglesInDegrees);
    EXPECT_EQ(s.acclaim->documentation, "Hand-made for MotionCuts tests.\nSecond line of documentation.");
    ASSERT_EQ(s.joints.size(), 5u);
    EXPECT_EQ(s.joints[0].name, "root");
    EXPECT_EQ(s.joints[0].parent, -1);
    EXPECT_EQ(s.joints[0].acclaim->length, 0.0);
    ASSERT_EQ(s.joints[0].channels.size(), 6u);
    EXPECT_EQ(s.joints[0].channels[0], Channel::TX);
    EXPECT_EQ(s.joints[0].channels[5], Channel::RZ);

    EXPECT_EQ(s.joints[1].name, "hip");
    EXPECT_TRUE(s.joints[1].channels.empty());
    EXPECT_EQ(s.joints[1].parent, 0);

    const Joint& femur = s.joints[2];
    EXPECT_EQ(femur.name, "femur");
    EXPECT_EQ(femur.acclaim->id, 2);
    EXPECT_EQ(femur.parent, 1);
    EXPECT_DOUBLE_EQ(femur.acclaim->length, 7.5);
    EXPECT_DOUBLE_EQ(femur.acclaim->axis.z, 20.0);
    ASSERT_EQ(femur.acclaim->limits.size(), 3u);
    EXPECT_DOUBLE_EQ(femur.acclaim->limits[0].x, -160.0);
    EXPECT_DOUBLE_EQ(femur.acclaim->limits[2].y, 70.0);

    const Joint& tibia = s.joints[3];
    EXPECT_EQ(tibia.parent, 2);
    ASSERT_EQ(tibia.channels.size(), 2u);
    EXPECT_EQ(tibia.channels[1], Channel::Length);
    EXPECT_DOUBLE_EQ(tibia.acclaim->direction.x, 0.6);
    EXPECT_DOUBLE_EQ(tibia.acclaim->direction.y, -0.8);
    ASSERT_EQ(tibia.acclaim->limits.size(), 2u);
    EXPECT_TRUE(std::isinf(tibia.acclaim->limits[1].x) && tibia.acclaim->limits[1].x < 0);

    EXPECT_EQ(s.joints[4].name, "spine");
    EXPECT_EQ(s.joints[4].parent, 0);
    EXPECT_EQ(s.joints[4].channels[0], Channel::RZ);
    EXPECT_EQ(s.channelCount(), 13);
}

TEST(AsfReader, ReordersChildrenFirstFileAndHandlesBomCrLfTabsUpperCaseRadians)
{
    const Skeleton s = AsfReader::readFile(fixture("unordered.asf"));
    EXPECT_FALSE(s.acclaim->anglesInDegrees);
    ASSERT_EQ(s.joints.size(), 4u);
    EXPECT_EQ(s.joints[1].name, "Arm");
    EXPECT_EQ(s.joints[2].name, "Forearm");
    EXPECT_EQ(s.joints[3].name, "Hand");
    for (size_t i = 1; i < s.joints.size(); ++i)
        EXPECT_EQ(s.joints[i].parent, int(i) - 1);
    EXPECT_EQ(s.joints[0].channels[0], Channel::RX);
    EXPECT_EQ(s.joints[0].channels[3], Channel::TX);
    EXPECT_EQ(s.acclaim->rootAxisOrder, (AxisOrder{2, 1, 0}));
    EXPECT_DOUBLE_EQ(s.acclaim->rootPosition.z, 3.0);
    EXPECT_DOUBLE_EQ(s.acclaim->rootOrientation.y, 0.2);
    EXPECT_EQ(s.joints[1].acclaim->axisOrder, (AxisOrder{2, 0, 1}));
    // "DIRECTION 2 0 0" is not unit length: normalised.
    EXPECT_DOUBLE_EQ(s.joints[3].acclaim->direction.x, 1.0);
    EXPECT_EQ(s.findJoint("HAND"), 3);
}

TEST(AsfReader, ReadsCmuSubject86)
{
    const auto path = test::sharedFile("cmu/86/86.asf");
    MOTIONCUTS_REQUIRE_SHARED(path);
    const Skeleton s = AsfReader::readFile(path.string());
    EXPECT_EQ(s.name, "VICON");
    EXPECT_DOUBLE_EQ(s.acclaim->lengthScale, 0.45);
    ASSERT_EQ(s.joints.size(), 31u); // root + 30 bones
    EXPECT_EQ(s.channelCount(), 62);
    const int lhip = s.findJoint("lhipjoint");
    ASSERT_GT(lhip, 0);
    EXPECT_TRUE(s.joints[size_t(lhip)].channels.empty());
    EXPECT_DOUBLE_EQ(s.joints[size_t(lhip)].acclaim->length, 2.46425);
    const int lfemur = s.findJoint("lfemur");
    ASSERT_GT(lfemur, 0);
    EXPECT_EQ(s.joints[size_t(lfemur)].parent, lhip);
    EXPECT_DOUBLE_EQ(s.joints[size_t(lfemur)].acclaim->length, 7.95556);
    EXPECT_DOUBLE_EQ(s.joints[size_t(lfemur)].acclaim->limits[0].x, -160.0);
    const int head = s.findJoint("head");
    EXPECT_EQ(s.joints[size_t(head)].parent, s.findJoint("upperneck"));
    for (size_t i = 1; i < s.joints.size(); ++i)
        EXPECT_LT(s.joints[i].parent, int(i)) << s.joints[i].name;
}

TEST(AsfReader, ReadsEveryCmuSkeleton)
{
    const auto root = test::sharedFile("cmu");
    {
        const auto& path = root; // the macro needs its argument spelled `path`
        MOTIONCUTS_REQUIRE_SHARED(path);
    }
    int count = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
        if (entry.path().extension() != ".asf")
            continue;
        SCOPED_TRACE(entry.path().string());
        const Skeleton s = AsfReader::readFile(entry.path().string());
        EXPECT_EQ(s.joints.size(), 31u);
        EXPECT_EQ(s.joints[0].channels.size(), 6u);
        ++count;
    }
    EXPECT_EQ(count, 7);
}

// Builds root -> b0 -> b1 -> ... -> b{depth-1}, bones listed deepest first so the reader
// has to reorder them all.
std::string deepChain(int depth)
{
    std::string text = ":root\n order TX TY TZ RX RY RZ\n axis XYZ\n position 0 0 0\n orientation 0 0 0\n:bonedata\n";
    for (int i = depth - 1; i >= 0; --i)
        text += " begin\n  id " + std::to_string(i + 1) + "\n  name b" + std::to_string(i)
                + "\n  direction 0 1 0\n  length 1\n  axis 0 0 0 XYZ\n  dof rx\n end\n";
    text += ":hierarchy\n begin\n  root b0\n";
    for (int i = 0; i + 1 < depth; ++i)
        text += "  b" + std::to_string(i) + " b" + std::to_string(i + 1) + "\n";
    text += " end\n";
    return text;
}

TEST(AsfReader, HierarchyTenThousandBonesDeepWorks)
{
    constexpr int kDepth = 10'000;
    TempDir dir;
    const std::string path = dir.write("deep.asf", deepChain(kDepth));
    const Skeleton s = AsfReader::readFile(path);
    ASSERT_EQ(s.joints.size(), size_t(kDepth) + 1);
    for (int i = 1; i <= kDepth; ++i) {
        ASSERT_EQ(s.joints[size_t(i)].name, "b" + std::to_string(i - 1));
        ASSERT_EQ(s.joints[size_t(i)].parent, i - 1);
    }
}

TEST(AsfReader, CycleInTenThousandDeepChainIsReportedNotRecursed)
{
    std::string text = deepChain(10'000);
    text.insert(text.rfind(" end"), "  b9999 b0\n");
    text.replace(text.find("  root b0\n"), 10, "  root\n");
    const std::string message = errorOf(text);
    EXPECT_NE(message.find("hierarchy cycle"), std::string::npos) << message;
    EXPECT_LT(message.size(), 400u) << "the cycle listing must be truncated";
}

TEST(AsfReader, FiftyMegabyteLineIsRefused)
{
    TempDir dir;
    std::string text = ":version 1.10\n:name ";
    text.append(50u << 20, 'n');
    text += "\n:root\n order TX\n";
    const std::string path = dir.write("long.asf", text);
    try {
        AsfReader::readFile(path);
        FAIL() << "no error";
    } catch (const ParseError& e) {
        EXPECT_EQ(e.line(), 2);
        EXPECT_NE(std::string(e.what()).find("longer than the 1 MiB limit"), std::string::npos);
    }
}

TEST(AsfReader, RootOnlySkeletonIsValid)
{
    const Skeleton s = AsfReader::parse(":root\n order TX TY TZ\n", "r.asf");
    ASSERT_EQ(s.joints.size(), 1u);
    EXPECT_EQ(s.channelCount(), 3);
}

TEST(AsfReader, ErrorsNameFileLineAndColumn)
{
    try {
        AsfReader::parse(":root\n order TX TY QQ\n", "where.asf");
        FAIL() << "no error";
    } catch (const ParseError& e) {
        EXPECT_EQ(e.path(), "where.asf");
        EXPECT_EQ(e.line(), 2);
        EXPECT_EQ(e.column(), 14);
        EXPECT_NE(e.message().find("unknown root channel 'QQ'"), std::string::npos) << e.what();
    }
}

TEST(AsfReader, MissingFileAndDirectoryAreParseErrors)
{
    TempDir dir;
    EXPECT_THROW(AsfReader::readFile((dir.path() / "missing.asf").string()), ParseError);
    EXPECT_THROW(AsfReader::readFile(dir.path().string()), ParseError);
}

} // namespace
