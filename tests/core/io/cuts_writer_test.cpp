// SPDX-License-Identifier: MIT
#include "core/io/cuts_writer.h"

#include "core/io/ground_truth_reader.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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
    EXPECT_THROW(writeCutsJson(m_dir / "bad.json", m_segments, {{"k", "[1,"}}), std::invalid_argument);
    EXPECT_FALSE(fs::exists(m_dir / "bad.json"));
}

TEST_F(CutsWriterTest, JsonEscapesControlCharacters)
{
    EXPECT_EQ(jsonQuoted("a\tb\\c\n\x01"), "\"a\\tb\\\\c\\n\\u0001\"");
}

// Labels a user can type (or a file can hold): the ground-truth reader must give back exactly
// what the cut writers wrote.
const std::vector<std::string> kAwkwardLabels = {
    "punch, hard", "say \"hi\"", "\"", ",", "two\nlines", "cr\r\nlf", "tab\there", "\tleading tab",
    "  leading spaces", "trailing ", "#hash", "Grüße 走る", "bad \xff\xfe bytes", "", "plain"};

std::vector<CutSegment> awkwardSegments()
{
    std::vector<CutSegment> segments;
    int first = 1;
    for (const std::string& label : kAwkwardLabels) {
        segments.push_back({first, first + 9, label});
        first += 10;
    }
    return segments;
}

void expectSameSegments(const GroundTruth& truth, const std::vector<CutSegment>& segments,
                        const std::vector<std::string>& labels)
{
    ASSERT_EQ(truth.segments.size(), segments.size());
    for (size_t i = 0; i < segments.size(); ++i) {
        EXPECT_EQ(truth.segments[i].firstFrame, segments[i].firstFrame) << i;
        EXPECT_EQ(truth.segments[i].lastFrame, segments[i].lastFrame) << i;
        EXPECT_EQ(truth.segments[i].label, labels[i]) << i;
    }
    EXPECT_EQ(truth.cuts.size(), segments.size() - 1);
    EXPECT_EQ(truth.frameCount, segments.back().lastFrame);
}

TEST_F(CutsWriterTest, GroundTruthReaderReadsBackEveryCsvLabelByteForByte)
{
    const std::vector<CutSegment> segments = awkwardSegments();
    // The path holds non-ASCII and invalid UTF-8 bytes too; the trial is named after it.
    const fs::path path = m_dir / "hand edited \xff über.csv";
    writeCutsCsv(path, segments);
    const GroundTruth truth = GroundTruthReader::read(path.string());
    EXPECT_EQ(truth.trial, "hand edited \xff über");
    expectSameSegments(truth, segments, kAwkwardLabels);
}

TEST_F(CutsWriterTest, GroundTruthReaderReadsBackEveryJsonLabelWithInvalidUtf8Replaced)
{
    const std::vector<CutSegment> segments = awkwardSegments();
    const fs::path path = m_dir / "hand edited \xff über.json";
    writeCutsJson(path, segments, {{"clip", jsonQuoted("/data/\xc3(.amc")}, {"k", "15"}});
    const std::string text = read(path);
    // Valid JSON (nlohmann rejects invalid UTF-8 when parsing), with U+FFFD for the bad bytes.
    const nlohmann::json document = nlohmann::json::parse(text);
    EXPECT_EQ(document["clip"], "/data/\xEF\xBF\xBD(.amc");
    EXPECT_EQ(document["k"], 15);
    EXPECT_EQ(text.find('\xff'), std::string::npos);

    std::vector<std::string> expected = kAwkwardLabels;
    for (std::string& label : expected)
        if (label == "bad \xff\xfe bytes")
            label = "bad \xEF\xBF\xBD\xEF\xBF\xBD bytes";
    const GroundTruth truth = GroundTruthReader::read(path.string());
    EXPECT_EQ(truth.trial, "hand edited \xff über");
    expectSameSegments(truth, segments, expected);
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
