// SPDX-License-Identifier: MIT
#include "core/io/bvh_writer.h"

#include "core/io/amc_writer.h"
#include "core/io/asf_writer.h"
#include "core/io/bvh_reader.h"
#include "core/io/clip_loader.h"
#include "core/skeleton/resampled_motion.h"
#include "core/skeleton/forward_kinematics.h"
#include "tests/support/shared_data.h"

#include <Eigen/Geometry>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include <unistd.h>

namespace motioncuts {
namespace {

namespace fs = std::filesystem;

/// A deliberately small BVH reader and FK, written from the BVH description (channels in
/// listed order, outermost first; world = parent world * Translate(OFFSET) * channels).
struct BvhFile {
    struct Joint {
        std::string name;
        int parent = -1;
        Eigen::Vector3d offset = Eigen::Vector3d::Zero();
        std::vector<std::string> channels;
        bool endSite = false;
    };
    std::vector<Joint> joints;
    int frames = 0;
    double frameTime = 0;
    std::vector<std::vector<double>> motion;

    static BvhFile parse(const std::string& text)
    {
        BvhFile bvh;
        std::istringstream in(text);
        std::string token;
        std::vector<int> stack;
        int pending = -1;
        in >> token;
        EXPECT_EQ(token, "HIERARCHY");
        while (in >> token && token != "MOTION") {
            if (token == "ROOT" || token == "JOINT" || token == "End") {
                Joint j;
                in >> j.name; // "Site" for End Site
                j.endSite = token == "End";
                j.parent = stack.empty() ? -1 : stack.back();
                bvh.joints.push_back(j);
                pending = int(bvh.joints.size()) - 1;
            } else if (token == "{") {
                stack.push_back(pending);
            } else if (token == "}") {
                stack.pop_back();
            } else if (token == "OFFSET") {
                Eigen::Vector3d& o = bvh.joints[size_t(stack.back())].offset;
                in >> o.x() >> o.y() >> o.z();
            } else if (token == "CHANNELS") {
                int n = 0;
                in >> n;
                for (int i = 0; i < n; ++i) {
                    in >> token;
                    bvh.joints[size_t(stack.back())].channels.push_back(token);
                }
            } else {
                ADD_FAILURE() << "unexpected token " << token;
                return bvh;
            }
        }
        in >> token >> bvh.frames; // Frames:
        in >> token >> token >> bvh.frameTime; // Frame Time:
        size_t channelCount = 0;
        for (const Joint& j : bvh.joints)
            channelCount += j.channels.size();
        for (int f = 0; f < bvh.frames; ++f) {
            std::vector<double> row(channelCount);
            for (double& v : row)
                in >> v;
            bvh.motion.push_back(row);
        }
        return bvh;
    }

    /// World position of every joint (End Sites included) for one frame.
    std::vector<Eigen::Vector3d> positions(int frame) const
    {
        std::vector<Eigen::Affine3d> world(joints.size());
        std::vector<Eigen::Vector3d> result(joints.size());
        size_t next = 0;
        for (size_t i = 0; i < joints.size(); ++i) {
            Eigen::Affine3d local = Eigen::Affine3d::Identity();
            local.translate(joints[i].offset);
            for (const std::string& c : joints[i].channels) {
                const double v = motion[size_t(frame)][next++];
                const double a = v * std::numbers::pi / 180.0;
                if (c == "Xposition") local.translate(Eigen::Vector3d(v, 0, 0));
                else if (c == "Yposition") local.translate(Eigen::Vector3d(0, v, 0));
                else if (c == "Zposition") local.translate(Eigen::Vector3d(0, 0, v));
                else if (c == "Xrotation") local.rotate(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()));
                else if (c == "Yrotation") local.rotate(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()));
                else if (c == "Zrotation") local.rotate(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()));
            }
            world[i] = joints[i].parent < 0 ? local : world[size_t(joints[i].parent)] * local;
            result[i] = world[i].translation();
        }
        return result;
    }
};

class BvhWriterTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        const fs::path path = test::sharedFile("cmu/86/86_01.amc");
        MOTIONCUTS_REQUIRE_SHARED(path);
        m_clip = loadClip(path.string());
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        m_dir = fs::temp_directory_path()
                / ("motioncuts-bvh-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
    }
    void TearDown() override
    {
        if (!m_dir.empty())
            fs::remove_all(m_dir);
    }

    /// Largest distance between the BVH joints and the Acclaim FK positions over `rows`.
    double worstError(const BvhFile& bvh, int firstRow, double metresPerBvhUnit) const
    {
        const ForwardKinematics fk(m_clip.skeleton);
        std::vector<glm::dvec3> acclaim(m_clip.skeleton.joints.size());
        double worst = 0;
        for (int f = 0; f < bvh.frames; ++f) {
            fk.computeFrame(m_clip.motion.frame(firstRow + f), true, acclaim);
            const std::vector<Eigen::Vector3d> p = bvh.positions(f);
            for (size_t i = 0; i < bvh.joints.size(); ++i) {
                const BvhFile::Joint& j = bvh.joints[i];
                // A joint sits at its bone's start (the parent bone's end); an End Site at the
                // end of the bone that owns it.
                const std::string& owner = j.endSite ? bvh.joints[size_t(j.parent)].name : j.name;
                const int bone = m_clip.skeleton.findJoint(owner);
                EXPECT_GE(bone, 0) << owner;
                const int at = j.endSite || bone == 0 ? bone : m_clip.skeleton.joints[size_t(bone)].parent;
                const glm::dvec3 e = acclaim[size_t(at)];
                worst = std::max(worst, (p[i] * metresPerBvhUnit - Eigen::Vector3d(e.x, e.y, e.z)).norm());
            }
        }
        return worst;
    }

    Clip m_clip;
    fs::path m_dir;
};

TEST_F(BvhWriterTest, PlaybackMatchesAcclaimForwardKinematics)
{
    const int first = 1000;
    const int last = 1240; // two seconds of walking and turning
    BvhWriter::write(m_dir / "clip.bvh", m_clip, first, last);
    std::ifstream in(m_dir / "clip.bvh");
    std::ostringstream text;
    text << in.rdbuf();
    const BvhFile bvh = BvhFile::parse(text.str());
    ASSERT_EQ(bvh.frames, last - first + 1);
    EXPECT_DOUBLE_EQ(bvh.frameTime, 1.0 / 120.0);
    // One joint per bone plus one End Site per leaf bone.
    size_t leaves = 0;
    for (const BvhFile::Joint& j : bvh.joints)
        leaves += j.endSite;
    EXPECT_EQ(bvh.joints.size() - leaves, m_clip.skeleton.joints.size());
    EXPECT_LT(worstError(bvh, first, 1.0), 1e-6);
}

TEST_F(BvhWriterTest, WholeClipInCentimetres)
{
    const std::string text =
        BvhWriter::format(m_clip, 0, m_clip.motion.frameCount() - 1, {false, BvhLengthUnit::Centimetres});
    const BvhFile bvh = BvhFile::parse(text);
    ASSERT_EQ(bvh.frames, 4579);
    EXPECT_LT(worstError(bvh, 0, 0.01), 1e-6);
}

TEST_F(BvhWriterTest, RejectsBadRangesAndExistingFiles)
{
    EXPECT_THROW(BvhWriter::format(m_clip, 5, 4), std::invalid_argument);
    EXPECT_THROW(BvhWriter::format(m_clip, 0, 4579), std::invalid_argument);
    BvhWriter::write(m_dir / "a.bvh", m_clip, 0, 0);
    EXPECT_THROW(BvhWriter::write(m_dir / "a.bvh", m_clip, 0, 0), std::runtime_error);
    BvhWriter::write(m_dir / "a.bvh", m_clip, 0, 1, {true});
}

/// A BVH clip written back keeps its own layout: what reads back is what was read.
void expectSameClip(const Clip& a, const Clip& b, double unitScale)
{
    ASSERT_EQ(a.skeleton.joints.size(), b.skeleton.joints.size());
    for (size_t j = 0; j < a.skeleton.joints.size(); ++j) {
        const Joint& x = a.skeleton.joints[j];
        const Joint& y = b.skeleton.joints[j];
        SCOPED_TRACE(x.name);
        EXPECT_EQ(y.name, x.name);
        EXPECT_EQ(y.parent, x.parent);
        EXPECT_EQ(y.channels, x.channels);
        EXPECT_EQ(y.firstListedRotationFirst, x.firstListedRotationFirst);
        for (int k = 0; k < 3; ++k)
            EXPECT_DOUBLE_EQ(y.offset[k], x.offset[k] * unitScale);
        ASSERT_EQ(y.endSite.has_value(), x.endSite.has_value());
        if (x.endSite) {
            for (int k = 0; k < 3; ++k)
                EXPECT_DOUBLE_EQ((*y.endSite)[k], (*x.endSite)[k] * unitScale);
        }
    }
    EXPECT_EQ(b.skeleton.rootJoint, a.skeleton.rootJoint);
    EXPECT_EQ(b.motion.fps, a.motion.fps);
    ASSERT_EQ(b.motion.values.size(), a.motion.values.size());
    const std::vector<int> offsets = a.skeleton.channelOffsets();
    for (int row = 0; row < a.motion.frameCount(); ++row)
        for (size_t j = 0; j < a.skeleton.joints.size(); ++j)
            for (size_t c = 0; c < a.skeleton.joints[j].channels.size(); ++c) {
                const size_t at = size_t(row) * size_t(a.motion.channelCount) + size_t(offsets[j]) + c;
                const double scale = isTranslation(a.skeleton.joints[j].channels[c]) ? unitScale : 1.0;
                ASSERT_DOUBLE_EQ(b.motion.values[at], a.motion.values[at] * scale) << "row " << row << " channel " << c;
            }
}

TEST(BvhWriterOfBvhClips, KeepsHierarchyNamesChannelsOrdersAndValues)
{
    for (const char* name : {"mixamo_crlf.bvh", "rotation_orders.bvh", "root_without_positions.bvh", "figure_in.bvh"}) {
        SCOPED_TRACE(name);
        const Clip clip = loadClip((test::testDataDir() / "bvh" / name).string(), ClipLoadOptions{});
        const Clip back = BvhReader::parse(BvhWriter::format(clip, 0, clip.motion.frameCount() - 1), name);
        expectSameClip(clip, back, 1.0);
        EXPECT_EQ(back.skeleton.metresPerUnit, clip.skeleton.metresPerUnit);
        EXPECT_EQ(back.skeleton.up, clip.skeleton.up);
    }
}

TEST(BvhWriterOfBvhClips, ConvertsUnitsAndKeepsThePose)
{
    const Clip clip = loadClip((test::testDataDir() / "bvh" / "figure_cm.bvh").string(), ClipLoadOptions{});
    ASSERT_DOUBLE_EQ(clip.skeleton.metresPerUnit, 0.01);
    const Clip metres =
        BvhReader::parse(BvhWriter::format(clip, 0, clip.motion.frameCount() - 1, {false, BvhLengthUnit::Metres}), "m.bvh");
    expectSameClip(clip, metres, 0.01);
    EXPECT_DOUBLE_EQ(metres.skeleton.metresPerUnit, 1.0); // guessed back from the body's height
    const JointTrajectories a = ForwardKinematics(clip.skeleton).computeAll(clip.motion);
    const JointTrajectories b = ForwardKinematics(metres.skeleton).computeAll(metres.motion);
    ASSERT_EQ(a.positions.size(), b.positions.size());
    for (size_t i = 0; i < a.positions.size(); ++i)
        EXPECT_LT(glm::length(a.positions[i] - b.positions[i]), 1e-12);
}

TEST(BvhWriterOfBvhClips, EveryBandaiTakeRoundTrips)
{
    const fs::path folder = test::sharedFile("bandai/dataset-2");
    MOTIONCUTS_REQUIRE_SHARED(folder);
    int files = 0;
    for (const auto& entry : fs::directory_iterator(folder)) {
        if (entry.path().extension() != ".bvh")
            continue;
        SCOPED_TRACE(entry.path().filename().string());
        const Clip clip = loadClip(entry.path().string(), ClipLoadOptions{});
        const Clip back = BvhReader::parse(BvhWriter::format(clip, 0, clip.motion.frameCount() - 1), "back.bvh");
        expectSameClip(clip, back, 1.0);
        ++files;
    }
    EXPECT_EQ(files, 90);
}

TEST(BvhWriterOfBvhClips, ResamplingKeepsEveryNthFrame)
{
    const Clip clip = loadClip((test::testDataDir() / "bvh" / "mixamo_crlf.bvh").string(), ClipLoadOptions{});
    ASSERT_EQ(clip.motion.fps, 120.0);
    ASSERT_GE(clip.motion.frameCount(), 3);
    const Motion slower = resampledMotion(clip.motion, 0, clip.motion.frameCount() - 1, 60.0);
    EXPECT_EQ(slower.fps, 60.0);
    ASSERT_EQ(slower.frameCount(), (clip.motion.frameCount() + 1) / 2);
    for (int row = 0; row < slower.frameCount(); ++row)
        for (int c = 0; c < slower.channelCount; ++c)
            EXPECT_EQ(slower.frame(row)[size_t(c)], clip.motion.frame(2 * row)[size_t(c)]);
    EXPECT_THROW(resampledMotion(clip.motion, 0, 1, 240.0), std::invalid_argument); // no upsampling
    EXPECT_THROW(resampledMotion(clip.motion, 1, 0, 60.0), std::invalid_argument);
}

TEST(BvhWriterOfBvhClips, AcclaimExportOfABvhClipIsRefusedWithTheReason)
{
    Clip clip = loadClip((test::testDataDir() / "bvh" / "figure_cm.bvh").string(), ClipLoadOptions{});
    try {
        AmcWriter::format(clip, 0, 0);
        FAIL() << "an AMC of a BVH clip was written";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("came from a BVH file"), std::string::npos) << e.what();
    }
    EXPECT_THROW(AsfWriter::format(clip.skeleton), std::invalid_argument);
}

} // namespace
} // namespace motioncuts
