// SPDX-License-Identifier: MIT
#include "core/io/cuts_writer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

namespace motioncuts {
namespace {

namespace fs = std::filesystem;

class CutsWriterTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        m_dir = fs::temp_directory_path()
                / ("motioncuts-cuts-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }
    static std::string read(const fs::path& path)
    {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }
    fs::path m_dir;
    const std::vector<CutSegment> m_segments = {{1, 550, "walk"}, {551, 1150, "jump"}, {1151, 4579, "punch, \"hard\""}};
};

TEST_F(CutsWriterTest, CsvHasOneRowPerSegmentAndQuotesLabels)
{
    writeCutsCsv(m_dir / "cuts.csv", m_segments);
    EXPECT_EQ(read(m_dir / "cuts.csv"),
              "start_frame,end_frame,label\n1,550,walk\n551,1150,jump\n1151,4579,\"punch, \"\"hard\"\"\"\n");
    EXPECT_THROW(writeCutsCsv(m_dir / "cuts.csv", m_segments), std::runtime_error);
    writeCutsCsv(m_dir / "cuts.csv", {{1, 2, "x"}}, WriteOptions{true});
    EXPECT_EQ(read(m_dir / "cuts.csv"), "start_frame,end_frame,label\n1,2,x\n");
}

TEST_F(CutsWriterTest, JsonHoldsMetadataThenSegments)
{
    writeCutsJson(m_dir / "cuts.json", m_segments, {{"method", jsonQuoted("spectral")}, {"sigma", "0.5"}});
    EXPECT_EQ(read(m_dir / "cuts.json"),
              "{\n  \"method\": \"spectral\",\n  \"sigma\": 0.5,\n  \"segments\": [\n"
              "    {\"start_frame\": 1, \"end_frame\": 550, \"label\": \"walk\"},\n"
              "    {\"start_frame\": 551, \"end_frame\": 1150, \"label\": \"jump\"},\n"
              "    {\"start_frame\": 1151, \"end_frame\": 4579, \"label\": \"punch, \\\"hard\\\"\"}\n  ]\n}\n");
    writeCutsJson(m_dir / "empty.json", {}, {});
    EXPECT_EQ(read(m_dir / "empty.json"), "{\n  \"segments\": []\n}\n");
    EXPECT_THROW(writeCutsJson(m_dir / "bad.json", m_segments, {{"k", ""}}), std::invalid_argument);
}

TEST_F(CutsWriterTest, JsonEscapesControlCharacters)
{
    EXPECT_EQ(jsonQuoted("a\tb\\c\n\x01"), "\"a\\tb\\\\c\\n\\u0001\"");
}

TEST_F(CutsWriterTest, AudacityLabelsAreInSeconds)
{
    writeAudacityLabels(m_dir / "labels.txt", {{1, 120, "walk"}, {121, 300, "jump\tup"}}, 120.0);
    EXPECT_EQ(read(m_dir / "labels.txt"), "0\t1\twalk\n1\t2.5\tjump up\n");
    // A clip numbered from 700 starts at 0 s when told so.
    writeAudacityLabels(m_dir / "late.txt", {{700, 759, "a"}}, 60.0, {}, 700);
    EXPECT_EQ(read(m_dir / "late.txt"), "0\t1\ta\n");
    EXPECT_THROW(writeAudacityLabels(m_dir / "x.txt", m_segments, 0.0), std::invalid_argument);
}

TEST_F(CutsWriterTest, RejectsReversedSegments)
{
    EXPECT_THROW(writeCutsCsv(m_dir / "x.csv", {{10, 9, "bad"}}), std::invalid_argument);
    EXPECT_FALSE(fs::exists(m_dir / "x.csv"));
}

} // namespace
} // namespace motioncuts
