// SPDX-License-Identifier: MIT
// Every writer of core/io through every injected fault of the FileSystem seam
// (core/io/file_system.h): the destination is untouched, no temporary is left, and the
// message names the file and the reason in plain words.
#include "core/io/amc_writer.h"
#include "core/io/asf_writer.h"
#include "core/io/bvh_writer.h"
#include "core/io/clip_loader.h"
#include "core/io/cuts_writer.h"
#include "core/io/scoped_file_system.h"
#include "tests/core/io/io_test_util.h"
#include "tests/support/faulty_file_system.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <stdexcept>

namespace motioncuts {
namespace {

namespace fs = std::filesystem;
using test::FaultyFileSystem;

const Clip& demo()
{
    static const Clip clip = loadClip((test::demoDataDir() / "demo.amc").string());
    return clip;
}

const std::vector<CutSegment> kSegments{{1, 100, "walk"}, {101, 250, "jump, high"}, {251, 400, "kick"}};

struct Writer {
    const char* name;
    const char* file;
    std::function<void(const fs::path&, bool overwrite)> write;
};

const std::vector<Writer>& writers()
{
    static const std::vector<Writer> all{
        {"CutsCsv", "cuts.csv", [](const fs::path& p, bool o) { writeCutsCsv(p, kSegments, {o}); }},
        {"CutsJson", "cuts.json", [](const fs::path& p, bool o) { writeCutsJson(p, kSegments, {{"k", "3"}}, {o}); }},
        {"AudacityLabels", "labels.txt", [](const fs::path& p, bool o) { writeAudacityLabels(p, kSegments, 120.0, {o}); }},
        {"Amc", "clip.amc", [](const fs::path& p, bool o) { AmcWriter::write(p, demo(), 0, demo().motion.frameCount() - 1, {o}); }},
        {"CopyAsf", "clip.asf", [](const fs::path& p, bool o) { AmcWriter::copyAsf(p, demo(), {o}); }},
        {"Asf", "skeleton.asf", [](const fs::path& p, bool o) { AsfWriter::write(p, demo().skeleton, {o}); }},
        {"Bvh", "clip.bvh", [](const fs::path& p, bool o) {
             BvhWriteOptions options;
             options.overwrite = o;
             BvhWriter::write(p, demo(), 0, 599, options);
         }},
    };
    return all;
}

size_t entries(const fs::path& dir) { return size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator())); }

using Param = std::tuple<size_t /*writer*/, size_t /*fault case*/, bool /*overwrite an existing file*/>;

class WriterFaultsTest : public ::testing::TestWithParam<Param> {};

TEST_P(WriterFaultsTest, LeavesTheDestinationUntouchedAndSaysWhy)
{
    const auto [w, c, overwrite] = GetParam();
    const Writer& writer = writers()[w];
    const FaultyFileSystem::Case fault = FaultyFileSystem::everyFault()[c];
    test::TempDir dir;
    const fs::path target = dir.path() / writer.file;
    if (overwrite)
        dir.write(writer.file, "the previous contents\n");

    FaultyFileSystem faults(fault.faults);
    {
        ScopedFileSystem scope(faults);
        try {
            writer.write(target, overwrite);
            FAIL() << "expected " << fault.name << " to fail";
        } catch (const std::runtime_error& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find(target.string()), std::string::npos) << what;
            EXPECT_NE(what.find(fault.reason), std::string::npos) << what;
        }
    }
    EXPECT_GE(faults.injected(), 1) << "the fault never fired";
    EXPECT_TRUE(faults.liveTemporaries().empty()) << *faults.liveTemporaries().begin();
    if (overwrite) {
        EXPECT_EQ(test::readAll(target), "the previous contents\n");
        EXPECT_EQ(entries(dir.path()), 1u);
    } else {
        EXPECT_FALSE(fs::exists(target));
        EXPECT_EQ(entries(dir.path()), 0u);
    }

    // The same call without the fault writes the file (the fault, not the call, failed).
    writer.write(target, overwrite);
    EXPECT_GT(fs::file_size(target), 0u);
    EXPECT_EQ(entries(dir.path()), 1u);
}

// A short write is no error: the writer writes the rest and the file is complete.
TEST(WriterFaults, ShortWritesStillGiveTheCompleteFile)
{
    for (const Writer& writer : writers()) {
        test::TempDir dir;
        writer.write(dir.path() / "reference", false);
        FaultyFileSystem faults({{FaultyFileSystem::Step::Write, 0, 1, false, true}});
        {
            ScopedFileSystem scope(faults);
            writer.write(dir.path() / writer.file, false);
        }
        EXPECT_EQ(faults.injected(), 1) << writer.name;
        EXPECT_EQ(test::readAll(dir.path() / writer.file), test::readAll(dir.path() / "reference")) << writer.name;
        EXPECT_EQ(entries(dir.path()), 2u) << writer.name;
    }
}

INSTANTIATE_TEST_SUITE_P(EveryWriterAndFault, WriterFaultsTest,
                         ::testing::Combine(::testing::Range(size_t(0), writers().size()),
                                            ::testing::Range(size_t(0), FaultyFileSystem::everyFault().size()),
                                            ::testing::Bool()),
                         [](const ::testing::TestParamInfo<Param>& param) {
                             return test::faultCaseName(std::get<1>(param.param), std::get<2>(param.param),
                                                        writers()[std::get<0>(param.param)].name);
                         });

} // namespace
} // namespace motioncuts
