// SPDX-License-Identifier: MIT
#include "core/io/amc_reader.h"

#include "core/io/asf_reader.h"
#include "core/io/parse_error.h"
#include "tests/core/io/io_test_util.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

using namespace motioncuts;
using motioncuts::test::TempDir;

namespace {

std::string fixture(const std::string& sub) { return (test::testDataDir() / sub).string(); }

Skeleton minimalSkeleton() { return AsfReader::readFile(fixture("asf/minimal.asf")); }

// Value of `bone`'s dof number `dof` in frame row `row`.
double value(const Motion& m, const Skeleton& s, int row, const std::string& bone, int dof)
{
    const int index = s.findJoint(bone);
    EXPECT_GE(index, 0) << bone;
    return m.frame(row)[size_t(s.channelOffsets()[size_t(index)] + dof)];
}

ParseError errorOf(std::string_view text, const Skeleton& s)
{
    try {
        AmcReader::parse(text, s, "mem.amc");
    } catch (const ParseError& e) {
        return e;
    }
    return ParseError("", 0, 0, "no error");
}

TEST(AmcReader, ReadsMinimalFixtureWithAnyBoneOrder)
{
    const Skeleton s = minimalSkeleton();
    const Motion m = AmcReader::readFile(fixture("amc/minimal.amc"), s);
    EXPECT_EQ(m.firstFrame, 700);
    EXPECT_EQ(m.frameCount(), 3);
    EXPECT_EQ(m.channelCount, 13);
    EXPECT_TRUE(m.anglesInDegrees);
    EXPECT_DOUBLE_EQ(m.fps, 120.0);
    ASSERT_EQ(m.headerLines.size(), 3u);
    EXPECT_EQ(m.headerLines[2], "#!OML:ASF minimal.asf");
    EXPECT_EQ(m.frameNumber(2), 702);
    const double root0[] = {1, 2, 3, 10, 20, 30};
    for (int k = 0; k < 6; ++k)
        EXPECT_DOUBLE_EQ(m.frame(0)[size_t(k)], root0[k]);
    EXPECT_DOUBLE_EQ(value(m, s, 1, "root", 0), 1.1);
    EXPECT_DOUBLE_EQ(value(m, s, 1, "spine", 1), 6.5);
    EXPECT_DOUBLE_EQ(value(m, s, 1, "femur", 2), 3.6);
    EXPECT_DOUBLE_EQ(value(m, s, 2, "tibia", 1), 8.1); // the "l" dof
    EXPECT_DOUBLE_EQ(value(m, s, 2, "spine", 0), 6.0);
}

TEST(AmcReader, ReadsRadiansCrLfAndPlusSigns)
{
    const Skeleton s = AsfReader::readFile(fixture("asf/unordered.asf"));
    const Motion m = AmcReader::readFile(fixture("amc/unordered.amc"), s, AmcReadOptions{30.0});
    EXPECT_FALSE(m.anglesInDegrees);
    EXPECT_DOUBLE_EQ(m.fps, 30.0);
    ASSERT_EQ(m.frameCount(), 2);
    EXPECT_DOUBLE_EQ(value(m, s, 0, "root", 3), 4.0); // root order RX RY RZ TX TY TZ
    EXPECT_DOUBLE_EQ(value(m, s, 0, "hand", 0), 1e-3);
    EXPECT_DOUBLE_EQ(value(m, s, 1, "forearm", 0), 0.5);
    EXPECT_DOUBLE_EQ(value(m, s, 1, "forearm", 1), -0.5);
    EXPECT_DOUBLE_EQ(value(m, s, 1, "arm", 0), 0.75);
}

TEST(AmcReader, ReadsCmu86_01Values)
{
    const auto asf = test::sharedFile("cmu/86/86.asf");
    const auto amc = test::sharedFile("cmu/86/86_01.amc");
    {
        const auto& path = amc; // the macro needs its argument spelled `path`
        MOTIONCUTS_REQUIRE_SHARED(path);
    }
    const Skeleton s = AsfReader::readFile(asf.string());
    const Motion m = AmcReader::readFile(amc.string(), s);
    ASSERT_EQ(m.frameCount(), 4579);
    EXPECT_EQ(m.firstFrame, 1);
    EXPECT_EQ(m.channelCount, 62);
    ASSERT_EQ(m.headerLines.size(), 1u);
    EXPECT_EQ(m.headerLines[0].rfind("#!OML:ASF", 0), 0u);
    const double first[] = {17.3866, 18.0959, 0.17894, -88.1261, -87.8338, 101.641};
    const double last[] = {27.6626, 18.0418, -6.12311, 731.952, -434.895, -2157.57};
    for (int k = 0; k < 6; ++k) {
        EXPECT_DOUBLE_EQ(value(m, s, 0, "root", k), first[k]);
        EXPECT_DOUBLE_EQ(value(m, s, 4578, "root", k), last[k]);
    }
    EXPECT_DOUBLE_EQ(value(m, s, 0, "rclavicle", 0), 1.39149e-015);
    EXPECT_DOUBLE_EQ(value(m, s, 0, "lthumb", 1), 63.9265);
    EXPECT_DOUBLE_EQ(value(m, s, 4578, "lfemur", 0), -39.8028);
    EXPECT_DOUBLE_EQ(value(m, s, 4578, "lfemur", 2), -13.7647);
}

TEST(AmcReader, ReadsCmu86_09Values)
{
    const auto asf = test::sharedFile("cmu/86/86.asf");
    const auto amc = test::sharedFile("cmu/86/86_09.amc");
    {
        const auto& path = amc; // the macro needs its argument spelled `path`
        MOTIONCUTS_REQUIRE_SHARED(path);
    }
    const Skeleton s = AsfReader::readFile(asf.string());
    const Motion m = AmcReader::readFile(amc.string(), s);
    ASSERT_EQ(m.frameCount(), 4794);
    const double first[] = {-10.9712, 18.3726, 0.940618, 3.94378, 76.2319, -5.72952};
    const double last[] = {32.9815, 18.261, -4.40637, -171.239, -2.65506, 181.706};
    for (int k = 0; k < 6; ++k) {
        EXPECT_DOUBLE_EQ(value(m, s, 0, "root", k), first[k]);
        EXPECT_DOUBLE_EQ(value(m, s, 4793, "root", k), last[k]);
    }
    EXPECT_DOUBLE_EQ(value(m, s, 0, "upperback", 2), 1.3009);
    // Frame 2400 (row 2399).
    EXPECT_DOUBLE_EQ(value(m, s, 2399, "rhumerus", 0), 8.07146);
    EXPECT_DOUBLE_EQ(value(m, s, 2399, "rhumerus", 2), -89.66);
    EXPECT_DOUBLE_EQ(value(m, s, 2399, "rfoot", 1), 3.02319);
}

TEST(AmcReader, EveryValueOf86_01IsBitIdenticalToStrtod)
{
    const auto path = test::sharedFile("cmu/86/86_01.amc");
    MOTIONCUTS_REQUIRE_SHARED(path);
    const Skeleton s = AsfReader::readFile(test::sharedFile("cmu/86/86.asf").string());
    const Motion m = AmcReader::readFile(path.string(), s);
    const std::vector<int> offsets = s.channelOffsets();
    // An independent, naive reading of the same file.
    std::ifstream in(path, std::ios::binary);
    std::string line;
    int row = -1;
    size_t compared = 0;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || line[0] == ':')
            continue;
        std::istringstream fields(line);
        std::string first;
        fields >> first;
        if (first.find_first_not_of("0123456789") == std::string::npos) {
            ++row;
            continue;
        }
        const int bone = s.findJoint(first);
        ASSERT_GE(bone, 0) << first;
        std::string number;
        for (int k = 0; fields >> number; ++k) {
            const double expected = std::strtod(number.c_str(), nullptr);
            const double got = m.frame(row)[size_t(offsets[size_t(bone)] + k)];
            ASSERT_EQ(std::memcmp(&expected, &got, sizeof got), 0) << "row " << row << " " << first << " " << number;
            ++compared;
        }
    }
    EXPECT_EQ(compared, m.values.size());
}

TEST(AmcReader, FrameNumbersMayStartAnywhere)
{
    const Skeleton s = AsfReader::parse(":root\n order TX\n", "r.asf");
    const Motion m = AmcReader::parse("-3\nroot 1\n-2\nroot 2\n-1\nroot 3\n0\nroot 4\n", s, "neg.amc");
    EXPECT_EQ(m.firstFrame, -3);
    EXPECT_EQ(m.frameCount(), 4);
    EXPECT_DOUBLE_EQ(m.frame(3)[0], 4.0);
}

TEST(AmcReader, BoneWithoutDofsMayBeAbsentOrPresent)
{
    const Skeleton s = minimalSkeleton();
    const Motion m = AmcReader::parse("1\nroot 0 0 0 0 0 0\nfemur 1 2 3\ntibia 4 5\nspine 6 7\nhip\n", s, "m.amc");
    EXPECT_EQ(m.frameCount(), 1);
}

TEST(AmcReader, FiftyMegabyteLineIsRefused)
{
    TempDir dir;
    std::string text = ":FULLY-SPECIFIED\n1\nroot ";
    for (size_t i = 0; i < (50u << 20) / 2; ++i)
        text += "1 ";
    text += "\n";
    const std::string path = dir.write("long.amc", text);
    try {
        AmcReader::readFile(path, minimalSkeleton());
        FAIL() << "no error";
    } catch (const ParseError& e) {
        EXPECT_EQ(e.line(), 3);
        EXPECT_NE(std::string(e.what()).find("longer than the 1 MiB limit"), std::string::npos) << e.what();
    }
}

TEST(AmcReader, LongGarbageTokenIsQuotedShort)
{
    const std::string garbage(100'000, 'z');
    const ParseError e = errorOf("1\n" + garbage + " 1 2\n", minimalSkeleton());
    EXPECT_NE(e.message().find("unknown bone 'zzzz"), std::string::npos);
    EXPECT_LT(e.message().size(), 200u);
}

TEST(AmcReader, ValueCountErrorNamesBoneDofsAndColumn)
{
    const ParseError e = errorOf("1\nroot 0 0 0 0 0 0\nfemur 1 2\n", minimalSkeleton());
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.column(), 10);
    EXPECT_NE(e.message().find("bone 'femur' has 2 values; expected 3 (rx ry rz)"), std::string::npos) << e.what();
}

TEST(AmcReader, BadOptionsAndEmptySkeletonAreContractViolations)
{
    EXPECT_THROW(AmcReader::parse("1\n", minimalSkeleton(), "x.amc", AmcReadOptions{0.0}), std::invalid_argument);
    EXPECT_THROW(AmcReader::parse("1\n", Skeleton{}, "x.amc"), std::invalid_argument);
}

TEST(AmcReader, MissingFileIsParseError)
{
    TempDir dir;
    EXPECT_THROW(AmcReader::readFile((dir.path() / "none.amc").string(), minimalSkeleton()), ParseError);
}

} // namespace
