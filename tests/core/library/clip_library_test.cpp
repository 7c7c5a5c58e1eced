// SPDX-License-Identifier: MIT
#include "core/library/clip_library.h"

#include "tests/core/io/io_test_util.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include <unistd.h>

namespace motioncuts {
namespace {

namespace fs = std::filesystem;

void copyFixture(const fs::path& from, const fs::path& to)
{
    fs::create_directories(to.parent_path());
    fs::copy_file(from, to);
}

std::vector<std::string> relativePaths(const ClipLibrary& library)
{
    std::vector<std::string> paths;
    for (const LibraryClip& clip : library.clips())
        paths.push_back(clip.relativePath);
    return paths;
}

TEST(ClipLibrary, FindsAmcAndBvhRecursivelySortedWithTheirSkeletons)
{
    test::TempDir dir;
    const fs::path data = test::testDataDir();
    copyFixture(data / "asf/minimal.asf", dir.path() / "subject/minimal.asf");
    copyFixture(data / "amc/minimal.amc", dir.path() / "subject/minimal_01.amc");
    copyFixture(data / "amc/minimal.amc", dir.path() / "subject/deeper/minimal_02.AMC"); // no ASF here
    copyFixture(data / "bvh/figure_m.bvh", dir.path() / "bvh/figure.BVH");
    copyFixture(data / "bvh/figure_cm.bvh", dir.path() / "a.bvh");
    dir.write("notes.txt", "not a clip\n");
    fs::create_directories(dir.path() / "folder.amc"); // a folder named like a clip is not one

    const ClipLibrary library = ClipLibrary::scan(dir.path());
    EXPECT_EQ(library.folder(), dir.path());
    ASSERT_EQ(relativePaths(library),
              (std::vector<std::string>{"a.bvh", "bvh/figure.BVH", "subject/deeper/minimal_02.AMC", "subject/minimal_01.amc"}));
    const auto& clips = library.clips();
    EXPECT_EQ(clips[0].format, ClipFormat::Bvh);
    EXPECT_TRUE(clips[0].skeletonPath.empty());
    EXPECT_TRUE(clips[0].error.empty());
    EXPECT_EQ(clips[1].absolutePath, dir.path() / "bvh/figure.BVH");
    EXPECT_EQ(clips[2].format, ClipFormat::Acclaim);
    EXPECT_TRUE(clips[2].skeletonPath.empty());
    EXPECT_EQ(clips[2].error, "no ASF found beside " + (dir.path() / "subject/deeper/minimal_02.AMC").string());
    EXPECT_EQ(clips[3].skeletonPath, dir.path() / "subject/minimal.asf");
    EXPECT_TRUE(clips[3].error.empty());
}

TEST(ClipLibrary, AnEmptyFolderHasNoClips)
{
    test::TempDir dir;
    EXPECT_TRUE(ClipLibrary::scan(dir.path()).clips().empty());
}

TEST(ClipLibrary, RefusesWhatIsNotAFolder)
{
    test::TempDir dir;
    const std::string file = dir.write("clip.bvh", "HIERARCHY\n");
    try {
        ClipLibrary::scan(file);
        FAIL() << "expected a refusal";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), file + ": not a folder");
    }
    EXPECT_THROW(ClipLibrary::scan(dir.path() / "missing"), std::runtime_error);
}

TEST(ClipLibrary, DoesNotFollowALinkBackUpTheTree)
{
    test::TempDir dir;
    copyFixture(test::testDataDir() / "bvh/figure_m.bvh", dir.path() / "inner/figure.bvh");
    fs::create_directory_symlink(dir.path(), dir.path() / "inner/loop");
    EXPECT_EQ(relativePaths(ClipLibrary::scan(dir.path())), (std::vector<std::string>{"inner/figure.bvh"}));
}

TEST(ClipLibrary, SkipsAFolderItCannotRead)
{
    if (::geteuid() == 0)
        GTEST_SKIP() << "running as root, which reads every folder whatever its permissions";
    test::TempDir dir;
    copyFixture(test::testDataDir() / "bvh/figure_m.bvh", dir.path() / "open/figure.bvh");
    copyFixture(test::testDataDir() / "bvh/figure_m.bvh", dir.path() / "closed/figure.bvh");
    fs::permissions(dir.path() / "closed", fs::perms::none);
    const std::vector<std::string> found = relativePaths(ClipLibrary::scan(dir.path()));
    fs::permissions(dir.path() / "closed", fs::perms::owner_all);
    EXPECT_EQ(found, (std::vector<std::string>{"open/figure.bvh"}));
}

TEST(ClipLibrary, ListsTheSharedCmuClipsWithTheSubjectsAsf)
{
    MOTIONCUTS_REQUIRE_SHARED(test::sharedFile("cmu/86/86.asf"));
    const ClipLibrary library = ClipLibrary::scan(test::sharedFile("cmu/86"));
    ASSERT_EQ(relativePaths(library), (std::vector<std::string>{"86_01.amc", "86_09.amc"}));
    for (const LibraryClip& clip : library.clips())
        EXPECT_EQ(clip.skeletonPath, test::sharedFile("cmu/86/86.asf"));
}

} // namespace
} // namespace motioncuts
