// SPDX-License-Identifier: MIT
#include "core/io/clip_loader.h"

#include "core/io/parse_error.h"
#include "tests/core/io/io_test_util.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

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

} // namespace
