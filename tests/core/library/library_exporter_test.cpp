// SPDX-License-Identifier: MIT
#include "core/library/library_exporter.h"

#include "core/io/bvh_writer.h"
#include "core/io/clip_loader.h"
#include "core/io/demo_clip.h"
#include "core/io/scoped_file_system.h"
#include "core/skeleton/forward_kinematics.h"
#include "tests/core/io/io_test_util.h"
#include "tests/support/faulty_file_system.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>

namespace motioncuts {
namespace {

namespace fs = std::filesystem;
using test::FaultyFileSystem;

LibraryClipState recordOf(const fs::path& folder, const std::string& relative, std::vector<int> cuts)
{
    const Clip clip = loadClip((folder / relative).string(), ClipLoadOptions{});
    LibraryClipState record;
    record.relativePath = relative;
    record.frames = clip.motion.frameCount();
    record.firstFrame = clip.motion.firstFrame;
    record.fps = clip.motion.fps;
    record.skeletonName = clip.skeleton.name;
    record.status = LibraryClipStatus::Segmented;
    record.cuts = std::move(cuts);
    for (int s = 0; s < record.segmentCount(); ++s)
        record.labels.push_back(s % 3);
    return record;
}

// The demo clip as AMC (with its ASF) and, in a subfolder, a 10 s BVH of it.
class LibraryExporterTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        const fs::path library = m_dir.path() / "library";
        fs::create_directories(library / "bvh");
        fs::copy_file(test::demoDataDir() / "demo.amc", library / "demo.amc");
        fs::copy_file(test::demoDataDir() / "demo.asf", library / "demo.asf");
        const Clip demo = loadClip((library / "demo.amc").string());
        BvhWriter::write(library / "bvh/take.bvh", demo, 0, 1199);
        m_state.folder = library.string();
        std::vector<int> demoCuts;
        for (const CutSegment& s : demoGroundTruth())
            if (s.firstFrame > 1)
                demoCuts.push_back(s.firstFrame);
        m_state.clips = {recordOf(library, "bvh/take.bvh", {400, 800}), recordOf(library, "demo.amc", demoCuts)};
        m_state.behaviours = {{0, "walk"}, {1, "jump, high"}, {2, "kick"}};
        m_out = m_dir.path() / "out";
    }

    size_t segmentCount() const { return size_t(m_state.clips[0].segmentCount() + m_state.clips[1].segmentCount()); }
    size_t filesIn(const fs::path& folder) const
    {
        return fs::exists(folder) ? size_t(std::distance(fs::directory_iterator(folder), fs::directory_iterator())) : 0;
    }

    test::TempDir m_dir;
    LibraryState m_state;
    fs::path m_out;
};

TEST_F(LibraryExporterTest, WritesEverySegmentInItsClipsFormatWithAManifest)
{
    LibraryExportOptions options;
    options.outFolder = m_out;
    const std::vector<LibraryExportEntry> entries = LibraryExporter::exportLibrary(m_state, options);
    ASSERT_EQ(entries.size(), segmentCount());
    EXPECT_EQ(entries[0].clip, "bvh/take.bvh");
    EXPECT_EQ(entries[0].files, (std::vector<fs::path>{"take_01_walk.bvh"}));
    EXPECT_EQ(entries[3].clip, "demo.amc");
    EXPECT_EQ(entries[4].files, (std::vector<fs::path>{"demo_02_jump__high.amc", "demo.asf"}));
    for (const LibraryExportEntry& e : entries) {
        const Clip back = loadClip((m_out / e.files[0]).string(), ClipLoadOptions{});
        EXPECT_EQ(back.motion.frameCount(), e.endFrame - e.startFrame + 1) << e.files[0];
        EXPECT_EQ(e.frames, back.motion.frameCount());
        EXPECT_EQ(e.firstWrittenFrame, e.startFrame);
        EXPECT_EQ(e.fps, 120.0);
    }
    // The AMC segments are the source's rows exactly.
    const Clip source = loadClip(m_state.folder + "/demo.amc");
    const Clip second = loadClip((m_out / entries[4].files[0]).string());
    const int row = entries[4].startFrame - source.motion.firstFrame;
    for (int c = 0; c < source.motion.channelCount; ++c)
        ASSERT_EQ(second.motion.frame(0)[size_t(c)], source.motion.frame(row)[size_t(c)]);

    // 3 BVH + 6 AMC + one shared ASF + the two manifests.
    EXPECT_EQ(filesIn(m_out), entries.size() + 1 + 2);
    const std::string csv = test::readAll(m_out / "manifest.csv");
    EXPECT_EQ(csv.substr(0, csv.find('\n')),
              "clip,segment,start,end,first_written,last_written,label,label_name,files,fps,frames");
    EXPECT_NE(csv.find("demo.amc,2,"), std::string::npos);
    EXPECT_NE(csv.find(",1,\"jump, high\",demo_02_jump__high.amc;demo.asf,120,"), std::string::npos) << csv;
    const nlohmann::json json = nlohmann::json::parse(test::readAll(m_out / "manifest.json"));
    ASSERT_EQ(json["segments"].size(), entries.size());
    EXPECT_EQ(json["segments"][4]["label_name"], "jump, high");
    EXPECT_EQ(json["segments"][4]["files"][1], "demo.asf");
    EXPECT_EQ(json["segments"][4]["start"], entries[4].startFrame);
}

TEST_F(LibraryExporterTest, HandlesAreClampedToTheClip)
{
    LibraryExportOptions options;
    options.outFolder = m_out;
    options.handleFrames = 60;
    options.format = LibraryExportOptions::Format::Bvh;
    const auto entries = LibraryExporter::exportLibrary(m_state, options);
    const LibraryExportEntry& first = entries[0];
    EXPECT_EQ(first.firstWrittenFrame, 1); // clamped
    EXPECT_EQ(first.lastWrittenFrame, 399 + 60);
    const LibraryExportEntry& middle = entries[1];
    EXPECT_EQ(middle.firstWrittenFrame, 400 - 60);
    EXPECT_EQ(middle.lastWrittenFrame, 799 + 60);
    const LibraryExportEntry& last = entries[2];
    EXPECT_EQ(last.lastWrittenFrame, 1200); // clamped
    for (const auto& e : entries)
        EXPECT_EQ(loadClip((m_out / e.files[0]).string(), ClipLoadOptions{}).motion.frameCount(),
                  e.lastWrittenFrame - e.firstWrittenFrame + 1)
            << e.files[0];
}

TEST_F(LibraryExporterTest, RecentresAtTheSegmentsFirstFrameAndResamples)
{
    LibraryExportOptions options;
    options.outFolder = m_out;
    options.recentre = true;
    options.handleFrames = 24;
    options.fps = 30.0;
    options.format = LibraryExportOptions::Format::Both;
    options.behaviours = std::set<int>{1};
    m_state.clips.erase(m_state.clips.begin()); // AMC only: Both needs an Acclaim source
    const auto entries = LibraryExporter::exportLibrary(m_state, options);
    ASSERT_EQ(entries.size(), 2u); // segments 2 and 5 carry label 1
    for (const LibraryExportEntry& e : entries) {
        EXPECT_EQ(e.label, 1);
        ASSERT_EQ(e.files.size(), 3u); // AMC, its ASF, BVH
        const int sourceFrames = e.lastWrittenFrame - e.firstWrittenFrame + 1;
        const int expectedFrames = (sourceFrames - 1) * 30 / 120 + 1;
        const int segmentRow = (e.startFrame - e.firstWrittenFrame) / 4; // 24 frames of handle: exactly row 6
        for (const fs::path& file : {e.files[0], e.files[2]}) {
            const Clip back = loadClip((m_out / file).string(), ClipLoadOptions{});
            EXPECT_EQ(back.motion.frameCount(), expectedFrames) << file;
            const ForwardKinematics fk(back.skeleton);
            std::vector<glm::dvec3> tips(size_t(fk.jointCount())), origins(size_t(fk.jointCount()));
            fk.computeFrame(back.motion.frame(segmentRow), back.motion.anglesInDegrees, tips, {}, origins);
            const glm::dvec3 root = origins[size_t(back.skeleton.rootJoint)];
            EXPECT_NEAR(root.x, 0.0, 1e-5) << file;
            EXPECT_NEAR(root.z, 0.0, 1e-5) << file;
            EXPECT_GT(root.y, 0.5) << file; // still standing at hip height
        }
    }
}

TEST_F(LibraryExporterTest, RefusesToOverwriteUnlessAskedAndWritesNothingThen)
{
    LibraryExportOptions options;
    options.outFolder = m_out;
    LibraryExporter::exportLibrary(m_state, options);
    const std::string manifest = test::readAll(m_out / "manifest.csv");
    m_state.clips[1].labels.assign(m_state.clips[1].labels.size(), 2); // new names for every AMC segment
    try {
        LibraryExporter::exportLibrary(m_state, options);
        FAIL() << "expected a refusal";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("exists; pass --force to overwrite"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(m_out / "demo_02_kick.amc")); // nothing of the refused export
    EXPECT_EQ(test::readAll(m_out / "manifest.csv"), manifest);
    options.overwrite = true;
    LibraryExporter::exportLibrary(m_state, options);
    EXPECT_TRUE(fs::exists(m_out / "demo_02_kick.amc"));
}

TEST_F(LibraryExporterTest, TemplatesNameFilesAndRejectUnknownPlaceholders)
{
    EXPECT_EQ(LibraryExporter::fileStem("{clip}-{index}-{label}-{start}-{end}", "86_01", 3, 120, "walk/run", 100, 250),
              "86_01-003-walk_run-100-250");
    EXPECT_EQ(LibraryExporter::sanitisedFileName("..a b:c*?\"<>|\t,;"), "__a_b_c_________");
    try {
        LibraryExporter::fileStem("{clip}_{speed}", "c", 1, 1, "l", 1, 2);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()), "unknown placeholder {speed} in the name template '{clip}_{speed}'; expected "
                                         "{clip}, {index}, {label}, {start} or {end}");
    }
    EXPECT_THROW(LibraryExporter::fileStem("{clip", "c", 1, 1, "l", 1, 2), std::invalid_argument);
    LibraryExportOptions options;
    options.outFolder = m_out;
    options.nameTemplate = "{label}";
    try {
        LibraryExporter::exportLibrary(m_state, options);
        FAIL() << "two segments named alike were accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("gives " + (m_out / "walk.amc").string() + " to both demo.amc segment 1 and demo.amc segment 4"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_EQ(filesIn(m_out), 0u);
    options.nameTemplate = "{nope}";
    EXPECT_THROW(LibraryExporter::exportLibrary(m_state, options), std::invalid_argument);
}

TEST_F(LibraryExporterTest, CancellingWritesNothing)
{
    LibraryExportOptions options;
    options.outFolder = m_out;
    int calls = 0;
    EXPECT_THROW(LibraryExporter::exportLibrary(m_state, options, [&](double) { return ++calls < 4; }), OperationCancelled);
    EXPECT_EQ(filesIn(m_out), 0u);
}

TEST_F(LibraryExporterTest, CutsOutsideTheClipAreRefused)
{
    m_state.clips[0].cuts = {400, 1300};
    LibraryExportOptions options;
    options.outFolder = m_out;
    EXPECT_THROW(LibraryExporter::exportLibrary(m_state, options), std::invalid_argument);
}

TEST_F(LibraryExporterTest, AChangedClipIsNotExportedWithStaleCuts)
{
    m_state.clips[0].frames = 1500;
    LibraryExportOptions options;
    options.outFolder = m_out;
    EXPECT_THROW(LibraryExporter::exportLibrary(m_state, options), std::runtime_error);
    EXPECT_EQ(filesIn(m_out), 0u);
}

class LibraryExporterFaults : public LibraryExporterTest, public ::testing::WithParamInterface<size_t> {};

TEST_P(LibraryExporterFaults, AFailedWriteLeavesNoFileBehind)
{
    const FaultyFileSystem::Case fault = FaultyFileSystem::everyFault(5)[GetParam()];
    LibraryExportOptions options;
    options.outFolder = m_out;
    FaultyFileSystem faults(fault.faults);
    {
        ScopedFileSystem scope(faults);
        try {
            LibraryExporter::exportLibrary(m_state, options);
            FAIL() << "expected " << fault.name << " to fail";
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find(fault.reason), std::string::npos) << e.what();
        }
    }
    EXPECT_GE(faults.injected(), 1);
    EXPECT_TRUE(faults.liveTemporaries().empty());
    EXPECT_EQ(filesIn(m_out), 0u);
}

INSTANTIATE_TEST_SUITE_P(EveryFault, LibraryExporterFaults, ::testing::Range(size_t(0), FaultyFileSystem::everyFault(5).size()),
                         [](const ::testing::TestParamInfo<size_t>& c) {
                             std::string name = FaultyFileSystem::everyFault(5)[c.param].name;
                             std::replace_if(name.begin(), name.end(), [](char ch) { return !std::isalnum((unsigned char)ch); }, '_');
                             return name;
                         });

TEST(LibraryExporterCmu, ExportsTwoSubject86ClipsAsAmcAndBvh)
{
    MOTIONCUTS_REQUIRE_SHARED(test::sharedFile("cmu/86/86_09.amc"));
    test::TempDir dir;
    LibraryState state;
    state.folder = test::sharedFile("cmu/86").string();
    state.clips = {recordOf(state.folder, "86_01.amc", {1500, 3000}), recordOf(state.folder, "86_09.amc", {3000})};
    LibraryExportOptions options;
    options.outFolder = dir.path();
    options.format = LibraryExportOptions::Format::Both;
    options.fps = 30.0;
    options.recentre = true;
    const auto entries = LibraryExporter::exportLibrary(state, options);
    ASSERT_EQ(entries.size(), 5u);
    for (const LibraryExportEntry& e : entries) {
        EXPECT_EQ(e.files[1], "86.asf");
        ClipLoadOptions at30;
        at30.amcFps = 30.0;
        for (const fs::path& file : {e.files[0], e.files[2]}) {
            const Clip back = loadClip((dir.path() / file).string(), at30);
            EXPECT_EQ(back.motion.frameCount(), (e.endFrame - e.startFrame) * 30 / 120 + 1) << file;
        }
    }
}

} // namespace
} // namespace motioncuts
