// SPDX-License-Identifier: MIT
#include "core/io/demo_clip.h"

#include "core/io/amc_reader.h"
#include "core/io/amc_writer.h"
#include "core/io/asf_reader.h"
#include "core/io/asf_writer.h"
#include "core/io/cuts_writer.h"
#include "core/skeleton/forward_kinematics.h"
#include "tests/support/read_bytes.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <unistd.h>

namespace motioncuts {
namespace {

namespace fs = std::filesystem;

using test::readBytes;

class DemoClipTest : public ::testing::Test {
protected:
    static void SetUpTestSuite()
    {
        s_clip = new Clip(makeDemoClip());
        s_joints = new JointTrajectories(ForwardKinematics(s_clip->skeleton).computeAll(s_clip->motion));
    }
    static void TearDownTestSuite()
    {
        delete s_clip;
        delete s_joints;
    }
    static int bone(const char* name) { return s_clip->skeleton.findJoint(name); }

    /// Per-segment statistics of the generated motion, from its joint positions (metres).
    struct Stats {
        double speed = 0;          ///< mean horizontal root speed, m/s
        double minRootHeight = 1e9;
        double maxRootHeight = -1e9;
        double maxFootHeight = -1e9; ///< above the lowest foot of frame 1
        double maxHandReach = 0;   ///< horizontal distance hand - root
    };
    static Stats stats(const CutSegment& segment)
    {
        Stats s;
        const double floor = std::min(s_joints->at(0, bone("lfoot")).y, s_joints->at(0, bone("rfoot")).y);
        const int first = segment.firstFrame - 1;
        const int last = segment.lastFrame - 1;
        const glm::dvec3 travel = s_joints->at(last, 0) - s_joints->at(first, 0);
        s.speed = std::hypot(travel.x, travel.z) / ((last - first) / s_clip->motion.fps);
        for (int f = first; f <= last; ++f) {
            const glm::dvec3 root = s_joints->at(f, 0);
            s.minRootHeight = std::min(s.minRootHeight, root.y);
            s.maxRootHeight = std::max(s.maxRootHeight, root.y);
            for (const char* foot : {"lfoot", "rfoot"})
                s.maxFootHeight = std::max(s.maxFootHeight, s_joints->at(f, bone(foot)).y - floor);
            for (const char* hand : {"lhand", "rhand"}) {
                const glm::dvec3 d = s_joints->at(f, bone(hand)) - root;
                s.maxHandReach = std::max(s.maxHandReach, std::hypot(d.x, d.z));
            }
        }
        return s;
    }

    static Clip* s_clip;
    static JointTrajectories* s_joints;
};
Clip* DemoClipTest::s_clip = nullptr;
JointTrajectories* DemoClipTest::s_joints = nullptr;

TEST_F(DemoClipTest, HasTheAdvertisedShape)
{
    const Clip& clip = *s_clip;
    EXPECT_EQ(clip.skeleton.joints.size(), 24u);
    EXPECT_EQ(clip.skeleton.acclaim->lengthScale, 0.45);
    EXPECT_TRUE(clip.skeleton.acclaim->anglesInDegrees);
    EXPECT_EQ(clip.motion.fps, 120.0);
    EXPECT_EQ(clip.motion.channelCount, clip.skeleton.channelCount());
    EXPECT_EQ(clip.motion.frameCount(), 36 * 120);
    EXPECT_TRUE(makeDemoClip().motion.values == clip.motion.values) << "generation must be deterministic";
}

TEST_F(DemoClipTest, GroundTruthTilesTheClip)
{
    const std::vector<CutSegment> truth = demoGroundTruth();
    ASSERT_EQ(truth.size(), 6u);
    EXPECT_EQ(truth.front().firstFrame, 1);
    EXPECT_EQ(truth.back().lastFrame, s_clip->motion.frameCount());
    for (size_t i = 1; i < truth.size(); ++i)
        EXPECT_EQ(truth[i].firstFrame, truth[i - 1].lastFrame + 1);
    for (const CutSegment& s : truth) {
        const double seconds = (s.lastFrame - s.firstFrame + 1) / 120.0;
        EXPECT_GE(seconds, 5.0) << s.label;
        EXPECT_LE(seconds, 10.0) << s.label;
    }
}

TEST_F(DemoClipTest, BehavioursDifferInTheWayTheirNamesSay)
{
    std::map<std::string, Stats> byLabel;
    const std::vector<CutSegment> truth = demoGroundTruth();
    for (const CutSegment& s : truth)
        if (!byLabel.count(s.label))
            byLabel[s.label] = stats(s);
    const Stats& walk = byLabel.at("walk");
    const Stats& jump = byLabel.at("jump");
    const Stats& punch = byLabel.at("punch");
    const Stats& kick = byLabel.at("leg_kick");
    const Stats& squat = byLabel.at("squat");
    EXPECT_GT(walk.speed, 0.8);
    for (const Stats* still : {&jump, &punch, &kick, &squat})
        EXPECT_LT(still->speed, 0.2);
    EXPECT_GT(jump.maxRootHeight, walk.maxRootHeight + 0.2);    // airborne
    EXPECT_LT(squat.minRootHeight, walk.minRootHeight - 0.25);  // deep knee bends
    EXPECT_GT(kick.maxFootHeight, walk.maxFootHeight + 0.3);    // a foot goes up high
    EXPECT_GT(punch.maxHandReach, walk.maxHandReach + 0.2);     // arms extend forward
}

TEST_F(DemoClipTest, StaysUprightInEveryFrame)
{
    for (int f = 0; f < s_joints->frameCount; ++f) {
        const double root = s_joints->at(f, 0).y;
        const double lowFoot = std::min(s_joints->at(f, bone("lfoot")).y, s_joints->at(f, bone("rfoot")).y);
        ASSERT_GT(s_joints->at(f, bone("head")).y, root + 0.3) << "frame " << f + 1;
        ASSERT_GT(root, lowFoot + 0.4) << "frame " << f + 1;
    }
}

TEST_F(DemoClipTest, FilesReadBackToTheSameClip)
{
    const fs::path dir = fs::temp_directory_path() / ("motioncuts-demo-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    AsfWriter::write(dir / "demo.asf", s_clip->skeleton);
    AmcWriter::write(dir / "demo.amc", *s_clip, 0, s_clip->motion.frameCount() - 1);
    const Skeleton skeleton = AsfReader::readFile((dir / "demo.asf").string());
    const Motion motion = AmcReader::readFile((dir / "demo.amc").string(), skeleton);
    EXPECT_EQ(skeleton.channelCount(), s_clip->skeleton.channelCount());
    EXPECT_TRUE(motion.values == s_clip->motion.values) << "values are pre-rounded, so the file holds them exactly";
    EXPECT_EQ(motion.headerLines, s_clip->motion.headerLines);
    EXPECT_LT(fs::file_size(dir / "demo.amc"), 2u * 1024 * 1024);
    fs::remove_all(dir);
}

// data/ ships the output of `motioncuts-cli make-demo`; regenerating must give the same bytes.
TEST_F(DemoClipTest, CommittedDataIsTheGeneratorsOutput)
{
    const fs::path data = test::demoDataDir();
    ASSERT_TRUE(fs::exists(data / "demo.amc")) << "missing " << (data / "demo.amc");
    EXPECT_TRUE(readBytes(data / "demo.asf") == AsfWriter::format(s_clip->skeleton)) << "data/demo.asf is stale";
    EXPECT_TRUE(readBytes(data / "demo.amc") == AmcWriter::format(*s_clip, 0, s_clip->motion.frameCount() - 1))
        << "data/demo.amc is stale: run motioncuts-cli make-demo --out data --force";
    const fs::path csv = fs::temp_directory_path() / ("motioncuts-demo-gt-" + std::to_string(::getpid()) + ".csv");
    writeCutsCsv(csv, demoGroundTruth(), {true});
    EXPECT_EQ(readBytes(data / "demo_groundtruth.csv"), readBytes(csv));
    fs::remove(csv);
}

} // namespace
} // namespace motioncuts
