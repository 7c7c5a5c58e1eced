// SPDX-License-Identifier: MIT
// Tests app/motioncuts-cli (info, export, make-demo, segment, evaluate, batch, bench) through the
// built binary; the in-process CommandLine lists the options every --help must show.
#include "command_line.h"
#include "info_command.h"

#include "core/io/amc_reader.h"
#include "core/io/clip_loader.h"
#include "core/io/ground_truth_reader.h"
#include "core/eval/cut_evaluation.h"
#include "core/library/library_file.h"
#include "tests/support/read_bytes.h"
#include "tests/support/shared_data.h"

#include <CLI/CLI.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace motioncuts {
namespace {

namespace fs = std::filesystem;

using test::readBytes;
using Json = nlohmann::json;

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

TEST_F(CliTest, BehavioursGroupSegmentsAndTheirCountCanBeForced)
{
    const std::string demo = quoted(test::demoDataDir() / "demo.amc");
    auto labels = [&](const std::string& extra) {
        const CliRun r = run("segment " + demo + " -k 6 -o - " + extra);
        EXPECT_EQ(r.exitCode, 0) << r.err;
        std::set<std::string> distinct;
        std::istringstream rows(r.out);
        std::string row;
        std::getline(rows, row); // header
        while (std::getline(rows, row))
            distinct.insert(row.substr(row.rfind(',') + 1));
        return distinct;
    };
    EXPECT_EQ(labels("--behaviours 6").size(), 6u);
    EXPECT_EQ(labels("--behaviours 1"), (std::set<std::string>{"behaviour0"}));
    const auto automatic = labels("");
    EXPECT_GE(automatic.size(), 1u);
    EXPECT_LE(automatic.size(), 6u);
    EXPECT_EQ(run("segment " + demo + " -o - --behaviours -1").exitCode, 2);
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

TEST_F(CliTest, EvaluateSplicesPrintsTheSideBySideTablePerDataSet)
{
    MOTIONCUTS_REQUIRE_SHARED(test::sharedFile("bandai/dataset-2"));
    const std::filesystem::path splices = test::testDataDir().parent_path() / "benchmarks/splices";
    const CliRun r = run("evaluate-splices --count 2 --seed 3 --root " + quoted(test::sharedDataDir()) + " "
                         + quoted(splices / "bandai.csv") + " " + quoted(splices / "cmu.csv"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_CONTAINS(r.out, "== bandai: 90 clips of 10 behaviours");
    EXPECT_CONTAINS(r.out, "== cmu: 10 clips of 7 behaviours");
    EXPECT_CONTAINS(r.out, "-- all data sets");
    for (const char* row : {"default, sigma 10 s, K=truth", "default, auto sigma and K", "paper features, spectral (paper)",
                            "paper features, exact", "PCA (Barbic et al.), own K", "PPCA (Barbic et al.), own K",
                            "GMM (Barbic et al.), K=truth", "K - true K, default, auto sigma and K:"})
        EXPECT_CONTAINS(r.out, row);
    EXPECT_CONTAINS(r.out, "F1@0.5s  F1@1s");
    // The same seed gives the same table.
    EXPECT_EQ(run("evaluate-splices --count 2 --seed 3 --root " + quoted(test::sharedDataDir()) + " "
                  + quoted(splices / "bandai.csv") + " " + quoted(splices / "cmu.csv")).out,
              r.out);
}

TEST_F(CliTest, EvaluateSplicesScoresLibraryWideLabels)
{
    // --library N groups N splices at once, as `library` does a folder, and scores the
    // labels over all of them: a walk in one splice and a walk in another must share one.
    MOTIONCUTS_REQUIRE_SHARED(test::sharedFile("bandai/dataset-2"));
    const std::filesystem::path splices = test::testDataDir().parent_path() / "benchmarks/splices";
    const CliRun r = run("evaluate-splices --count 4 --seed 3 --no-baselines --no-auto --library 2 --library-thresholds 0.1,0.2 --root "
                         + quoted(test::sharedDataDir()) + " " + quoted(splices / "cmu.csv"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_CONTAINS(r.out, "behaviour labels across libraries of 2 splices (2 libraries, true cuts)");
    for (const char* row : {"merged below 0.1 ", "merged below 0.2 ", "true number of behaviours "}) {
        const auto at = r.out.find(row);
        ASSERT_NE(at, std::string::npos) << row << " missing in\n" << r.out;
        const double ari = std::stod(r.out.substr(r.out.find_first_not_of(' ', at + std::strlen(row))));
        EXPECT_GE(ari, -1.0) << row;
        EXPECT_LE(ari, 1.0) << row;
        EXPECT_GT(ari, 0.3) << row << ": true cuts of clips CMU 02 tells apart well"; // measured 0.9 at seed 7
    }
    EXPECT_EQ(run("evaluate-splices --library 0 " + quoted(splices / "cmu.csv")).exitCode, 2);
}

TEST_F(CliTest, EvaluateTakesTheCutListsSegmentWritesAsGroundTruth)
{
    // "Compare my hand-edited cuts with the automatic ones": segment once, edit a label so it
    // needs quoting, then evaluate against that CSV and against the JSON.
    const std::string demo = quoted(test::demoDataDir() / "demo.amc");
    ASSERT_EQ(run("segment " + demo + " -k 6 -o " + quoted(m_dir / "mine.json")).exitCode, 0);
    ASSERT_EQ(run("segment " + demo + " -k 6 -o " + quoted(m_dir / "mine.csv")).exitCode, 0);
    std::string csv = readBytes(m_dir / "mine.csv");
    const size_t firstLabel = csv.find(",behaviour");
    ASSERT_NE(firstLabel, std::string::npos) << csv;
    csv.replace(firstLabel + 1, csv.find('\n', firstLabel) - firstLabel - 1, "\"walk, then \"\"jump\"\"\"");
    std::ofstream(m_dir / "mine.csv", std::ios::binary | std::ios::trunc) << csv;
    ASSERT_EQ(GroundTruthReader::readCuts((m_dir / "mine.csv").string()).segments.front().label, "walk, then \"jump\"");

    const Json written = Json::parse(readBytes(m_dir / "mine.json"));
    std::vector<int> writtenCuts;
    for (size_t i = 1; i < written["segments"].size(); ++i)
        writtenCuts.push_back(written["segments"][i]["start_frame"]);
    ASSERT_EQ(writtenCuts.size(), 5u);

    for (const char* name : {"mine.csv", "mine.json"}) {
        SCOPED_TRACE(name);
        const CliRun r = run("evaluate --no-auto --json -k 6 --gt " + quoted(m_dir / name) + " " + demo);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const Json report = Json::parse(r.out);
        ASSERT_EQ(report["clips"].size(), 1u);
        const Json& clip = report["clips"][0];
        EXPECT_EQ(clip["true_cuts"].get<std::vector<int>>(), writtenCuts);
        // The default method finds (nearly) its own cuts again.
        bool sawDefault = false;
        for (const Json& row : clip["tables"][0]["rows"])
            if (row["method"] == "exact (default)") {
                sawDefault = true;
                EXPECT_GE(row["f1"].get<double>(), 80.0) << r.out;
            }
        EXPECT_TRUE(sawDefault) << r.out;
    }
}

TEST_F(CliTest, DashReadsTheClipFromStandardInput)
{
    const fs::path demoDir = test::demoDataDir();
    const std::string asf = quoted(demoDir / "demo.asf");
    const std::string amc = quoted(demoDir / "demo.amc");
    const CliRun fromFile = run("info " + amc + " --json");
    const CliRun piped = run("info - --input-format amc --asf " + asf + " --json < " + amc);
    ASSERT_EQ(piped.exitCode, 0) << piped.err;
    Json a = Json::parse(fromFile.out), b = Json::parse(piped.out);
    EXPECT_EQ(b["frames"], a["frames"]);
    EXPECT_EQ(b["dofs"], a["dofs"]);
    EXPECT_EQ(b["clip"], "<stdin>");

    // segment - -o -: the same cut list as from the file.
    const CliRun cutsFromFile = run("segment " + amc + " -k 6 -o -");
    const CliRun cutsPiped = run("segment - --input-format amc --asf " + asf + " -k 6 -o - < " + amc);
    ASSERT_EQ(cutsPiped.exitCode, 0) << cutsPiped.err;
    EXPECT_EQ(cutsPiped.out, cutsFromFile.out);

    // A BVH needs no skeleton.
    const fs::path bvh = test::testDataDir() / "bvh" / "figure_cm.bvh";
    const CliRun bvhFile = run("info " + quoted(bvh) + " --json");
    const CliRun bvhPiped = run("info - --input-format bvh --json < " + quoted(bvh));
    ASSERT_EQ(bvhPiped.exitCode, 0) << bvhPiped.err;
    EXPECT_EQ(Json::parse(bvhPiped.out)["frames"], Json::parse(bvhFile.out)["frames"]);
    EXPECT_EQ(Json::parse(bvhPiped.out)["format"], "bvh");

    // --input-format also overrides a misleading extension.
    fs::copy_file(bvh, m_dir / "take.txt");
    EXPECT_EQ(run("info " + quoted(m_dir / "take.txt") + " --input-format bvh").exitCode, 0);

    // Errors in piped text name <stdin> and the line.
    const CliRun broken = run("info - --input-format bvh < " + quoted(test::testDataDir() / "broken" / "bvh_no_root.bvh"));
    EXPECT_EQ(broken.exitCode, 1);
    EXPECT_CONTAINS(broken.err, "<stdin>:2:");
}

TEST_F(CliTest, DashWithoutWhatItNeedsIsAUsageError)
{
    const std::string amc = quoted(test::demoDataDir() / "demo.amc");
    const CliRun noFormat = run("info - < " + amc);
    EXPECT_EQ(noFormat.exitCode, 2);
    EXPECT_CONTAINS(noFormat.err, "needs --input-format amc|bvh");
    const CliRun noAsf = run("segment - --input-format amc -o - < " + amc);
    EXPECT_EQ(noAsf.exitCode, 2);
    EXPECT_CONTAINS(noAsf.err, "needs --asf");
    EXPECT_EQ(run("info - --input-format fbx < " + amc).exitCode, 2);
    // export keeps --format for what it writes; the input's is --input-format.
    EXPECT_EQ(run("export - --input-format amc --asf " + quoted(test::demoDataDir() / "demo.asf") + " --range 1:10 --format bvh -o "
                  + quoted(m_dir / "out") + " < " + amc)
                  .exitCode,
              0);
    EXPECT_FALSE(fs::is_empty(m_dir / "out"));
}

TEST_F(CliTest, NonRegularFilesAreRefusedClearly)
{
    const CliRun dir = run("info " + quoted(m_dir));
    EXPECT_EQ(dir.exitCode, 1);
    EXPECT_CONTAINS(dir.err, m_dir.string() + ": is a directory, not a file");
    const fs::path fifo = m_dir / "pipe.amc";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const CliRun pipe = run("info " + quoted(fifo) + " --asf " + quoted(test::demoDataDir() / "demo.asf"));
    EXPECT_EQ(pipe.exitCode, 1);
    EXPECT_CONTAINS(pipe.err, fifo.string() + ": is a named pipe (FIFO), not a regular file");
    const fs::path bvhFifo = m_dir / "pipe.bvh";
    ASSERT_EQ(::mkfifo(bvhFifo.c_str(), 0600), 0);
    const CliRun bvhPipe = run("info " + quoted(bvhFifo));
    EXPECT_EQ(bvhPipe.exitCode, 1);
    EXPECT_CONTAINS(bvhPipe.err, "is a named pipe (FIFO), not a regular file");
    const CliRun gt = run("evaluate --gt " + quoted(fifo) + " " + quoted(test::demoDataDir() / "demo.amc"));
    EXPECT_EQ(gt.exitCode, 1);
    EXPECT_CONTAINS(gt.err, "is a named pipe (FIFO), not a regular file");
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

TEST_F(CliTest, LibrarySegmentsEveryClipOnceAndExportsItsSegments)
{
    const fs::path folder = m_dir / "library";
    fs::create_directories(folder / "take2");
    fs::copy_file(test::demoDataDir() / "demo.amc", folder / "demo.amc");
    fs::copy_file(test::demoDataDir() / "demo.asf", folder / "demo.asf");
    fs::copy_file(test::demoDataDir() / "demo.amc", folder / "take2" / "demo_2.amc");
    fs::copy_file(test::demoDataDir() / "demo.asf", folder / "take2" / "demo.asf");
    const fs::path file = m_dir / "demo.mclib";

    const CliRun first = run("library " + quoted(folder) + " --out " + quoted(file) + " -j 2 --k 6");
    ASSERT_EQ(first.exitCode, 0) << first.out << first.err;
    EXPECT_CONTAINS(first.out, "2 clips (2 segmented, 0 unchanged, 0 hand-edited, 0 failed), 12 segments, ");
    EXPECT_CONTAINS(first.err, "segmented take2/demo_2.amc: 6 segments");
    EXPECT_CONTAINS(first.out, "\n  0 behaviour0: "); // each behaviour: its count and total seconds
    const LibraryState state = LibraryFile::read(file);
    ASSERT_EQ(state.clips.size(), 2u);
    EXPECT_EQ(state.clips[0].labels, state.clips[1].labels); // the same motion: the same behaviours
    EXPECT_EQ(state.folder, folder.string());

    const CliRun again = run("library " + quoted(folder) + " --out " + quoted(file) + " --k 6");
    ASSERT_EQ(again.exitCode, 0) << again.err;
    EXPECT_CONTAINS(again.out, "2 clips (0 segmented, 2 unchanged, 0 hand-edited, 0 failed)");

    const fs::path out = m_dir / "segments";
    const CliRun exported = run("export-library " + quoted(file) + " --out " + quoted(out)
                                + " --format both --handles 12 --fps 30 --recentre --template '{clip}_{index}_{start}'");
    ASSERT_EQ(exported.exitCode, 0) << exported.err;
    EXPECT_CONTAINS(exported.out, "exported 12 segments into " + out.string());
    const Json manifest = Json::parse(readBytes(out / "manifest.json"));
    ASSERT_EQ(manifest["segments"].size(), 12u);
    for (const Json& segment : manifest["segments"]) {
        ASSERT_EQ(segment["files"].size(), 3u);
        const int sourceFrames = segment["last_written"].get<int>() - segment["first_written"].get<int>() + 1;
        for (const Json& name : segment["files"]) {
            if (name.get<std::string>().ends_with(".asf"))
                continue;
            const Clip clip = loadClip((out / name.get<std::string>()).string(), ClipLoadOptions{});
            EXPECT_EQ(clip.motion.frameCount(), (sourceFrames - 1) * 30 / 120 + 1) << name;
        }
    }
    EXPECT_TRUE(fs::exists(out / "manifest.csv"));
    EXPECT_TRUE(fs::exists(out / "demo_01_1.amc"));
    EXPECT_TRUE(fs::exists(out / "demo.asf"));

    // Only one behaviour, by name; into a folder that already holds these files.
    const std::string walk = state.behaviours.at(state.clips[0].labels[0]);
    const CliRun refused = run("export-library " + quoted(file) + " --out " + quoted(out) + " --behaviours " + walk
                               + " --template '{clip}_{index}_{start}'");
    EXPECT_EQ(refused.exitCode, 1);
    EXPECT_CONTAINS(refused.err, "exists; pass --force to overwrite");
    const CliRun forced = run("export-library " + quoted(file) + " --out " + quoted(out) + " --behaviours " + walk
                              + " --template '{clip}_{index}_{start}' --format bvh --force");
    EXPECT_EQ(forced.exitCode, 0) << forced.err;
    size_t ofWalk = 0;
    for (const LibraryClipState& clip : state.clips)
        ofWalk += size_t(std::count(clip.labels.begin(), clip.labels.end(), state.clips[0].labels[0]));
    EXPECT_GE(ofWalk, 2u); // at least the first segment of each clip
    EXPECT_EQ(Json::parse(readBytes(out / "manifest.json"))["segments"].size(), ofWalk);
}

TEST_F(CliTest, LibraryAndExportLibraryNameBadInput)
{
    const CliRun missing = run("library " + quoted(m_dir / "nowhere"));
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_CONTAINS(missing.err, (m_dir / "nowhere").string() + ": not a folder");

    const fs::path broken = test::testDataDir() / "broken" / "library_unknown_status.mclib";
    const CliRun bad = run("export-library " + quoted(broken) + " --out " + quoted(m_dir / "out"));
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_CONTAINS(bad.err, broken.string() + ":18:");
    EXPECT_CONTAINS(bad.err, "\"status\" is \"done\"; expected new, segmented, hand-edited or error");
    // A broken library file is never overwritten by `library`.
    fs::create_directories(m_dir / "clips");
    const CliRun update = run("library " + quoted(m_dir / "clips") + " --out " + quoted(broken));
    EXPECT_EQ(update.exitCode, 1);
    EXPECT_CONTAINS(update.err, broken.string() + ":18:");

    const fs::path fixture = test::testDataDir() / "library" / "two_clips.mclib";
    const CliRun placeholder = run("export-library " + quoted(fixture) + " --out " + quoted(m_dir / "out") + " --template '{clip}_{take}'");
    EXPECT_EQ(placeholder.exitCode, 2);
    EXPECT_CONTAINS(placeholder.err, "--template: unknown placeholder {take} in the name template '{clip}_{take}'; expected "
                                     "{clip}, {index}, {label}, {start} or {end}");
    const CliRun behaviour = run("export-library " + quoted(fixture) + " --out " + quoted(m_dir / "out") + " --behaviours run");
    EXPECT_EQ(behaviour.exitCode, 2);
    EXPECT_CONTAINS(behaviour.err, "--behaviours: no behaviour 'run' in " + fixture.string() + "; it has walk (0), jump (1)");
    const CliRun format = run("export-library " + quoted(fixture) + " --out " + quoted(m_dir / "out") + " --format fbx");
    EXPECT_EQ(format.exitCode, 2);
    EXPECT_FALSE(fs::exists(m_dir / "out"));
}

} // namespace
} // namespace motioncuts

namespace motioncuts {
namespace {

// ---- the generated command line: help, version, usage errors ---------------------------


/// Every command as the CLI11 app declares it, so the tests follow the declarations.
std::vector<const CLI::App*> declaredCommands(cli::CommandLine& commandLine)
{
    std::vector<const CLI::App*> commands;
    for (const CLI::App* command : commandLine.app().get_subcommands({}))
        commands.push_back(command);
    return commands;
}

TEST_F(CliTest, EveryCommandIsDeclared)
{
    cli::CommandLine commandLine;
    std::vector<std::string> names;
    for (const CLI::App* command : declaredCommands(commandLine))
        names.push_back(command->get_name());
    EXPECT_EQ(names, (std::vector<std::string>{"info", "export", "segment", "evaluate", "evaluate-splices", "batch", "library",
                                               "export-library", "bench", "make-demo"}));
}

TEST_F(CliTest, HelpOfEveryCommandListsEveryDeclaredOption)
{
    cli::CommandLine commandLine;
    const CliRun top = run("--help");
    ASSERT_EQ(top.exitCode, 0) << top.err;
    EXPECT_EQ(top.err, "");
    EXPECT_CONTAINS(top.out, "--version");
    EXPECT_EQ(run("help").out, top.out);
    for (const CLI::App* command : declaredCommands(commandLine)) {
        SCOPED_TRACE(command->get_name());
        EXPECT_CONTAINS(top.out, "  " + command->get_name() + " ");
        const CliRun help = run(command->get_name() + " --help");
        ASSERT_EQ(help.exitCode, 0) << help.err;
        EXPECT_EQ(help.err, "");
        EXPECT_EQ(help.out.rfind(command->get_description() + "\nUsage: motioncuts-cli " + command->get_name(), 0), 0u) << help.out;
        const auto options = command->get_options();
        EXPECT_GT(options.size(), 1u); // more than --help
        for (const CLI::Option* option : options) {
            if (option->get_positional()) {
                EXPECT_CONTAINS(help.out, "  " + option->get_name() + " ");
                continue;
            }
            for (const std::string& name : option->get_lnames())
                EXPECT_CONTAINS(help.out, "--" + name + " ");
            for (const std::string& name : option->get_snames())
                EXPECT_CONTAINS(help.out, "-" + name + ",");
            EXPECT_FALSE(option->get_description().empty()) << option->get_name() << " has no help text";
        }
    }
}

/// The options each command read before CLI11 (the old parser's lists): none may be lost.
TEST_F(CliTest, EveryOptionTheOldParserAcceptedIsStillDeclared)
{
    const std::map<std::string, std::vector<std::string>> accepted = {
        {"info", {"asf", "fps"}},
        {"export", {"range", "out", "format", "asf", "fps", "force"}},
        {"segment", {"sigma", "sigma-seconds", "k", "method", "features", "fps", "working-fps", "asf", "out", "min-segment",
                     "window", "export-graph", "auto", "auto-sigma", "auto-k", "no-refine", "force"}},
        {"evaluate", {"gt", "trial", "asf", "fps", "working-fps", "sigma", "k", "min-segment", "window", "sweep-sigma", "no-auto"}},
        // evaluate-splices' random splices of whole clips became splices of single-behaviour
        // runs: --clips-per-splice is --behaviours, --max-frames is --max-take (seconds).
        {"evaluate-splices", {"seed", "count", "behaviours", "max-take", "fade", "window", "min-segment", "sigma-seconds",
                              "k-rule", "k-threshold", "auto-sigmas", "objective", "sweep", "no-baselines", "no-auto", "verbose"}},
        {"batch", {"out", "jobs", "shard", "sigma", "sigma-seconds", "k", "method", "features", "fps", "working-fps", "min-segment",
                   "window", "asf", "auto", "auto-sigma", "auto-k", "no-refine"}},
        {"bench", {"asf", "fps", "working-fps", "sigma", "sigma-seconds", "k", "repeats", "splice", "frames", "features",
                   "write-splice", "baselines", "skip-spectral"}},
        {"make-demo", {"out", "force"}},
    };
    cli::CommandLine commandLine;
    for (const auto& [name, options] : accepted)
        for (const std::string& option : options)
            EXPECT_NE(commandLine.app().get_subcommand(name)->get_option_no_throw("--" + option), nullptr) << name << " --" << option;
    // The conventional short options.
    for (const char* name : {"segment", "export", "batch", "make-demo"})
        EXPECT_NE(commandLine.app().get_subcommand(name)->get_option_no_throw("-o"), nullptr) << name;
    EXPECT_NE(commandLine.app().get_subcommand("segment")->get_option_no_throw("-k"), nullptr);
    EXPECT_NE(commandLine.app().get_subcommand("batch")->get_option_no_throw("-j"), nullptr);
}

TEST_F(CliTest, CommandsRunInProcess)
{
    const std::string demo = (test::demoDataDir() / "demo.amc").string();
    std::ostringstream out, err;
    cli::CommandLine commandLine;
    ASSERT_EQ(commandLine.run({"info", demo, "--json"}, out, err), 0) << err.str();
    EXPECT_EQ(Json::parse(out.str())["frames"], 4320);

    // The options struct is the command's whole input: no parsing needed.
    cli::InfoOptions options;
    options.clipPath = demo;
    options.clip.fps = 60.0;
    std::ostringstream text;
    EXPECT_EQ(cli::runInfo(options, text), 0);
    EXPECT_CONTAINS(text.str(), "duration: 72.000 s\n");

    std::ostringstream usageOut, usageErr;
    cli::CommandLine another;
    EXPECT_EQ(another.run({"info", demo, "--fps", "fast"}, usageOut, usageErr), 2);
    EXPECT_EQ(usageOut.str(), "");
    EXPECT_CONTAINS(usageErr.str(), "--fps");
}

TEST_F(CliTest, VersionIsTheProjectVersion)
{
    const CliRun r = run("--version");
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_EQ(r.out, std::string("motioncuts-cli ") + MOTIONCUTS_VERSION + "\n");
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(cli::CommandLine::versionText(), std::string("motioncuts-cli ") + MOTIONCUTS_VERSION);
}

TEST_F(CliTest, UsageErrorsExitWithTwoAndExplainOnStderr)
{
    const std::string demo = quoted(test::demoDataDir() / "demo.amc");
    const CliRun unknown = run("segment " + demo + " -o " + quoted(m_dir / "a.csv") + " --bogus");
    EXPECT_EQ(unknown.exitCode, 2);
    EXPECT_EQ(unknown.out, "");
    EXPECT_CONTAINS(unknown.err, "--bogus");
    EXPECT_CONTAINS(unknown.err, "motioncuts-cli segment --help");
    EXPECT_FALSE(fs::exists(m_dir / "a.csv"));

    const CliRun missing = run("segment " + demo);
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_CONTAINS(missing.err, "--out is required");
    EXPECT_CONTAINS(run("evaluate " + demo).err, "--gt is required");
    EXPECT_CONTAINS(run("export " + demo + " -o " + quoted(m_dir)).err, "--range is required");

    // Values are checked where they are declared.
    for (const char* bad : {"-k 0", "--k x", "--sigma -1", "--sigma-seconds 0", "--fps 0", "--working-fps abc",
                            "--min-segment -1", "--method magic", "--features none", "--format xml"}) {
        const CliRun r = run("segment " + demo + " -o - " + bad);
        EXPECT_EQ(r.exitCode, 2) << bad;
        EXPECT_EQ(r.out, "") << bad;
        EXPECT_FALSE(r.err.empty()) << bad;
    }
    EXPECT_EQ(run("batch " + quoted(m_dir) + " -o " + quoted(m_dir / "out") + " --shard 2/2").exitCode, 2);
    const std::string catalogue = quoted(test::testDataDir().parent_path() / "benchmarks/splices/bandai.csv");
    EXPECT_EQ(run("evaluate-splices --objective ncut,bogus " + catalogue).exitCode, 2);
    EXPECT_EQ(run("evaluate-splices --window 1,x " + catalogue).exitCode, 2);
    EXPECT_EQ(run("evaluate-splices --recurrence 2 " + catalogue).exitCode, 2);
    EXPECT_EQ(run("evaluate-splices " + quoted(m_dir)).exitCode, 2); // a folder is not a catalogue
}

// ---- shell-friendly output --------------------------------------------------------------

TEST_F(CliTest, SegmentToStdoutWritesExactlyTheFile)
{
    const std::string demo = quoted(test::demoDataDir() / "demo.amc");
    const CliRun file = run("segment " + demo + " -k 6 -o " + quoted(m_dir / "cuts.csv"));
    ASSERT_EQ(file.exitCode, 0) << file.err;
    const CliRun piped = run("segment " + demo + " -k 6 -o -");
    ASSERT_EQ(piped.exitCode, 0) << piped.err;
    EXPECT_EQ(piped.out, readBytes(m_dir / "cuts.csv"));
    EXPECT_EQ(piped.out.rfind("start_frame,end_frame,label\n", 0), 0u) << piped.out;
    EXPECT_CONTAINS(piped.err, "6 segments"); // the summary moves to stderr
    EXPECT_CONTAINS(file.out, "6 segments");
    EXPECT_EQ(run("segment " + demo + " -k 6 -o - --format csv").out, piped.out);

    // JSON: the same document but for the run time.
    ASSERT_EQ(run("segment " + demo + " -k 6 -o " + quoted(m_dir / "cuts.json")).exitCode, 0);
    const CliRun json = run("segment " + demo + " -k 6 -o - --format json");
    ASSERT_EQ(json.exitCode, 0) << json.err;
    Json fromFile = Json::parse(readBytes(m_dir / "cuts.json"));
    Json fromStdout = Json::parse(json.out);
    ASSERT_TRUE(fromStdout.contains("seconds"));
    fromFile.erase("seconds");
    fromStdout.erase("seconds");
    EXPECT_EQ(fromStdout, fromFile);
    EXPECT_EQ(fromStdout["segments"].size(), 6u);
}

TEST_F(CliTest, FormatChoosesTheCutListWhenTheNameDoesNot)
{
    const std::string demo = quoted(test::demoDataDir() / "demo.amc");
    const CliRun r = run("segment " + demo + " -k 4 -o " + quoted(m_dir / "cuts.out") + " --format json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(Json::parse(readBytes(m_dir / "cuts.out"))["k"], 4);
    EXPECT_EQ(run("segment " + demo + " -o " + quoted(m_dir / "cuts.out") + " --force").exitCode, 2) << "no format";
    const CliRun contradiction = run("segment " + demo + " -o " + quoted(m_dir / "cuts.csv") + " --format json");
    EXPECT_EQ(contradiction.exitCode, 2);
    EXPECT_CONTAINS(contradiction.err, "contradicts");
}

TEST_F(CliTest, InfoJson)
{
    const CliRun r = run("info " + quoted(test::demoDataDir() / "demo.amc") + " --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const Json info = Json::parse(r.out);
    EXPECT_EQ(info["skeleton"], "MotionCutsDemo");
    EXPECT_EQ(info["frames"], 4320);
    EXPECT_EQ(info["first_frame"], 1);
    EXPECT_EQ(info["last_frame"], 4320);
    EXPECT_EQ(info["fps"], 120.0);
    EXPECT_DOUBLE_EQ(info["duration_seconds"].get<double>(), 36.0);
    EXPECT_EQ(info["asf"], (test::demoDataDir() / "demo.asf").string());
    ASSERT_TRUE(info["joints"].is_array());
    const Clip clip = loadClip((test::demoDataDir() / "demo.amc").string());
    ASSERT_EQ(info["joints"].size(), clip.skeleton.joints.size());
    EXPECT_EQ(info["joints"][0]["name"], "root");
    EXPECT_TRUE(info["joints"][0]["parent"].is_null());
    EXPECT_EQ(info["joints"][0]["channels"], (Json{"tx", "ty", "tz", "rx", "ry", "rz"}));
    EXPECT_EQ(info["dofs"], clip.skeleton.channelCount());
}

TEST_F(CliTest, JsonStaysValidWhenANameIsNotUtf8)
{
    // A file name with a byte that is not UTF-8 (Latin-1 e-acute).
    const fs::path odd = m_dir / "d\xe9mo.amc";
    fs::copy_file(test::demoDataDir() / "demo.amc", odd);
    const CliRun r = run("info " + quoted(odd) + " --asf " + quoted(test::demoDataDir() / "demo.asf") + " --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    Json info;
    ASSERT_NO_THROW(info = Json::parse(r.out)) << r.out;
    EXPECT_CONTAINS(info["clip"].get<std::string>(), "d\xef\xbf\xbdmo.amc"); // U+FFFD in its place
}

TEST_F(CliTest, EvaluateJson)
{
    const CliRun r = run("evaluate --no-auto --json --trial demo --gt " + quoted(test::demoDataDir() / "demo_groundtruth.csv") + " "
                         + quoted(test::demoDataDir() / "demo.amc"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const Json report = Json::parse(r.out);
    ASSERT_EQ(report["clips"].size(), 1u);
    const Json& clip = report["clips"][0];
    EXPECT_EQ(clip["trial"], "demo");
    EXPECT_EQ(clip["frames"], 4320);
    const GroundTruth truth = GroundTruthReader::readCutsCsv((test::demoDataDir() / "demo_groundtruth.csv").string());
    EXPECT_EQ(clip["true_cuts"].size(), truth.cuts.size());
    ASSERT_EQ(clip["tables"].size(), 1u); // no paper settings for "demo", no automatic rows
    const Json& table = clip["tables"][0];
    EXPECT_EQ(table["title"], "K = ground truth's segment count");
    EXPECT_EQ(table["k"], int(truth.segments.size()));
    std::vector<std::string> methods;
    for (const Json& row : table["rows"]) {
        methods.push_back(row["method"]);
        EXPECT_EQ(row["cuts"].size(), row["cut_count"].get<size_t>());
        EXPECT_EQ(row["k"], int(truth.segments.size()));
        for (const char* score : {"precision", "recall", "f1"}) {
            EXPECT_GE(row[score].get<double>(), 0.0);
            EXPECT_LE(row[score].get<double>(), 100.0);
        }
    }
    for (const char* method : {"spectral (paper)", "exact (default)", "pca", "ppca", "gmm"})
        EXPECT_NE(std::find(methods.begin(), methods.end(), method), methods.end()) << method;
    // The default method finds the demo's behaviours, as the text table shows.
    for (const Json& row : table["rows"]) {
        if (row["method"] == "exact (default)") {
            EXPECT_GE(row["f1"].get<double>(), 80.0);
        }
    }
}

TEST_F(CliTest, BenchJson)
{
    const CliRun r = run("bench " + quoted(test::demoDataDir() / "demo.amc") + " --repeats 1 -k 5 --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const Json report = Json::parse(r.out);
    EXPECT_EQ(report["frames"], 4320);
    EXPECT_EQ(report["k"], 5);
    EXPECT_EQ(report["repeats"], 1);
    std::vector<std::string> stages;
    for (const Json& stage : report["stages"]) {
        stages.push_back(stage["stage"]);
        EXPECT_GE(stage["ms"].get<double>(), 0.0);
    }
    for (const char* stage : {"read AMC", "features", "exact ncut (DP)", "end to end (fresh engine)", "K change (cached W)"})
        EXPECT_NE(std::find(stages.begin(), stages.end(), stage), stages.end()) << stage;
    EXPECT_GT(report["peak_resident_mb"].get<long>(), 0);
}

// ---- batch: automatic defaults, shards -------------------------------------------------

/// `count` copies of the demo clip, each in its own folder under `root`.
void copyDemos(const fs::path& root, int count)
{
    for (int i = 0; i < count; ++i) {
        const fs::path folder = root / ("take" + std::to_string(i));
        fs::create_directories(folder);
        fs::copy_file(test::demoDataDir() / "demo.amc", folder / "demo.amc");
        fs::copy_file(test::demoDataDir() / "demo.asf", folder / "demo.asf");
    }
}

TEST_F(CliTest, BvhClipsGoEverywhereAClipGoes)
{
    const fs::path bandai = test::sharedFile("bandai/dataset-2");
    MOTIONCUTS_REQUIRE_SHARED(bandai);
    // info: the frame count, the guessed unit and up axis, the moving root.
    const fs::path walk = bandai / "dataset-2_walk_normal_001.bvh";
    const CliRun info = run("info " + quoted(walk) + " --json");
    ASSERT_EQ(info.exitCode, 0) << info.err;
    const Json report = Json::parse(info.out);
    EXPECT_EQ(report["format"], "bvh");
    EXPECT_EQ(report["frames"], 273);
    EXPECT_EQ(report["fps"], 30.0);
    EXPECT_EQ(report["metres_per_unit"], 0.01);
    EXPECT_EQ(report["up_axis"], "y");
    EXPECT_EQ(report["root_joint"], "Hips");
    const CliRun overridden = run("info " + quoted(walk) + " --json --units in --up z");
    ASSERT_EQ(overridden.exitCode, 0) << overridden.err;
    EXPECT_EQ(Json::parse(overridden.out)["metres_per_unit"], 0.0254);
    EXPECT_EQ(Json::parse(overridden.out)["up_axis"], "z");

    // batch picks up .bvh and, with automatic sigma and K, segments every take (the shortest 1.2 s).
    const CliRun batch = run("batch " + quoted(bandai) + " -o " + quoted(m_dir / "batch"));
    ASSERT_EQ(batch.exitCode, 0) << batch.err;
    const std::string summary = readBytes(m_dir / "batch" / "summary.csv");
    EXPECT_EQ(std::count(summary.begin(), summary.end(), '\n'), 91) << summary; // header + 90 takes
    EXPECT_EQ(summary.find(",failed,"), std::string::npos) << summary;

    // export: a BVH segment keeps its own layout by default; ASF/AMC is refused with the reason.
    const CliRun bvh = run("export " + quoted(walk) + " --range 10:100 -o " + quoted(m_dir / "out"));
    ASSERT_EQ(bvh.exitCode, 0) << bvh.err;
    const Clip source = loadClip(walk.string(), ClipLoadOptions{});
    const Clip part = loadClip((m_dir / "out" / "dataset-2_walk_normal_001_10-100.bvh").string(), ClipLoadOptions{});
    ASSERT_EQ(part.motion.frameCount(), 91);
    for (int c = 0; c < part.motion.channelCount; ++c)
        EXPECT_EQ(part.motion.frame(0)[size_t(c)], source.motion.frame(9)[size_t(c)]);
    const CliRun amc = run("export " + quoted(walk) + " --range 10:100 --format amc -o " + quoted(m_dir / "amc"));
    EXPECT_EQ(amc.exitCode, 1);
    EXPECT_NE(amc.err.find("export it with --format bvh"), std::string::npos) << amc.err;
    EXPECT_FALSE(fs::exists(m_dir / "amc" / "dataset-2_walk_normal_001_10-100.amc"));
}

TEST_F(CliTest, BatchChoosesSigmaAndKPerClipUnlessGiven)
{
    copyDemos(m_dir / "in", 1);
    const CliRun automatic = run("batch " + quoted(m_dir / "in") + " -o " + quoted(m_dir / "auto"));
    ASSERT_EQ(automatic.exitCode, 0) << automatic.err;
    const Json chosen = Json::parse(readBytes(m_dir / "auto" / "take0" / "demo.json"));
    EXPECT_EQ(chosen["auto_sigma"], true);
    EXPECT_EQ(chosen["auto_k"], true);

    ASSERT_EQ(run("batch " + quoted(m_dir / "in") + " -o " + quoted(m_dir / "k") + " -k 5").exitCode, 0);
    const Json fixedK = Json::parse(readBytes(m_dir / "k" / "take0" / "demo.json"));
    EXPECT_EQ(fixedK["auto_sigma"], true);
    EXPECT_EQ(fixedK["auto_k"], false);
    EXPECT_EQ(fixedK["k"], 5);
    EXPECT_EQ(fixedK["segments"].size(), 5u);

    ASSERT_EQ(run("batch " + quoted(m_dir / "in") + " -o " + quoted(m_dir / "both") + " --sigma-seconds 4 -k 5").exitCode, 0);
    const Json fixedBoth = Json::parse(readBytes(m_dir / "both" / "take0" / "demo.json"));
    EXPECT_EQ(fixedBoth["auto_sigma"], false);
    EXPECT_EQ(fixedBoth["auto_k"], false);
    EXPECT_EQ(fixedBoth["sigma_frames"], 120.0);
}

TEST_F(CliTest, BatchShardSummariesConcatenateIntoOneCsv)
{
    copyDemos(m_dir / "in", 3);
    const fs::path out = m_dir / "out";
    for (const char* shard : {"0/2", "1/2"}) {
        const CliRun r = run("batch " + quoted(m_dir / "in") + " -o " + quoted(out) + " -k 6 --sigma 150 -j 1 --shard " + shard);
        ASSERT_EQ(r.exitCode, 0) << shard << ": " << r.err;
    }
    const std::string first = readBytes(out / "summary-0-of-2.csv");
    const std::string second = readBytes(out / "summary-1-of-2.csv");
    EXPECT_EQ(first.rfind("clip,status,frames,segments,seconds,detail\n", 0), 0u) << first;
    EXPECT_EQ(second.find("clip,status"), std::string::npos) << "only shard 0 writes the header:\n" << second;

    // `cat summary-*` in name order: one header, then one row per clip, all of six fields.
    std::istringstream all(first + second);
    std::string line;
    std::vector<std::string> rows;
    while (std::getline(all, line))
        rows.push_back(line);
    ASSERT_EQ(rows.size(), 4u) << first << second;
    EXPECT_EQ(rows[0], "clip,status,frames,segments,seconds,detail");
    std::set<std::string> clips;
    for (size_t i = 1; i < rows.size(); ++i) {
        EXPECT_EQ(std::count(rows[i].begin(), rows[i].end(), ','), 5) << rows[i];
        EXPECT_EQ(rows[i].find("clip,status"), std::string::npos);
        clips.insert(rows[i].substr(0, rows[i].find(',')));
        EXPECT_CONTAINS(rows[i], ",ok,4320,6,");
    }
    EXPECT_EQ(clips, (std::set<std::string>{"take0/demo.amc", "take1/demo.amc", "take2/demo.amc"}));
}

// Reading from awkward places: clear errors naming the file and what was expected, at once.
TEST_F(CliTest, AFolderAFifoOrATruncatedClipExitsWithOneAtOnce)
{
    fs::create_directories(m_dir / "takes.amc");
    const CliRun folder = run("info " + quoted(m_dir / "takes.amc"));
    EXPECT_EQ(folder.exitCode, 1);
    EXPECT_CONTAINS(folder.err, (m_dir / "takes.amc").string());
    EXPECT_CONTAINS(folder.err, "is a directory, not a file");

    ASSERT_EQ(::mkfifo((m_dir / "pipe.amc").c_str(), 0600), 0);
    const CliRun fifo = run("segment " + quoted(m_dir / "pipe.amc") + " -o " + quoted(m_dir / "cuts.csv"));
    EXPECT_EQ(fifo.exitCode, 1);
    EXPECT_CONTAINS(fifo.err, (m_dir / "pipe.amc").string());
    EXPECT_CONTAINS(fifo.err, "named pipe (FIFO)");
    EXPECT_FALSE(fs::exists(m_dir / "cuts.csv"));

    const std::string demo = readBytes(test::demoDataDir() / "demo.amc");
    fs::copy_file(test::demoDataDir() / "demo.asf", m_dir / "86.asf");
    std::ofstream(m_dir / "86_01.amc", std::ios::binary) << demo.substr(0, demo.find("lfemur", demo.size() / 2) + 7);
    const CliRun truncated = run("info " + quoted(m_dir / "86_01.amc"));
    EXPECT_EQ(truncated.exitCode, 1);
    EXPECT_CONTAINS(truncated.err, (m_dir / "86_01.amc").string() + ":");
    EXPECT_CONTAINS(truncated.err, "expected 3");
}

TEST_F(CliTest, PathsWithSpacesAndNonAsciiCharactersWorkEverywhere)
{
    const fs::path folder = m_dir / "Prises de vue été" / "東京 take";
    fs::create_directories(folder);
    fs::copy_file(test::demoDataDir() / "demo.asf", folder / "sujet ü.asf");
    fs::copy_file(test::demoDataDir() / "demo.amc", folder / "sujet ü_01.amc");
    const fs::path clip = folder / "sujet ü_01.amc";
    EXPECT_EQ(run("info " + quoted(clip)).exitCode, 0);
    const fs::path out = m_dir / "sortie ñ";
    const CliRun exported = run("export " + quoted(clip) + " --range 1:240 --out " + quoted(out));
    ASSERT_EQ(exported.exitCode, 0) << exported.err;
    EXPECT_EQ(loadClip((out / "sujet ü_01_1-240.amc").string()).motion.frameCount(), 240);
    EXPECT_TRUE(fs::exists(out / "sujet ü.asf"));
    const CliRun cuts = run("segment " + quoted(clip) + " --k 4 -o " + quoted(out / "coupes ü.json"));
    ASSERT_EQ(cuts.exitCode, 0) << cuts.err;
    EXPECT_TRUE(fs::exists(out / "coupes ü.json"));
}

} // namespace
} // namespace motioncuts
