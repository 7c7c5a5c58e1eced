// SPDX-License-Identifier: MIT
#include "core/library/library_updater.h"

#include "tests/core/io/io_test_util.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <chrono>
#include <fstream>
#include <map>

namespace motioncuts {
namespace {

namespace fs = std::filesystem;

// The demo clip twice (one subject's ASF), a clip whose motion is broken and an AMC without
// an ASF; fixed sigma and K so each run is one solve.
class LibraryUpdaterTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        m_folder = m_dir.path() / "library";
        fs::create_directories(m_folder / "b");
        fs::copy_file(test::demoDataDir() / "demo.asf", m_folder / "demo.asf");
        fs::copy_file(test::demoDataDir() / "demo.amc", m_folder / "demo_1.amc");
        fs::copy_file(test::demoDataDir() / "demo.amc", m_folder / "demo_2.amc");
        fs::copy_file(test::demoDataDir() / "demo.asf", m_folder / "b" / "broken.asf");
        std::ofstream(m_folder / "b" / "broken.amc") << ":FULLY-SPECIFIED\n:DEGREES\n1\nroot 1 2 three\n";
        fs::create_directories(m_folder / "lonely");
        fs::copy_file(test::demoDataDir() / "demo.amc", m_folder / "lonely" / "take.amc");
        m_options.params.k = 6;
        m_options.params.sigmaFrames = 300.0;
        m_options.jobs = 2;
        m_options.report = [this](const std::string& clip, const std::string& outcome, const std::string&) {
            m_outcomes[clip] = outcome;
        };
    }

    LibraryState update(const LibraryState& previous, LibraryUpdateSummary& summary)
    {
        m_outcomes.clear();
        return LibraryUpdater::update(ClipLibrary::scan(m_folder), previous, m_options, &summary);
    }

    test::TempDir m_dir;
    fs::path m_folder;
    LibraryUpdateOptions m_options;
    std::map<std::string, std::string> m_outcomes;
};

TEST_F(LibraryUpdaterTest, SegmentsSkipsUnchangedAndKeepsHandEditedResults)
{
    LibraryUpdateSummary summary;
    const LibraryState first = update({}, summary);
    EXPECT_EQ(summary.segmented, 2);
    EXPECT_EQ(summary.failed, 2);
    ASSERT_EQ(first.clips.size(), 4u);
    EXPECT_EQ(first.clips[0].relativePath, "b/broken.amc");
    EXPECT_EQ(first.clips[0].status, LibraryClipStatus::Error);
    EXPECT_NE(first.clips[0].error.find("broken.amc:4"), std::string::npos) << first.clips[0].error;
    const LibraryClipState& one = first.clips[1];
    const LibraryClipState& two = first.clips[2];
    EXPECT_EQ(one.relativePath, "demo_1.amc");
    EXPECT_EQ(one.status, LibraryClipStatus::Segmented);
    EXPECT_EQ(one.frames, 4320);
    EXPECT_EQ(one.fps, 120.0);
    EXPECT_EQ(one.segmentCount(), 6);
    EXPECT_EQ(one.fileSize, fs::file_size(m_folder / "demo_1.amc"));
    ASSERT_TRUE(one.params.has_value());
    EXPECT_EQ(one.params->k, 6);
    // The same motion twice: the library gives both the same behaviours.
    EXPECT_EQ(two.cuts, one.cuts);
    EXPECT_EQ(two.labels, one.labels);
    ASSERT_EQ(one.names.size(), 6u);
    EXPECT_EQ(one.names[0], first.behaviours.at(one.labels[0]));
    EXPECT_EQ(first.clips[3].relativePath, "lonely/take.amc");
    EXPECT_EQ(first.clips[3].status, LibraryClipStatus::Error);
    EXPECT_NE(first.clips[3].error.find("no ASF found beside"), std::string::npos) << first.clips[3].error;

    // Nothing changed: nothing is segmented again.
    const LibraryState second = update(first, summary);
    EXPECT_EQ(summary.segmented, 0);
    EXPECT_EQ(summary.unchanged, 2);
    EXPECT_EQ(m_outcomes["demo_1.amc"], "unchanged");
    EXPECT_EQ(second.clips[1], first.clips[1]);

    // A person edits demo_1 and its file changes; demo_2's file changes too.
    LibraryState edited = second;
    edited.clips[1].status = LibraryClipStatus::HandEdited;
    edited.clips[1].cuts = {1000, 2000};
    edited.clips[1].labels = {7, 8, 7};
    edited.behaviours[7] = "stroll";
    edited.behaviours[8] = "hop";
    for (const char* name : {"demo_1.amc", "demo_2.amc"})
        fs::last_write_time(m_folder / name, fs::last_write_time(m_folder / name) + std::chrono::seconds(5));
    const LibraryState third = update(edited, summary);
    EXPECT_EQ(summary.segmented, 1);
    EXPECT_EQ(summary.handEdited, 1);
    EXPECT_EQ(m_outcomes["demo_1.amc"], "hand-edited");
    EXPECT_EQ(m_outcomes["demo_2.amc"], "segmented");
    EXPECT_EQ(third.clips[1], edited.clips[1]); // untouched, stale file and all
    EXPECT_EQ(third.behaviours.at(7), "stroll");
    EXPECT_EQ(third.behaviours.at(8), "hop");
    for (int label : third.clips[2].labels)
        EXPECT_GE(label, 9); // found behaviours are numbered after the edited ones

    // A hand-edited clip whose file is gone is kept; a segmented one is dropped.
    fs::remove(m_folder / "demo_1.amc");
    fs::remove(m_folder / "demo_2.amc");
    const LibraryState fourth = update(third, summary);
    EXPECT_EQ(summary.removed, 1);
    ASSERT_NE(fourth.find("demo_1.amc"), nullptr);
    EXPECT_EQ(fourth.find("demo_2.amc"), nullptr);
}

TEST_F(LibraryUpdaterTest, ProgressCountsTheClipsAndCancels)
{
    std::vector<double> fractions;
    m_options.jobs = 1;
    m_options.progress = [&](double f) {
        fractions.push_back(f);
        return true;
    };
    LibraryUpdateSummary summary;
    update({}, summary);
    EXPECT_EQ(fractions, (std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0})); // four clips to read
    fractions.clear();
    m_options.progress = [&](double f) {
        fractions.push_back(f);
        return f < 0.25; // stop after the first clip
    };
    EXPECT_THROW(update({}, summary), OperationCancelled);
    EXPECT_EQ(fractions, (std::vector<double>{0.0, 0.25}));
}

TEST_F(LibraryUpdaterTest, FileStampsTellAChange)
{
    std::uintmax_t size = 0;
    std::int64_t before = 0, after = 0;
    ASSERT_TRUE(LibraryUpdater::fileStamp(m_folder / "demo_1.amc", size, before));
    EXPECT_EQ(size, fs::file_size(m_folder / "demo_1.amc"));
    EXPECT_GT(before, 1'500'000'000'000'000'000); // after 2017, in ns since 1970
    fs::last_write_time(m_folder / "demo_1.amc", fs::last_write_time(m_folder / "demo_1.amc") + std::chrono::milliseconds(1));
    ASSERT_TRUE(LibraryUpdater::fileStamp(m_folder / "demo_1.amc", size, after));
    EXPECT_EQ(after - before, 1'000'000);
    EXPECT_FALSE(LibraryUpdater::fileStamp(m_folder / "missing.amc", size, after));
}

} // namespace
} // namespace motioncuts
