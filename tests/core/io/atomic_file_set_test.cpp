// SPDX-License-Identifier: MIT
#include "core/io/atomic_file_set.h"

#include "core/io/scoped_file_system.h"
#include "tests/core/io/io_test_util.h"
#include "tests/support/faulty_file_system.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

namespace motioncuts {
namespace {

namespace fs = std::filesystem;
using test::FaultyFileSystem;
using test::readAll;
using Step = FaultyFileSystem::Step;

size_t entries(const fs::path& dir) { return size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator())); }

/// A segment exported as AMC + ASF with its cut list: the set the editor and the CLI write.
void addExport(AtomicFileSet& set, const fs::path& dir)
{
    set.add(dir / "86.asf", "new asf\n");
    set.add(dir / "86_01_01_walk.amc", std::string(200000, 'a'));
    set.add(dir / "86_01_cuts.csv", "new csv\n");
}

TEST(AtomicFileSet, NothingIsVisibleBeforeCommitThenEverything)
{
    test::TempDir dir;
    {
        AtomicFileSet set(false);
        addExport(set, dir.path());
        EXPECT_FALSE(fs::exists(dir.path() / "86.asf"));
        EXPECT_FALSE(fs::exists(dir.path() / "86_01_01_walk.amc"));
        set.commit();
        EXPECT_EQ(set.destinations().size(), 3u);
    }
    EXPECT_EQ(readAll(dir.path() / "86.asf"), "new asf\n");
    EXPECT_EQ(readAll(dir.path() / "86_01_01_walk.amc"), std::string(200000, 'a'));
    EXPECT_EQ(readAll(dir.path() / "86_01_cuts.csv"), "new csv\n");
    EXPECT_EQ(entries(dir.path()), 3u);
}

TEST(AtomicFileSet, DestroyedWithoutCommitWritesNothing)
{
    test::TempDir dir;
    {
        AtomicFileSet set(false);
        addExport(set, dir.path());
    }
    EXPECT_EQ(entries(dir.path()), 0u);
}

TEST(AtomicFileSet, RefusesAnExistingFileWithoutOverwriteBeforeWritingAnything)
{
    test::TempDir dir;
    dir.write("86_01_01_walk.amc", "mine");
    AtomicFileSet set(false);
    set.add(dir.path() / "86.asf", "asf");
    try {
        set.add(dir.path() / "86_01_01_walk.amc", "new");
        FAIL() << "expected a refusal";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("exists; pass --force to overwrite"), std::string::npos) << e.what();
    }
    EXPECT_THROW(set.add(dir.path() / "86.asf", "again"), std::invalid_argument);
    EXPECT_EQ(readAll(dir.path() / "86_01_01_walk.amc"), "mine");
}

TEST(AtomicFileSet, AFailedRenameRemovesWhatWasAlreadyRenamed)
{
    test::TempDir dir;
    FaultyFileSystem faults({{Step::Rename, ENOSPC, 2}});
    {
        ScopedFileSystem scope(faults);
        AtomicFileSet set(false);
        addExport(set, dir.path());
        EXPECT_THROW(set.commit(), std::runtime_error);
    }
    EXPECT_EQ(faults.injected(), 1);
    EXPECT_EQ(entries(dir.path()), 0u) << "the ASF renamed first must be gone again";
}

TEST(AtomicFileSet, AFailedRenamePutsBackTheFilesItReplaced)
{
    test::TempDir dir;
    dir.write("86.asf", "old asf\n");
    dir.write("86_01_01_walk.amc", "old amc\n");
    FaultyFileSystem faults({{Step::Rename, EROFS, 3}});
    {
        ScopedFileSystem scope(faults);
        AtomicFileSet set(true);
        addExport(set, dir.path());
        try {
            set.commit();
            FAIL() << "expected the third rename to fail";
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find("86_01_cuts.csv"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("read-only file system"), std::string::npos) << e.what();
        }
    }
    EXPECT_EQ(readAll(dir.path() / "86.asf"), "old asf\n");
    EXPECT_EQ(readAll(dir.path() / "86_01_01_walk.amc"), "old amc\n");
    EXPECT_EQ(entries(dir.path()), 2u) << "no backup or temporary left";
}

TEST(AtomicFileSet, OverwriteLeavesNoBackupsAfterSuccess)
{
    test::TempDir dir;
    dir.write("86.asf", "old asf\n");
    AtomicFileSet set(true);
    addExport(set, dir.path());
    set.commit();
    EXPECT_EQ(readAll(dir.path() / "86.asf"), "new asf\n");
    EXPECT_EQ(entries(dir.path()), 3u);
}

// Every fault, aimed at the second file of the set (the AMC after its ASF) or at the second
// rename: the folder holds exactly what it held before.
class AtomicFileSetFaultTest : public ::testing::TestWithParam<std::tuple<size_t, bool>> {};

TEST_P(AtomicFileSetFaultTest, LeavesTheFolderAsItWas)
{
    const auto [c, overwrite] = GetParam();
    FaultyFileSystem::Case fault = FaultyFileSystem::everyFault()[c];
    for (FaultyFileSystem::Fault& f : fault.faults) {
        if (f.step == Step::Rename)
            f.call = 2;
        else
            f.pathContains = ".amc";
    }
    test::TempDir dir;
    if (overwrite) {
        dir.write("86.asf", "old asf\n");
        dir.write("86_01_01_walk.amc", "old amc\n");
        dir.write("86_01_cuts.csv", "old csv\n");
    }
    FaultyFileSystem faults(fault.faults);
    {
        ScopedFileSystem scope(faults);
        try {
            AtomicFileSet set(overwrite);
            addExport(set, dir.path());
            set.commit();
            FAIL() << fault.name << ": expected a failure";
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find(fault.reason), std::string::npos) << e.what();
        }
    }
    EXPECT_GE(faults.injected(), 1);
    EXPECT_TRUE(faults.liveTemporaries().empty());
    if (overwrite) {
        EXPECT_EQ(readAll(dir.path() / "86.asf"), "old asf\n");
        EXPECT_EQ(readAll(dir.path() / "86_01_01_walk.amc"), "old amc\n");
        EXPECT_EQ(readAll(dir.path() / "86_01_cuts.csv"), "old csv\n");
        EXPECT_EQ(entries(dir.path()), 3u);
    } else {
        EXPECT_EQ(entries(dir.path()), 0u);
    }
}

INSTANTIATE_TEST_SUITE_P(EveryFault, AtomicFileSetFaultTest,
                         ::testing::Combine(::testing::Range(size_t(0), FaultyFileSystem::everyFault().size()),
                                            ::testing::Bool()),
                         [](const auto& param) { return test::faultCaseName(std::get<0>(param.param), std::get<1>(param.param)); });

} // namespace
} // namespace motioncuts
