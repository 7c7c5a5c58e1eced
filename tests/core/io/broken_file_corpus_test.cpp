// SPDX-License-Identifier: MIT
// Runs every file of tests/data/broken through its reader and checks the error against
// tests/data/broken/EXPECTED.tsv (file, expected line, expected message substring), and the
// BVH files (bvh_*.bvh) against kBvhCases below, which give the column too.

#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/io/bvh_reader.h"
#include "core/io/ground_truth_reader.h"
#include "core/io/parse_error.h"
#include "core/library/library_file.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <set>
#include <string>
#include <vector>

using namespace motioncuts;

namespace {

struct BrokenCase {
    std::string file;
    int line = 0;
    std::string substring;
};

// Keeps test names readable (gtest would otherwise print the struct's bytes).
void PrintTo(const BrokenCase& c, std::ostream* os) { *os << c.file; }

std::filesystem::path brokenDir() { return test::testDataDir() / "broken"; }

std::vector<BrokenCase> loadTable()
{
    std::vector<BrokenCase> cases;
    std::ifstream in(brokenDir() / "EXPECTED.tsv");
    std::string row;
    while (std::getline(in, row)) {
        if (row.empty() || row[0] == '#')
            continue;
        const size_t a = row.find('\t');
        const size_t b = row.find('\t', a + 1);
        if (a == std::string::npos || b == std::string::npos)
            continue; // reported by EveryFileIsListed
        cases.push_back({row.substr(0, a), std::stoi(row.substr(a + 1, b - a - 1)), row.substr(b + 1)});
    }
    return cases;
}

void readBroken(const std::string& path)
{
    const std::string ext = std::filesystem::path(path).extension().string();
    if (ext == ".asf") {
        AsfReader::readFile(path);
    } else if (ext == ".bvh") {
        BvhReader::readFile(path);
    } else if (ext == ".mclib") {
        LibraryFile::read(path);
    } else if (ext == ".amc") {
        const Skeleton skeleton = AsfReader::readFile((test::testDataDir() / "asf" / "minimal.asf").string());
        AmcReader::readFile(path, skeleton);
    } else {
        GroundTruthReader::read(path);
    }
}

class BrokenFile : public ::testing::TestWithParam<BrokenCase> {};

TEST_P(BrokenFile, GivesItsExpectedError)
{
    const BrokenCase& c = GetParam();
    const std::string path = (brokenDir() / c.file).string();
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    try {
        readBroken(path);
        FAIL() << c.file << " was accepted; expected: " << c.substring;
    } catch (const ParseError& e) {
        EXPECT_EQ(e.path(), path);
        EXPECT_EQ(e.line(), c.line) << e.what();
        EXPECT_NE(e.message().find(c.substring), std::string::npos)
            << "got:      " << e.what() << "\nexpected: " << c.substring;
    }
}

std::string caseName(const ::testing::TestParamInfo<BrokenCase>& info)
{
    std::string name = info.param.file;
    for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch)))
            ch = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BrokenFile, ::testing::ValuesIn(loadTable()), caseName);

// BVH: file, line, column (0 = not tied to one), expected substring of the message.
struct BrokenBvhCase {
    const char* file;
    int line;
    int column;
    const char* substring;
};

void PrintTo(const BrokenBvhCase& c, std::ostream* os) { *os << c.file; }

constexpr BrokenBvhCase kBvhCases[] = {
    {"bvh_empty.bvh", 0, 0, "empty file; expected a BVH file starting with HIERARCHY"},
    {"bvh_missing_hierarchy.bvh", 1, 1, "expected HIERARCHY at the start of a BVH file, found 'ROOT'"},
    {"bvh_no_root.bvh", 2, 1, "empty hierarchy: MOTION before any ROOT"},
    {"bvh_missing_motion.bvh", 15, 0, "the file ends after the hierarchy; expected MOTION"},
    {"bvh_motion_misspelled.bvh", 16, 1, "expected MOTION after the hierarchy, found 'MOTON'"},
    {"bvh_unclosed_brace.bvh", 15, 1,
        "'MOTION' before the '}' closing joint 'Hips' (opened at line 2); the braces are unbalanced"},
    {"bvh_extra_brace.bvh", 16, 1, "a '}' without a joint to close; the braces are unbalanced"},
    {"bvh_truncated_hierarchy.bvh", 12, 0, "the file ends where '}' closing End Site (opened at line 10) was expected"},
    {"bvh_unknown_channel.bvh", 9, 24,
        "unknown channel 'Xrotaton'; expected Xposition, Yposition, Zposition, Xrotation"},
    {"bvh_duplicate_channel.bvh", 9, 24, "channel 'Zrotation' listed twice"},
    {"bvh_channels_fewer_names.bvh", 5, 42, "CHANNELS 6 lists 3 channel names; expected 6"},
    {"bvh_channels_more_names.bvh", 9, 44, "CHANNELS 3 is followed by more names than its count ('Xposition')"},
    {"bvh_duplicate_joint.bvh", 6, 8, "joint name 'hips' used twice (first at line 2)"},
    {"bvh_second_root.bvh", 16, 1, "a second ROOT; MotionCuts reads one skeleton per file"},
    {"bvh_offset_nan.bvh", 4, 11, "OFFSET value is 'nan'; expected a finite number"},
    {"bvh_offset_out_of_range.bvh", 8, 12, "OFFSET value is '1e7', out of range"},
    {"bvh_missing_frame_time.bvh", 18, 1, "expected 'Frame Time: T' after 'Frames:', found '0'"},
    {"bvh_frame_time_zero.bvh", 18, 13, "frame time '0' must be > 0 seconds"},
    {"bvh_frame_time_negative.bvh", 18, 13, "frame time '-0.0333333' must be > 0 seconds"},
    {"bvh_huge_frame_count.bvh", 17, 0, "'Frames: 2000000000' cannot fit in the 966-byte file (9 values a frame)"},
    {"bvh_fewer_frames.bvh", 20, 0, "the file ends after 2 motion lines; 'Frames: 3' (line 17) promised more"},
    {"bvh_more_frames.bvh", 20, 1, "more motion lines than 'Frames: 1' (line 17)"},
    {"bvh_motion_line_short.bvh", 20, 18, "motion line 2 has 8 values; the hierarchy's CHANNELS define 9"},
    {"bvh_motion_line_long.bvh", 19, 20, "motion line 1 has more than the 9 values the hierarchy's CHANNELS define"},
    {"bvh_non_numeric.bvh", 20, 12, "expected a number, found 'abc'"},
    {"bvh_nan.bvh", 20, 10, "value 'nan' is not a finite number"},
    {"bvh_inf.bvh", 19, 14, "value '-inf' is not a finite number"},
    {"bvh_absurd_value.bvh", 20, 17, "value '2e6' is beyond 1e6 in magnitude"},
};

class BrokenBvhFile : public ::testing::TestWithParam<BrokenBvhCase> {};

TEST_P(BrokenBvhFile, GivesItsExpectedErrorAtItsColumn)
{
    const BrokenBvhCase& c = GetParam();
    const std::string path = (brokenDir() / c.file).string();
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    try {
        readBroken(path);
        FAIL() << c.file << " was accepted; expected: " << c.substring;
    } catch (const ParseError& e) {
        EXPECT_EQ(e.path(), path);
        EXPECT_EQ(e.line(), c.line) << e.what();
        EXPECT_EQ(e.column(), c.column) << e.what();
        EXPECT_NE(e.message().find(c.substring), std::string::npos)
            << "got:      " << e.what() << "\nexpected: " << c.substring;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, BrokenBvhFile, ::testing::ValuesIn(kBvhCases), [](const ::testing::TestParamInfo<BrokenBvhCase>& param) {
        std::string name = param.param.file;
        for (char& ch : name)
            if (!std::isalnum(static_cast<unsigned char>(ch)))
                ch = '_';
        return name;
    });

TEST(BrokenCorpus, EveryFileIsListedAndEveryRowIsWellFormed)
{
    std::set<std::string> listed;
    for (const BrokenCase& c : loadTable()) {
        EXPECT_FALSE(c.substring.empty()) << c.file;
        EXPECT_TRUE(listed.insert(c.file).second) << "listed twice: " << c.file;
    }
    EXPECT_GE(listed.size(), 40u);
    for (const BrokenBvhCase& c : kBvhCases) {
        EXPECT_NE(std::string(c.substring), "") << c.file;
        EXPECT_TRUE(listed.insert(c.file).second) << "listed twice: " << c.file;
    }
    for (const auto& entry : std::filesystem::directory_iterator(brokenDir())) {
        const std::string name = entry.path().filename().string();
        if (name != "EXPECTED.tsv") {
            EXPECT_TRUE(listed.count(name)) << name << " has no row in EXPECTED.tsv (or kBvhCases)";
        }
    }
}

} // namespace
