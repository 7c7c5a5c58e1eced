// SPDX-License-Identifier: MIT
#include "core/io/ground_truth_reader.h"

#include "core/io/parse_error.h"
#include "tests/core/io/io_test_util.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

using namespace motioncuts;

namespace {

std::string fixture(const std::string& name) { return (test::testDataDir() / "groundtruth" / name).string(); }

void expectSegmentsContiguous(const GroundTruth& t)
{
    ASSERT_FALSE(t.segments.empty());
    EXPECT_EQ(t.segments.front().firstFrame, 1);
    EXPECT_EQ(t.segments.back().lastFrame, t.frameCount);
    ASSERT_EQ(t.cuts.size(), t.segments.size() - 1);
    for (size_t i = 0; i < t.cuts.size(); ++i) {
        EXPECT_EQ(t.cuts[i].frame, t.segments[i + 1].firstFrame);
        EXPECT_EQ(t.segments[i].lastFrame + 1, t.segments[i + 1].firstFrame);
        EXPECT_LE(t.cuts[i].windowFirst, t.cuts[i].frame);
        EXPECT_GE(t.cuts[i].windowLast, t.cuts[i].frame);
        EXPECT_GT(t.cuts[i].windowFirst, t.segments[i].firstFrame);
        EXPECT_LE(t.cuts[i].windowLast, t.segments[i + 1].lastFrame);
    }
}

TEST(GroundTruthReader, ReadsAcaTextFixtureWithClampedWindow)
{
    const std::vector<GroundTruth> all = GroundTruthReader::readTable(fixture("table.txt"));
    ASSERT_EQ(all.size(), 2u);
    const GroundTruth& t = all[0];
    EXPECT_EQ(t.trial, "86_01");
    EXPECT_EQ(t.frameCount, 150);
    ASSERT_EQ(t.segments.size(), 3u);
    EXPECT_EQ(t.segments[1].label, "jump");
    EXPECT_EQ(t.segments[1].firstFrame, 51);
    EXPECT_EQ(t.segments[1].lastFrame, 80);
    ASSERT_EQ(t.cuts.size(), 2u);
    EXPECT_EQ(t.cuts[0].frame, 51);
    EXPECT_EQ(t.cuts[0].windowFirst, 41); // a + 1
    EXPECT_EQ(t.cuts[0].windowLast, 61);  // c + 1
    // Row "jump 90 80 120": a > b is widened to hold the cut.
    EXPECT_EQ(t.cuts[1].frame, 81);
    EXPECT_EQ(t.cuts[1].windowFirst, 81);
    EXPECT_EQ(t.cuts[1].windowLast, 121);
    expectSegmentsContiguous(t);
    EXPECT_EQ(all[1].trial, "86_02");
    EXPECT_EQ(all[1].frameCount, 100);
}

TEST(GroundTruthReader, CsvFormOfTheTableGivesTheSameNumbers)
{
    const auto txt = GroundTruthReader::readTable(fixture("table.txt"));
    const auto csv = GroundTruthReader::readTable(fixture("table.csv"));
    ASSERT_EQ(txt.size(), csv.size());
    for (size_t i = 0; i < txt.size(); ++i) {
        EXPECT_EQ(txt[i].trial, csv[i].trial);
        ASSERT_EQ(txt[i].cuts.size(), csv[i].cuts.size());
        for (size_t c = 0; c < txt[i].cuts.size(); ++c) {
            EXPECT_EQ(txt[i].cuts[c].frame, csv[i].cuts[c].frame);
            EXPECT_EQ(txt[i].cuts[c].windowFirst, csv[i].cuts[c].windowFirst);
            EXPECT_EQ(txt[i].cuts[c].windowLast, csv[i].cuts[c].windowLast);
        }
    }
}

TEST(GroundTruthReader, ReadsPlainCutsCsv)
{
    const GroundTruth t = GroundTruthReader::readCutsCsv(fixture("cuts.csv"));
    EXPECT_EQ(t.trial, "cuts");
    EXPECT_EQ(t.frameCount, 400);
    ASSERT_EQ(t.segments.size(), 3u);
    EXPECT_EQ(t.segments[2].label, "walk"); // quotes removed
    ASSERT_EQ(t.cuts.size(), 2u);
    EXPECT_EQ(t.cuts[0].frame, 101);
    EXPECT_EQ(t.cuts[0].windowFirst, 101);
    EXPECT_EQ(t.cuts[1].frame, 251);
    // read() sniffs the same format.
    EXPECT_EQ(GroundTruthReader::read(fixture("cuts.csv")).cuts.size(), 2u);
}

TEST(GroundTruthReader, ReadPicksTrialOrComplains)
{
    EXPECT_EQ(GroundTruthReader::read(fixture("table.txt"), "86_02").frameCount, 100);
    EXPECT_EQ(GroundTruthReader::read(fixture("table.csv"), "86 02").frameCount, 100);
    try {
        GroundTruthReader::read(fixture("table.txt"));
        FAIL() << "no error";
    } catch (const ParseError& e) {
        EXPECT_NE(std::string(e.what()).find("holds 2 trials (86_01, 86_02)"), std::string::npos) << e.what();
    }
    try {
        GroundTruthReader::read(fixture("table.txt"), "86_07");
        FAIL() << "no error";
    } catch (const ParseError& e) {
        EXPECT_NE(std::string(e.what()).find("has no trial '86_07'"), std::string::npos) << e.what();
    }
}

const char* kReadmeCounts[14] = {"4579", "10617", "8401", "10078", "8340", "9939", "8702",
                                 "9206", "4794", "7583", "5674", "8856", "6221", "6055"};
const int kRows[14] = {7, 10, 9, 10, 10, 12, 10, 11, 5, 6, 8, 8, 9, 7};

TEST(GroundTruthReader, ReadsAllFourteenTrialsFromTheCsv)
{
    const auto path = test::sharedFile("cmu/86/groundtruth/groundtruth_86_120fps.csv");
    MOTIONCUTS_REQUIRE_SHARED(path);
    const auto all = GroundTruthReader::readTable(path.string());
    ASSERT_EQ(all.size(), 14u);
    for (size_t i = 0; i < all.size(); ++i) {
        SCOPED_TRACE(all[i].trial);
        char name[8];
        std::snprintf(name, sizeof name, "86_%02d", int(i + 1));
        EXPECT_EQ(all[i].trial, name);
        EXPECT_EQ(std::to_string(all[i].frameCount), kReadmeCounts[i]);
        EXPECT_EQ(int(all[i].segments.size()), kRows[i]);
        expectSegmentsContiguous(all[i]);
    }
    EXPECT_EQ(all[0].segments[6].label, "punch");
    EXPECT_EQ(all[8].segments.size(), 5u);
    // 86_04 row 5 "walk 4060 5050 5090": a lies before the segment's start (4075); clamped.
    EXPECT_EQ(all[3].cuts[4].frame, 5051);
    EXPECT_EQ(all[3].cuts[4].windowFirst, 4076);
    EXPECT_EQ(all[3].cuts[4].windowLast, 5091);
    // 86_06 row 2 "stand_still 1540 1685 1628": c < b, widened to the cut.
    EXPECT_EQ(all[5].cuts[1].frame, 1686);
    EXPECT_EQ(all[5].cuts[1].windowFirst, 1541);
    EXPECT_EQ(all[5].cuts[1].windowLast, 1686);
}

TEST(GroundTruthReader, AcaTextMatchesTheCsvAndTheDerivedSegmentTable)
{
    const auto dir = test::sharedFile("cmu/86/groundtruth");
    {
        const auto path = dir / "aca_mocap.txt"; // the macro needs its argument spelled `path`
        MOTIONCUTS_REQUIRE_SHARED(path);
    }
    const auto txt = GroundTruthReader::readTable((dir / "aca_mocap.txt").string());
    const auto csv = GroundTruthReader::readTable((dir / "groundtruth_86_120fps.csv").string());
    ASSERT_EQ(txt.size(), csv.size());
    for (size_t i = 0; i < txt.size(); ++i) {
        EXPECT_EQ(txt[i].trial, csv[i].trial);
        EXPECT_EQ(txt[i].frameCount, csv[i].frameCount);
        ASSERT_EQ(txt[i].segments.size(), csv[i].segments.size());
        for (size_t s = 0; s < txt[i].segments.size(); ++s) {
            EXPECT_EQ(txt[i].segments[s].label, csv[i].segments[s].label);
            EXPECT_EQ(txt[i].segments[s].lastFrame, csv[i].segments[s].lastFrame);
        }
        for (size_t c = 0; c < txt[i].cuts.size(); ++c) {
            EXPECT_EQ(txt[i].cuts[c].windowFirst, csv[i].cuts[c].windowFirst);
            EXPECT_EQ(txt[i].cuts[c].windowLast, csv[i].cuts[c].windowLast);
        }
    }
    // segments_aca_convention_120fps.csv was built independently with ACA's mocHuman.m rule.
    std::ifstream derived(dir / "segments_aca_convention_120fps.csv");
    std::string line;
    std::getline(derived, line);
    int rows = 0;
    while (std::getline(derived, line)) {
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        std::stringstream fields(line);
        std::string trial, segment, label, first, last;
        std::getline(fields, trial, ',');
        std::getline(fields, segment, ',');
        std::getline(fields, label, ',');
        std::getline(fields, first, ',');
        std::getline(fields, last, ',');
        const int t = std::stoi(trial.substr(3)) - 1;
        const int s = std::stoi(segment) - 1;
        ASSERT_LT(size_t(t), txt.size());
        ASSERT_LT(size_t(s), txt[size_t(t)].segments.size());
        EXPECT_EQ(txt[size_t(t)].segments[size_t(s)].label, label);
        EXPECT_EQ(txt[size_t(t)].segments[size_t(s)].firstFrame, std::stoi(first));
        EXPECT_EQ(txt[size_t(t)].segments[size_t(s)].lastFrame, std::stoi(last));
        ++rows;
    }
    EXPECT_EQ(rows, 7 + 10 + 9 + 10 + 10 + 12 + 10 + 11 + 5 + 6 + 8 + 8 + 9 + 7);
    const GroundTruth t09 = GroundTruthReader::read((dir / "aca_mocap.txt").string(), "86_09");
    EXPECT_EQ(t09.segments.size(), 5u);
    EXPECT_EQ(t09.frameCount, 4794);
}

TEST(GroundTruthReader, CutsCsvLabelsAreRfc4180Fields)
{
    // What writeCutsCsv writes for labels with commas, quotes and line breaks.
    const GroundTruth t = GroundTruthReader::parse("start_frame,end_frame,label\r\n"
                                                   "1,10,\"punch, hard\"\r\n"
                                                   "11,20,\"say \"\"hi\"\"\"\r\n"
                                                   "21,30,\"two\nlines\"\r\n"
                                                   "31,40,\" lead\"\r\n"
                                                   "41,50,\r\n",
                                                   "mine.csv", "mine");
    ASSERT_EQ(t.segments.size(), 5u);
    EXPECT_EQ(t.trial, "mine");
    EXPECT_EQ(t.segments[0].label, "punch, hard");
    EXPECT_EQ(t.segments[1].label, "say \"hi\"");
    EXPECT_EQ(t.segments[2].label, "two\nlines");
    EXPECT_EQ(t.segments[3].label, " lead");
    EXPECT_EQ(t.segments[4].label, ""); // unnamed segments are allowed in cut lists
    EXPECT_EQ(t.frameCount, 50);
    ASSERT_EQ(t.cuts.size(), 4u);
    EXPECT_EQ(t.cuts[3].frame, 41);
}

TEST(GroundTruthReader, TableCsvLabelsMayBeQuoted)
{
    const auto all = GroundTruthReader::parseTable("trial,row,label,frame_a,frame_b,frame_c\n"
                                                   "86_01,1,\"walk, slow\",40,50,60\n"
                                                   "86_01,2,run,100,100,100\n",
                                                   "t.csv");
    ASSERT_EQ(all.size(), 1u);
    EXPECT_EQ(all[0].segments[0].label, "walk, slow");
    EXPECT_EQ(all[0].frameCount, 100);
}

TEST(GroundTruthReader, RowErrorsNameLineAndColumn)
{
    try {
        GroundTruthReader::parse("start_frame,end_frame,label\n1,100,\"a\nb\"\n101, x,c\n", "e.csv");
        FAIL() << "no error";
    } catch (const ParseError& e) {
        EXPECT_EQ(e.line(), 4); // the quoted label spans lines 2 and 3
        EXPECT_EQ(e.column(), 6);
        EXPECT_EQ(e.message(), "expected an integer for end_frame, found 'x'");
    }
    try {
        GroundTruthReader::parse("start_frame,end_frame,label\n1,100,walk,extra\n", "e.csv");
        FAIL() << "no error";
    } catch (const ParseError& e) {
        EXPECT_EQ(e.line(), 2);
        EXPECT_NE(e.message().find("row has 4 fields; expected 3"), std::string::npos) << e.what();
    }
}

TEST(GroundTruthReader, ReadsTheJsonCutListSegmentWrites)
{
    const GroundTruth t = GroundTruthReader::read(fixture("cuts.json"));
    EXPECT_EQ(t.trial, "cuts");
    EXPECT_EQ(t.frameCount, 400);
    ASSERT_EQ(t.segments.size(), 3u);
    EXPECT_EQ(t.segments[1].label, "jump, high");
    EXPECT_EQ(t.segments[2].label, "say \"hi\"");
    ASSERT_EQ(t.cuts.size(), 2u);
    EXPECT_EQ(t.cuts[0].frame, 101);
    EXPECT_EQ(t.cuts[1].frame, 251);
    EXPECT_EQ(t.cuts[1].windowFirst, 251);
    EXPECT_EQ(t.cuts[1].windowLast, 251);
    // Same numbers as the CSV form; readCuts and an explicit trial name agree.
    const GroundTruth csv = GroundTruthReader::readCuts(fixture("cuts.csv"));
    EXPECT_EQ(GroundTruthReader::readCuts(fixture("cuts.json")).frameCount, csv.frameCount);
    EXPECT_EQ(GroundTruthReader::read(fixture("cuts.json"), "86_01").trial, "86_01");
    EXPECT_THROW(GroundTruthReader::readTable(fixture("cuts.json")), ParseError);
    EXPECT_THROW(GroundTruthReader::readCutsCsv(fixture("cuts.json")), ParseError);
}

TEST(GroundTruthReader, JsonErrorsSayWhatIsWrong)
{
    try {
        GroundTruthReader::parse("{\n  \"segments\": [\n    {\"start_frame\": 1,, }\n  ]\n}\n", "e.json");
        FAIL() << "no error";
    } catch (const ParseError& e) {
        EXPECT_EQ(e.line(), 3);
        EXPECT_EQ(e.column(), 23);
        EXPECT_NE(e.message().find("invalid JSON: syntax error"), std::string::npos) << e.what();
    }
    try {
        GroundTruthReader::parse(R"({"segments": [{"start_frame": 1, "end_frame": 2.5, "label": "x"}]})", "e.json");
        FAIL() << "no error";
    } catch (const ParseError& e) {
        EXPECT_EQ(e.message(), "segment 1: \"end_frame\" is 2.5; expected a frame number >= 1");
    }
    try {
        GroundTruthReader::parse(R"({"segments": []})", "e.json");
        FAIL() << "no error";
    } catch (const ParseError& e) {
        EXPECT_NE(e.message().find("no segments"), std::string::npos) << e.what();
    }
}

TEST(GroundTruthReader, PlainCsvAsTableIsAnError)
{
    EXPECT_THROW(GroundTruthReader::readTable(fixture("cuts.csv")), ParseError);
    EXPECT_THROW(GroundTruthReader::readCutsCsv(fixture("table.csv")), ParseError);
}

} // namespace
