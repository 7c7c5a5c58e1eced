// SPDX-License-Identifier: MIT
#include "core/io/clip_loader.h"

#include "core/io/parse_error.h"
#include "tests/core/io/io_test_util.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <sys/stat.h>

using namespace motioncuts;
using motioncuts::test::TempDir;

namespace {

std::string fixtureText(const std::string& sub) { return test::readAll(test::testDataDir() / sub); }

TEST(ClipLoader, FindsSubjectAsfByPrefix)
{
    TempDir dir;
    dir.write("86.asf", "x");
    dir.write("87.asf", "x");
    const std::string amc = dir.write("86_01.amc", "x");
    EXPECT_EQ(findAsfFor(amc), (dir.path() / "86.asf").string());
}

TEST(ClipLoader, FallsBackToTheOnlyAsfInTheFolder)
{
    TempDir dir;
    dir.write("skeleton.ASF", "x");
    const std::string amc = dir.write("walk.amc", "x");
    EXPECT_EQ(findAsfFor(amc), (dir.path() / "skeleton.ASF").string());
}

TEST(ClipLoader, NoneOrSeveralUnmatchedAsfGiveEmpty)
{
    TempDir dir;
    const std::string amc = dir.write("walk.amc", "x");
    EXPECT_EQ(findAsfFor(amc), "");
    dir.write("a.asf", "x");
    dir.write("b.asf", "x");
    EXPECT_EQ(findAsfFor(amc), "");
}

TEST(ClipLoader, LoadsClipWithFoundAsf)
{
    TempDir dir;
    dir.write("minimal.asf", fixtureText("asf/minimal.asf"));
    const std::string amc = dir.write("minimal_01.amc", fixtureText("amc/minimal.amc"));
    const Clip clip = loadClip(amc);
    EXPECT_EQ(clip.skeletonPath, (dir.path() / "minimal.asf").string());
    EXPECT_EQ(clip.motionPath, amc);
    EXPECT_EQ(clip.skeleton.joints.size(), 5u);
    EXPECT_EQ(clip.motion.frameCount(), 3);
    EXPECT_EQ(clip.motion.firstFrame, 700);
}

TEST(ClipLoader, MissingAsfSaysPassAsf)
{
    TempDir dir;
    const std::string amc = dir.write("lonely.amc", fixtureText("amc/minimal.amc"));
    try {
        loadClip(amc);
        FAIL() << "no error";
    } catch (const ParseError& e) {
        EXPECT_NE(std::string(e.what()).find("no ASF found beside " + amc + "; pass --asf"), std::string::npos)
            << e.what();
    }
}

TEST(ClipLoader, ExplicitAsfIsUsedAndItsErrorsReported)
{
    TempDir dir;
    const std::string amc = dir.write("x.amc", fixtureText("amc/minimal.amc"));
    const std::string bad = dir.write("bad.asf", ":root\n order TX\n:bogus\n");
    try {
        loadClip(amc, bad);
        FAIL() << "no error";
    } catch (const ParseError& e) {
        EXPECT_EQ(e.path(), bad);
        EXPECT_EQ(e.line(), 3);
    }
}

// Counts the lines holding only a frame number, independently of the reader.
int countFrameLines(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    std::string line;
    int frames = 0;
    while (std::getline(in, line)) {
        while (!line.empty() && (line.back() == '\r' || line.back() == ' '))
            line.pop_back();
        if (!line.empty() && line.find_first_not_of("0123456789") == std::string::npos)
            ++frames;
    }
    return frames;
}

TEST(ClipLoader, ParsesClipTextFromMemoryAsTheFileWouldRead)
{
    const std::string asf = (test::testDataDir() / "asf" / "minimal.asf").string();
    const std::string amcPath = (test::testDataDir() / "amc" / "minimal.amc").string();
    ClipLoadOptions options;
    options.skeletonPath = asf;
    const Clip fromFile = loadClip(amcPath, options);
    const Clip fromText = parseClip(fixtureText("amc/minimal.amc"), "<stdin>", ClipFormat::Acclaim, options);
    EXPECT_EQ(fromText.motionPath, "<stdin>");
    EXPECT_EQ(fromText.skeletonPath, asf);
    EXPECT_EQ(fromText.motion.frameCount(), fromFile.motion.frameCount());
    EXPECT_EQ(fromText.motion.values, fromFile.motion.values);

    const Clip bvh = parseClip(fixtureText("bvh/figure_cm.bvh"), "<stdin>", ClipFormat::Bvh, {});
    EXPECT_EQ(bvh.format, ClipFormat::Bvh);
    EXPECT_EQ(bvh.motionPath, "<stdin>");
    EXPECT_EQ(bvh.motion.frameCount(), loadClip((test::testDataDir() / "bvh" / "figure_cm.bvh").string(), ClipLoadOptions{}).motion.frameCount());

    try {
        parseClip(fixtureText("amc/minimal.amc"), "<stdin>", ClipFormat::Acclaim, {});
        FAIL() << "an AMC without a skeleton was accepted";
    } catch (const ParseError& e) {
        EXPECT_STREQ(e.what(), "<stdin>: an AMC clip needs its skeleton; pass --asf");
    }
}

TEST(ClipLoader, FormatOptionOverridesTheExtension)
{
    TempDir dir;
    const std::string take = dir.write("take.txt", fixtureText("bvh/figure_cm.bvh"));
    ClipLoadOptions options;
    options.format = ClipFormat::Bvh;
    EXPECT_EQ(loadClip(take, options).format, ClipFormat::Bvh);
}

TEST(ClipLoader, DirectoryIsRefusedBeforeLookingForAnAsf)
{
    TempDir dir;
    std::filesystem::create_directories(dir.path() / "takes.amc");
    try {
        loadClip((dir.path() / "takes.amc").string());
        FAIL() << "a directory was accepted";
    } catch (const ParseError& e) {
        EXPECT_EQ(e.message(), "is a directory, not a file");
    }
}

TEST(ClipLoader, EveryCmuAmcReadsWithItsAsfAndHasTheReadmeFrameCount)
{
    const auto root = test::sharedFile("cmu");
    {
        const auto path = root / "README.md"; // the macro needs its argument spelled `path`
        MOTIONCUTS_REQUIRE_SHARED(path);
    }
    // Frame counts as listed in /work/shared/data/cmu/README.md (118_xx: only a range is given).
    const std::map<std::string, int> readme = {
        {"86_01", 4579}, {"86_09", 4794},
        {"02_01", 343}, {"02_02", 298}, {"02_03", 173}, {"02_04", 483}, {"02_05", 1854},
        {"02_06", 2235}, {"02_07", 2251}, {"02_08", 1500}, {"02_09", 1033}, {"02_10", 2645},
        {"10_01", 801}, {"10_02", 590}, {"10_03", 362}, {"10_05", 436}, {"10_06", 572},
        {"16_01", 322}, {"16_02", 466}, {"16_03", 410}, {"16_04", 380}, {"16_05", 295},
        {"16_06", 407}, {"16_07", 422}, {"16_09", 496}, {"16_10", 461},
        {"64_01", 448}, {"64_02", 493}, {"64_03", 444}, {"64_04", 412}, {"64_05", 387},
        {"64_06", 529}, {"64_07", 376}, {"64_08", 364}, {"64_09", 452}, {"64_10", 562},
        {"124_01", 643}, {"124_02", 699}, {"124_03", 620},
    };
    int files = 0, listed = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
        if (entry.path().extension() != ".amc")
            continue;
        const std::string stem = entry.path().stem().string();
        SCOPED_TRACE(entry.path().string());
        const Clip clip = loadClip(entry.path().string());
        const int frames = clip.motion.frameCount();
        EXPECT_EQ(frames, countFrameLines(entry.path()));
        EXPECT_EQ(clip.motion.channelCount, clip.skeleton.channelCount());
        if (const auto it = readme.find(stem); it != readme.end()) {
            EXPECT_EQ(frames, it->second);
            ++listed;
        } else {
            EXPECT_EQ(stem.rfind("118_", 0), 0u) << "not in the README table";
            EXPECT_GE(frames, 480);
            EXPECT_LE(frames, 825);
        }
        EXPECT_EQ(clip.motion.firstFrame, stem == "124_03" ? 700 : 1);
        ++files;
    }
    EXPECT_EQ(listed, int(readme.size()));
    EXPECT_EQ(files, int(readme.size()) + 30);
}

// --- reading from awkward places ------------------------------------------------------------

/// The demo clip copied into `folder` as `<stem>_01.amc` with `<stem>.asf`.
std::string copyDemo(const std::filesystem::path& folder, const std::string& stem)
{
    std::filesystem::create_directories(folder);
    std::filesystem::copy_file(test::demoDataDir() / "demo.asf", folder / (stem + ".asf"));
    std::filesystem::copy_file(test::demoDataDir() / "demo.amc", folder / (stem + "_01.amc"));
    return (folder / (stem + "_01.amc")).string();
}

TEST(ClipLoader, PathsWithSpacesAndNonAsciiCharactersLoadWithTheirAsf)
{
    TempDir dir;
    const std::string amc = copyDemo(dir.path() / "Prises de vue été" / "東京 take", "sujet ü");
    const Clip clip = loadClip(amc);
    EXPECT_EQ(clip.skeletonPath, (dir.path() / "Prises de vue été" / "東京 take" / "sujet ü.asf").string());
    EXPECT_EQ(clip.motion.frameCount(), loadClip((test::demoDataDir() / "demo.amc").string()).motion.frameCount());
}

TEST(ClipLoader, AClipInAReadOnlyFolderReads)
{
    TempDir dir;
    const std::string amc = copyDemo(dir.path() / "archive", "86");
    namespace fs = std::filesystem;
    fs::permissions(dir.path() / "archive", fs::perms::owner_read | fs::perms::owner_exec);
    fs::permissions(amc, fs::perms::owner_read);
    const Clip clip = loadClip(amc);
    EXPECT_GT(clip.motion.frameCount(), 0);
    fs::permissions(dir.path() / "archive", fs::perms::owner_all); // so TempDir can remove it
}

// A FIFO named like the skeleton is no ASF (reading it could block forever): not picked up
// beside the clip, and refused when named explicitly.
TEST(ClipLoader, AnAsfThatIsAFifoIsRefusedWithoutBlocking)
{
    TempDir dir;
    std::filesystem::copy_file(test::demoDataDir() / "demo.amc", dir.path() / "86_01.amc");
    const std::string fifo = (dir.path() / "86.asf").string();
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    try {
        loadClip((dir.path() / "86_01.amc").string());
        FAIL() << "a FIFO was read as an ASF";
    } catch (const ParseError& e) {
        EXPECT_EQ(e.path(), (dir.path() / "86_01.amc").string());
        EXPECT_NE(e.message().find("no ASF found"), std::string::npos) << e.what();
    }
    try {
        loadClip((dir.path() / "86_01.amc").string(), fifo);
        FAIL() << "a FIFO was read as an ASF";
    } catch (const ParseError& e) {
        EXPECT_EQ(e.path(), fifo);
        EXPECT_NE(e.message().find("named pipe (FIFO)"), std::string::npos) << e.what();
    }
}

// A clip cut off in the middle of a line (a copy that did not finish, a full disk on the
// writer's side) is refused with the file, the line and what was expected there.
TEST(ClipLoader, AClipTruncatedMidLineNamesTheLineAndWhatIsMissing)
{
    const std::string full = test::readAll(test::demoDataDir() / "demo.amc");
    TempDir dir;
    std::filesystem::copy_file(test::demoDataDir() / "demo.asf", dir.path() / "86.asf");
    for (const double fraction : {0.001, 0.1, 0.37, 0.5, 0.93, 0.9999}) {
        size_t cut = size_t(double(full.size()) * fraction);
        // Inside a bone line, after its name: some of its values are missing.
        while (full[cut] != ' ')
            ++cut;
        cut += 1;
        const int line = int(std::count(full.begin(), full.begin() + std::ptrdiff_t(cut), '\n')) + 1;
        const std::string amc = dir.write("86_01.amc", full.substr(0, cut));
        try {
            loadClip(amc);
            ADD_FAILURE() << "truncated at byte " << cut << " was accepted";
        } catch (const ParseError& e) {
            EXPECT_EQ(e.path(), amc);
            EXPECT_EQ(e.line(), line) << e.what();
            EXPECT_NE(e.message().find("expected"), std::string::npos) << e.what();
        }
    }
}

TEST(ClipLoader, ABvhTruncatedInItsMotionNamesTheFrameThatIsShort)
{
    TempDir dir;
    const std::string bvh = fixtureText("bvh/figure_cm.bvh");
    ASSERT_FALSE(bvh.empty());
    const size_t motion = bvh.find("MOTION");
    ASSERT_NE(motion, std::string::npos);
    const std::string path = dir.write("cut off.bvh", bvh.substr(0, bvh.size() - 8));
    try {
        loadClip(path, ClipLoadOptions{});
        FAIL() << "a truncated BVH was accepted";
    } catch (const ParseError& e) {
        EXPECT_EQ(e.path(), path);
        EXPECT_GT(e.line(), 0) << e.what();
    }
}

} // namespace
