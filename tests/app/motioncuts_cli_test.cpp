// SPDX-License-Identifier: MIT
// Tests app/motioncuts-cli (info, export, make-demo, segment, evaluate, batch) through the built binary.
#include "core/io/amc_reader.h"
#include "core/io/clip_loader.h"
#include "core/io/ground_truth_reader.h"
#include "core/eval/cut_evaluation.h"
#include "tests/support/read_bytes.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

namespace motioncuts {
namespace {

namespace fs = std::filesystem;

using test::readBytes;

struct CliRun {
    int exitCode = -1;
    std::string out;
    std::string err;
};

class CliTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        m_dir = fs::temp_directory_path() / ("motioncuts-cli-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }

    /// Runs motioncuts-cli with `args` (already shell-quoted where needed).
    CliRun run(const std::string& args) const
    {
        const fs::path out = m_dir / "stdout.txt";
        const fs::path err = m_dir / "stderr.txt";
        const std::string command = std::string("'") + MOTIONCUTS_CLI_PATH + "' " + args + " >'" + out.string()
                                    + "' 2>'" + err.string() + "'";
        const int status = std::system(command.c_str());
        CliRun result;
        result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        result.out = readBytes(out);
        result.err = readBytes(err);
        fs::remove(out);
        fs::remove(err);
        return result;
    }
    static std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

    fs::path m_dir;
};

#define EXPECT_CONTAINS(text, part) EXPECT_NE((text).find(part), std::string::npos) << "missing \"" << (part) << "\" in:\n" << (text)

TEST_F(CliTest, BadUsageExitsWithTwo)
{
    EXPECT_EQ(run("").exitCode, 2);
    const CliRun unknown = run("frobnicate");
    EXPECT_EQ(unknown.exitCode, 2);
    EXPECT_CONTAINS(unknown.err, "unknown command");
    EXPECT_EQ(run("info").exitCode, 2);
    EXPECT_EQ(run("info a.amc b.amc").exitCode, 2);
    EXPECT_EQ(run("info a.amc --bogus").exitCode, 2);
    EXPECT_EQ(run("info a.amc --fps abc").exitCode, 2);
    EXPECT_EQ(run("export a.amc --out x").exitCode, 2);        // no --range
    EXPECT_EQ(run("export a.amc --range 1:2").exitCode, 2);    // no --out
    EXPECT_EQ(run("export a.amc --range 1-2 --out x").exitCode, 2);
    EXPECT_EQ(run("export a.amc --range 1:2 --out x --format fbx").exitCode, 2);
    EXPECT_EQ(run("make-demo").exitCode, 2);
    EXPECT_EQ(run("make-demo --out x extra").exitCode, 2);
}

TEST_F(CliTest, InfoDescribesACmuClip)
{
    const fs::path path = test::sharedFile("cmu/86/86_01.amc");
    MOTIONCUTS_REQUIRE_SHARED(path);
    const Clip clip = loadClip(path.string());
    const CliRun r = run("info " + quoted(path));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_CONTAINS(r.out, "asf: " + test::sharedFile("cmu/86/86.asf").string());
    EXPECT_CONTAINS(r.out, "skeleton: " + clip.skeleton.name);
    EXPECT_CONTAINS(r.out, "joints: " + std::to_string(clip.skeleton.joints.size()) + " ");
    EXPECT_CONTAINS(r.out, "dofs: 62\n");
    EXPECT_CONTAINS(r.out, "frames: 4579\n");
    EXPECT_CONTAINS(r.out, "first frame: 1\nlast frame: 4579\n");
    EXPECT_CONTAINS(r.out, "fps: 120\n");
    EXPECT_CONTAINS(r.out, "duration: 38.158 s\n");
    EXPECT_CONTAINS(r.out, "  lhumerus  lclavicle  rx ry rz\n");
    EXPECT_CONTAINS(r.out, "  lhipjoint  root  (none)\n");

    const CliRun slow = run("info " + quoted(path) + " --fps 60");
    ASSERT_EQ(slow.exitCode, 0) << slow.err;
    EXPECT_CONTAINS(slow.out, "duration: 76.317 s\n");
}

TEST_F(CliTest, InfoOnBadInputExitsWithOne)
{
    const CliRun missing = run("info " + quoted(m_dir / "nothing.amc"));
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_CONTAINS(missing.err, "nothing.amc");
    // An AMC with no ASF beside it.
    std::ofstream(m_dir / "lonely.amc") << ":FULLY-SPECIFIED\n:DEGREES\n1\nroot 0 0 0 0 0 0\n";
    const CliRun lonely = run("info " + quoted(m_dir / "lonely.amc"));
    EXPECT_EQ(lonely.exitCode, 1);
    EXPECT_CONTAINS(lonely.err, "--asf");
}

TEST_F(CliTest, InfoOnTheShippedDemo)
{
    const CliRun r = run("info " + quoted(test::demoDataDir() / "demo.amc"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_CONTAINS(r.out, "skeleton: MotionCutsDemo\n");
    EXPECT_CONTAINS(r.out, "frames: 4320\n");
    EXPECT_CONTAINS(r.out, "duration: 36.000 s\n");
}

TEST_F(CliTest, ExportAmcRangeWritesExactFramesAndTheAsf)
{
    const fs::path path = test::sharedFile("cmu/86/86_01.amc");
    MOTIONCUTS_REQUIRE_SHARED(path);
    const Clip clip = loadClip(path.string());
    const fs::path out = m_dir / "out";
    const CliRun r = run("export " + quoted(path) + " --range 100:219 --out " + quoted(out));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    ASSERT_TRUE(fs::exists(out / "86_01_100-219.amc"));
    EXPECT_EQ(readBytes(out / "86.asf"), readBytes(clip.skeletonPath));

    // The export reads back on its own (its ASF is found beside it) with the same values.
    const Clip part = loadClip((out / "86_01_100-219.amc").string());
    ASSERT_EQ(part.motion.frameCount(), 120);
    EXPECT_EQ(part.motion.firstFrame, 1);
    const auto begin = clip.motion.values.begin() + 99 * clip.motion.channelCount;
    EXPECT_TRUE(std::equal(part.motion.values.begin(), part.motion.values.end(), begin));

    // A second range into the same folder shares the ASF; repeating a range needs --force.
    EXPECT_EQ(run("export " + quoted(path) + " --range 220:300 --out " + quoted(out)).exitCode, 0);
    const CliRun again = run("export " + quoted(path) + " --range 100:219 --out " + quoted(out));
    EXPECT_EQ(again.exitCode, 1);
    EXPECT_CONTAINS(again.err, "exists; pass --force to overwrite");
    EXPECT_EQ(run("export " + quoted(path) + " --range 100:219 --out " + quoted(out) + " --force").exitCode, 0);
}

TEST_F(CliTest, ExportBvh)
{
    const fs::path path = test::sharedFile("cmu/86/86_01.amc");
    MOTIONCUTS_REQUIRE_SHARED(path);
    const CliRun r = run("export " + quoted(path) + " --range 1:120 --format bvh --out " + quoted(m_dir));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string bvh = readBytes(m_dir / "86_01_1-120.bvh");
    EXPECT_EQ(bvh.rfind("HIERARCHY\nROOT root\n", 0), 0u);
    EXPECT_CONTAINS(bvh, "MOTION\nFrames: 120\nFrame Time: 0.008333333333333333\n");
}

TEST_F(CliTest, ExportRejectsRangesOutsideTheClip)
{
    const fs::path path = test::sharedFile("cmu/other/124/124_03.amc");
    MOTIONCUTS_REQUIRE_SHARED(path);
    // This clip numbers its frames 700..1319.
    for (const char* range : {"1:10", "690:710", "1300:1320", "800:799"}) {
        const CliRun r = run("export " + quoted(path) + " --range " + range + " --out " + quoted(m_dir));
        EXPECT_EQ(r.exitCode, 1) << range;
        EXPECT_FALSE(r.err.empty());
    }
    EXPECT_CONTAINS(run("export " + quoted(path) + " --range 1:10 --out " + quoted(m_dir)).err, "frames 700 to 1319");
    EXPECT_CONTAINS(run("export " + quoted(path) + " --range 800:799 --out " + quoted(m_dir)).err, "after the last");
    EXPECT_TRUE(fs::is_empty(m_dir)) << "a refused export writes nothing";
    const CliRun ok = run("export " + quoted(path) + " --range 700:709 --out " + quoted(m_dir));
    ASSERT_EQ(ok.exitCode, 0) << ok.err;
    EXPECT_EQ(loadClip((m_dir / "124_03_700-709.amc").string()).motion.frameCount(), 10);
}

TEST_F(CliTest, MakeDemoReproducesTheShippedFiles)
{
    const fs::path out = m_dir / "demo";
    const CliRun r = run("make-demo --out " + quoted(out));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char* name : {"demo.asf", "demo.amc", "demo_groundtruth.csv"})
        EXPECT_TRUE(readBytes(out / name) == readBytes(test::demoDataDir() / name)) << name << " differs from data/";
    const CliRun again = run("make-demo --out " + quoted(out));
    EXPECT_EQ(again.exitCode, 1);
    EXPECT_CONTAINS(again.err, "exists; pass --force to overwrite");
    EXPECT_EQ(run("make-demo --out " + quoted(out) + " --force").exitCode, 0);
}

} // namespace
} // namespace motioncuts

namespace motioncuts {
namespace {

// ---- segment, evaluate, batch ---------------------------------------------------------

TEST_F(CliTest, SegmentWritesContiguousSegmentsThatFindTheDemoBehaviours)
{
    const fs::path out = m_dir / "cuts.csv";
    const CliRun r = run("segment " + quoted(test::demoDataDir() / "demo.amc") + " --k 6 --out " + quoted(out));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const GroundTruth cuts = GroundTruthReader::readCutsCsv(out.string());
    ASSERT_EQ(cuts.segments.size(), 6u);
    EXPECT_EQ(cuts.segments.front().firstFrame, 1);
    EXPECT_EQ(cuts.segments.back().lastFrame, 4320);
    std::vector<int> reported;
    for (const auto& cut : cuts.cuts)
        reported.push_back(cut.frame);
    const GroundTruth truth = GroundTruthReader::readCutsCsv((test::demoDataDir() / "demo_groundtruth.csv").string());
    EvaluationOptions options;
    options.fps = 120.0;
    EXPECT_GE(evaluateCuts(reported, truth, options).f1, 80.0) << r.out;
}

TEST_F(CliTest, SegmentJsonCarriesEveryParameterAndTheNcut)
{
    const fs::path out = m_dir / "cuts.json";
    const CliRun r = run("segment " + quoted(test::demoDataDir() / "demo.amc") + " --sigma 90 --k 4 --method spectral --out "
                         + quoted(out));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string json = readBytes(out);
    EXPECT_CONTAINS(json, "\"method\": \"spectral\"");
    EXPECT_CONTAINS(json, "\"sigma_frames\": 90");
    EXPECT_CONTAINS(json, "\"k\": 4");
    EXPECT_CONTAINS(json, "\"ncut\": ");
    EXPECT_CONTAINS(json, "\"segments\"");
    // Nothing is overwritten without --force.
    EXPECT_EQ(run("segment " + quoted(test::demoDataDir() / "demo.amc") + " --out " + quoted(out)).exitCode, 1);
}

TEST_F(CliTest, SegmentRejectsBadUsageAndBadInput)
{
    const std::string demo = quoted(test::demoDataDir() / "demo.amc");
    EXPECT_EQ(run("segment " + demo + " --k 0 --out " + quoted(m_dir / "a.csv")).exitCode, 2);
    EXPECT_EQ(run("segment " + demo + " --out " + quoted(m_dir / "a.txt")).exitCode, 2);
    EXPECT_EQ(run("segment " + demo + " --method magic --out " + quoted(m_dir / "a.csv")).exitCode, 2);
    const CliRun missing = run("segment " + quoted(m_dir / "none.amc") + " --out " + quoted(m_dir / "a.csv"));
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_CONTAINS(missing.err, "none.amc");
}

TEST_F(CliTest, EvaluatePrintsEveryMethodSideBySide)
{
    const CliRun r = run("evaluate --no-auto --trial demo --gt " + quoted(test::demoDataDir() / "demo_groundtruth.csv") + " "
                         + quoted(test::demoDataDir() / "demo.amc"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char* method : {"spectral (paper)", "exact (default)", "pca", "ppca", "gmm"})
        EXPECT_CONTAINS(r.out, method);
    EXPECT_CONTAINS(r.out, "K = ground truth's segment count");
}

TEST_F(CliTest, BatchIsResumableAndReportsABadClipWithoutStopping)
{
    const fs::path input = m_dir / "in";
    fs::create_directories(input / "good");
    fs::create_directories(input / "bad");
    fs::copy_file(test::demoDataDir() / "demo.amc", input / "good" / "demo.amc");
    fs::copy_file(test::demoDataDir() / "demo.asf", input / "good" / "demo.asf");
    fs::copy_file(test::demoDataDir() / "demo.asf", input / "bad" / "bad.asf");
    std::ofstream(input / "bad" / "bad.amc") << ":FULLY-SPECIFIED\n:DEGREES\n1\nroot 1 2 three\n";
    const fs::path output = m_dir / "out";

    const CliRun first = run("batch " + quoted(input) + " --out " + quoted(output) + " --jobs 2 --k 6");
    EXPECT_EQ(first.exitCode, 1) << first.out << first.err; // one clip failed
    EXPECT_TRUE(fs::exists(output / "good" / "demo.json"));
    const std::string summary = readBytes(output / "summary.csv");
    EXPECT_CONTAINS(summary, "good/demo.amc,ok,4320,6,");
    EXPECT_CONTAINS(summary, "bad/bad.amc,error,");
    EXPECT_CONTAINS(summary, "bad.amc:4"); // the reader's file:line

    const CliRun second = run("batch " + quoted(input) + " --out " + quoted(output) + " --k 6");
    EXPECT_CONTAINS(readBytes(output / "summary.csv"), "good/demo.amc,skipped,");
    EXPECT_CONTAINS(second.out, "1 already done");
}

} // namespace
} // namespace motioncuts
