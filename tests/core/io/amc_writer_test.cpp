// SPDX-License-Identifier: MIT
#include "core/io/amc_writer.h"

#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/io/asf_writer.h"
#include "core/io/clip_loader.h"
#include "core/skeleton/forward_kinematics.h"
#include "tests/support/read_bytes.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

namespace motioncuts {
namespace {

namespace fs = std::filesystem;

using test::readBytes;

class AmcWriterTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        m_dir = fs::temp_directory_path()
                / ("motioncuts-amcw-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }

    /// Loads a shared CMU clip, or skips; the macro's parameter must be named `path`.
    bool load(const char* relative)
    {
        const fs::path path = test::sharedFile(relative);
        [&] { MOTIONCUTS_REQUIRE_SHARED(path); }();
        if (::testing::Test::IsSkipped() || ::testing::Test::HasFatalFailure())
            return false;
        m_clip = loadClip(path.string());
        return true;
    }

    fs::path m_dir;
    Clip m_clip;
};

TEST_F(AmcWriterTest, RoundTripIsExactForEveryFrame)
{
    if (!load("cmu/86/86_01.amc"))
        return;
    const Motion& source = m_clip.motion;
    AmcWriter::write(m_dir / "all.amc", m_clip, 0, source.frameCount() - 1);
    const Motion back = AmcReader::readFile((m_dir / "all.amc").string(), m_clip.skeleton);
    EXPECT_EQ(back.firstFrame, 1);
    EXPECT_EQ(back.anglesInDegrees, source.anglesInDegrees);
    EXPECT_EQ(back.headerLines, source.headerLines);
    ASSERT_EQ(back.channelCount, source.channelCount);
    ASSERT_EQ(back.frameCount(), 4579);
    EXPECT_TRUE(back.values == source.values) << "every value must read back bit-exactly";

    const std::string text = readBytes(m_dir / "all.amc");
    EXPECT_EQ(text.rfind("#!OML:ASF", 0), 0u) << "source header comment kept";
    EXPECT_NE(text.find("\n:FULLY-SPECIFIED\n:DEGREES\n1\nroot "), std::string::npos);
}

TEST_F(AmcWriterTest, ConsecutiveRangesConcatenateToTheSource)
{
    if (!load("cmu/86/86_01.amc"))
        return;
    const int frames = m_clip.motion.frameCount();
    const std::vector<std::pair<int, int>> ranges = {{0, 0}, {1, 999}, {1000, 3333}, {3334, frames - 1}};
    std::vector<double> joined;
    for (const auto& [first, last] : ranges) {
        const fs::path part = m_dir / ("part" + std::to_string(first) + ".amc");
        AmcWriter::write(part, m_clip, first, last);
        const Motion piece = AmcReader::readFile(part.string(), m_clip.skeleton);
        EXPECT_EQ(piece.firstFrame, 1) << "exported frames are renumbered from 1";
        EXPECT_EQ(piece.frameCount(), last - first + 1);
        joined.insert(joined.end(), piece.values.begin(), piece.values.end());
    }
    EXPECT_TRUE(joined == m_clip.motion.values);
}

TEST_F(AmcWriterTest, ClipNumberedFrom700IsRenumbered)
{
    if (!load("cmu/other/124/124_03.amc"))
        return;
    ASSERT_EQ(m_clip.motion.firstFrame, 700);
    AmcWriter::write(m_dir / "late.amc", m_clip, 10, 19);
    const Motion back = AmcReader::readFile((m_dir / "late.amc").string(), m_clip.skeleton);
    EXPECT_EQ(back.firstFrame, 1);
    ASSERT_EQ(back.frameCount(), 10);
    for (int row = 0; row < 10; ++row)
        for (int c = 0; c < back.channelCount; ++c)
            ASSERT_EQ(back.frame(row)[size_t(c)], m_clip.motion.frame(row + 10)[size_t(c)]);
}

TEST_F(AmcWriterTest, RejectsBadRangesAndExistingFiles)
{
    if (!load("cmu/86/86_01.amc"))
        return;
    EXPECT_THROW(AmcWriter::write(m_dir / "x.amc", m_clip, -1, 5), std::invalid_argument);
    EXPECT_THROW(AmcWriter::write(m_dir / "x.amc", m_clip, 6, 5), std::invalid_argument);
    EXPECT_THROW(AmcWriter::write(m_dir / "x.amc", m_clip, 0, 4579), std::invalid_argument);
    EXPECT_FALSE(fs::exists(m_dir / "x.amc"));
    AmcWriter::write(m_dir / "x.amc", m_clip, 0, 1);
    EXPECT_THROW(AmcWriter::write(m_dir / "x.amc", m_clip, 0, 2), std::runtime_error);
    AmcWriter::write(m_dir / "x.amc", m_clip, 0, 2, WriteOptions{true});
    EXPECT_EQ(AmcReader::readFile((m_dir / "x.amc").string(), m_clip.skeleton).frameCount(), 3);
}

TEST_F(AmcWriterTest, CopyAsfIsAByteCopy)
{
    if (!load("cmu/86/86_01.amc"))
        return;
    AmcWriter::copyAsf(m_dir / "86.asf", m_clip);
    EXPECT_EQ(readBytes(m_dir / "86.asf"), readBytes(m_clip.skeletonPath));
}

TEST_F(AmcWriterTest, WrittenAsfReadsBackToTheSameSkeleton)
{
    if (!load("cmu/86/86_01.amc"))
        return;
    Clip withoutSource = m_clip;
    withoutSource.skeletonPath.clear(); // forces AsfWriter
    AmcWriter::copyAsf(m_dir / "written.asf", withoutSource);
    const Skeleton back = AsfReader::readFile((m_dir / "written.asf").string());
    const Skeleton& s = m_clip.skeleton;
    EXPECT_EQ(back.name, s.name);
    EXPECT_EQ(back.acclaim->lengthScale, s.acclaim->lengthScale);
    EXPECT_EQ(back.acclaim->anglesInDegrees, s.acclaim->anglesInDegrees);
    EXPECT_EQ(back.acclaim->rootAxisOrder, s.acclaim->rootAxisOrder);
    ASSERT_EQ(back.joints.size(), s.joints.size());
    for (size_t b = 0; b < s.joints.size(); ++b) {
        SCOPED_TRACE(s.joints[b].name);
        EXPECT_EQ(back.joints[b].name, s.joints[b].name);
        EXPECT_EQ(back.joints[b].parent, s.joints[b].parent);
        EXPECT_EQ(back.joints[b].acclaim->direction, s.joints[b].acclaim->direction);
        EXPECT_EQ(back.joints[b].acclaim->length, s.joints[b].acclaim->length);
        EXPECT_EQ(back.joints[b].acclaim->axis, s.joints[b].acclaim->axis);
        EXPECT_EQ(back.joints[b].acclaim->axisOrder, s.joints[b].acclaim->axisOrder);
        EXPECT_EQ(back.joints[b].channels, s.joints[b].channels);
        EXPECT_EQ(back.joints[b].acclaim->limits, s.joints[b].acclaim->limits);
    }
    // And the motion still reads against it.
    AmcWriter::write(m_dir / "written.amc", m_clip, 0, 9);
    EXPECT_EQ(AmcReader::readFile((m_dir / "written.amc").string(), back).values,
              std::vector<double>(m_clip.motion.values.begin(),
                                  m_clip.motion.values.begin() + 10 * m_clip.motion.channelCount));
}

} // namespace
} // namespace motioncuts
