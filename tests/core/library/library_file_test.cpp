// SPDX-License-Identifier: MIT
#include "core/library/library_file.h"

#include "core/io/parse_error.h"
#include "core/io/scoped_file_system.h"
#include "tests/core/io/io_test_util.h"
#include "tests/support/faulty_file_system.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace motioncuts {
namespace {

namespace fs = std::filesystem;
using test::FaultyFileSystem;

LibraryState sampleState()
{
    LibraryState state;
    state.folder = "/data/library";
    state.behaviours = {{0, "walk"}, {1, "jump, high"}, {4, "kick \"side\""}};
    LibraryClipState a;
    a.relativePath = "86/86_01.amc";
    a.fileSize = 7340032;
    a.modifiedNanoseconds = 1700000000123456789;
    a.frames = 10000;
    a.fps = 120.0;
    a.skeletonName = "86";
    a.status = LibraryClipStatus::Segmented;
    a.cuts = {1201, 4800};
    a.labels = {0, 1, 0};
    a.names = {"walk", "jump, high", "walk"};
    SegmentationParams params;
    params.autoK = true;
    params.k = 3;
    params.sigmaFrames = 123.456789;
    params.minSegmentSeconds = 0.75;
    a.params = params;
    a.ncutValue = 0.1234567890123;
    LibraryClipState b;
    b.relativePath = "bvh/take.bvh";
    b.status = LibraryClipStatus::Error;
    b.error = "take.bvh:3:1: expected ROOT";
    LibraryClipState c;
    c.relativePath = "edited.amc";
    c.status = LibraryClipStatus::HandEdited;
    c.frames = 300;
    c.firstFrame = 700;
    c.fps = 60.0;
    c.cuts = {800};
    c.labels = {4, 0};
    state.clips = {a, b, c};
    return state;
}

ParseError parseError(const std::string& text)
{
    try {
        LibraryFile::parse(text, "lib.mclib");
    } catch (const ParseError& e) {
        return e;
    }
    ADD_FAILURE() << "accepted:\n" << text;
    return ParseError("", 0, 0, "");
}

std::string sampleText() { return test::readAll(test::testDataDir() / "library/two_clips.mclib"); }

std::string replaced(std::string text, const std::string& from, const std::string& to)
{
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

TEST(LibraryFile, RoundTripsEveryField)
{
    const LibraryState state = sampleState();
    LibraryState sorted = state;
    std::sort(sorted.clips.begin(), sorted.clips.end(),
              [](const auto& x, const auto& y) { return x.relativePath < y.relativePath; });
    const LibraryState back = LibraryFile::parse(LibraryFile::format(state), "mem.mclib");
    EXPECT_EQ(back, sorted);
    EXPECT_EQ(LibraryFile::format(back), LibraryFile::format(sorted)); // stable text
}

TEST(LibraryFile, ReadsTheHandWrittenFixture)
{
    const LibraryState state = LibraryFile::read(test::testDataDir() / "library/two_clips.mclib");
    EXPECT_EQ(state.folder, "/data/library");
    EXPECT_EQ(state.behaviours, (std::map<int, std::string>{{0, "walk"}, {1, "jump"}}));
    ASSERT_EQ(state.clips.size(), 2u);
    const LibraryClipState& a = state.clips[0];
    EXPECT_EQ(a.relativePath, "86/86_01.amc");
    EXPECT_EQ(a.fileSize, 7340032u);
    EXPECT_EQ(a.modifiedNanoseconds, 1700000000123456789);
    EXPECT_EQ(a.status, LibraryClipStatus::Segmented);
    EXPECT_EQ(a.cuts, (std::vector<int>{1201, 4800}));
    EXPECT_EQ(a.segmentCount(), 3);
    EXPECT_EQ(a.segmentFirstFrame(1), 1201);
    EXPECT_EQ(a.segmentLastFrame(1), 4799);
    EXPECT_EQ(a.segmentLastFrame(2), 10000);
    ASSERT_TRUE(a.params.has_value());
    EXPECT_EQ(a.params->method, Method::Exact);
    EXPECT_TRUE(a.params->autoK);
    EXPECT_EQ(a.params->k, 3);
    EXPECT_DOUBLE_EQ(a.ncutValue, 0.125);
    const LibraryClipState& b = state.clips[1];
    EXPECT_EQ(b.status, LibraryClipStatus::Error);
    EXPECT_EQ(b.error, "take.bvh:3:1: expected ROOT");
    EXPECT_FALSE(b.params.has_value());
    EXPECT_TRUE(std::isnan(b.fps));
}

TEST(LibraryFile, ParametersUseTheKeysOfTheSegmentJson)
{
    const std::string text = LibraryFile::format(sampleState());
    for (const char* key : {"\"method\": \"exact\"", "\"features\": \"windowed\"", "\"sigma_frames\": 123.456789",
                            "\"sigma_seconds\"", "\"auto_k\": true", "\"behaviours_requested\": 0"})
        EXPECT_NE(text.find(key), std::string::npos) << key << " in\n" << text;
}

TEST(LibraryFile, WritesAtomicallyAndRefusesToOverwriteUnlessAsked)
{
    test::TempDir dir;
    const fs::path path = dir.path() / "library.mclib";
    LibraryFile::write(path, sampleState());
    EXPECT_EQ(LibraryFile::read(path).clips.size(), 3u);
    EXPECT_THROW(LibraryFile::write(path, LibraryState{}), std::runtime_error);
    EXPECT_EQ(LibraryFile::read(path).clips.size(), 3u);
    LibraryFile::write(path, LibraryState{}, {true});
    EXPECT_TRUE(LibraryFile::read(path).clips.empty());
}

class LibraryFileFaults : public ::testing::TestWithParam<std::tuple<size_t, bool>> {};

TEST_P(LibraryFileFaults, AFailedWriteKeepsTheOldFileAndLeavesNoTemporary)
{
    const auto [c, overwrite] = GetParam();
    const FaultyFileSystem::Case fault = FaultyFileSystem::everyFault()[c];
    test::TempDir dir;
    const fs::path path = dir.path() / "library.mclib";
    if (overwrite)
        LibraryFile::write(path, LibraryState{});
    FaultyFileSystem faults(fault.faults);
    {
        ScopedFileSystem scope(faults);
        try {
            LibraryFile::write(path, sampleState(), {overwrite});
            FAIL() << "expected " << fault.name << " to fail";
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(fault.reason), std::string::npos) << e.what();
        }
    }
    EXPECT_GE(faults.injected(), 1);
    EXPECT_TRUE(faults.liveTemporaries().empty());
    const size_t entries = size_t(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()));
    if (overwrite) {
        EXPECT_TRUE(LibraryFile::read(path).clips.empty()); // the old file, whole
        EXPECT_EQ(entries, 1u);
    } else {
        EXPECT_EQ(entries, 0u);
    }
}

INSTANTIATE_TEST_SUITE_P(EveryFault, LibraryFileFaults,
                         ::testing::Combine(::testing::Range(size_t(0), FaultyFileSystem::everyFault().size()),
                                            ::testing::Bool()),
                         [](const ::testing::TestParamInfo<std::tuple<size_t, bool>>& c) {
                             return test::faultCaseName(std::get<0>(c.param), std::get<1>(c.param));
                         });

struct Broken {
    const char* name;
    std::string from, to;
    int line;
    int column; // -1: any
    const char* message;
};

void PrintTo(const Broken& b, std::ostream* os) { *os << b.name; }

class LibraryFileErrors : public ::testing::TestWithParam<Broken> {};

TEST_P(LibraryFileErrors, NameTheLineAndWhatWasExpected)
{
    const Broken& b = GetParam();
    const ParseError e = parseError(replaced(sampleText(), b.from, b.to));
    EXPECT_EQ(e.path(), "lib.mclib");
    EXPECT_EQ(e.line(), b.line) << e.what();
    if (b.column >= 0) {
        EXPECT_EQ(e.column(), b.column) << e.what();
    }
    EXPECT_NE(e.message().find(b.message), std::string::npos) << "got:      " << e.what() << "\nexpected: " << b.message;
}

const Broken kBroken[] = {
    {"MissingField", "\"skeleton\": \"86\",", "", 10, 5, "clip 1 (86/86_01.amc) has no \"skeleton\"; expected a string"},
    {"WrongType", "\"frames\": 10000", "\"frames\": \"many\"", 14, 22,
     "clip 1 (86/86_01.amc): \"frames\" is a string \"many\"; expected an integer from 0 to"},
    {"NegativeSize", "\"size\": 7340032", "\"size\": -1", 12, -1, "\"size\" is -1; expected an integer from 0 to"},
    {"LabelsPerSegment", "\"labels\": [0, 1, 0]", "\"labels\": [0, 1]", 21, -1,
     "\"labels\" holds 2 labels; expected one per segment (3) or none"},
    {"NamesPerSegment", "\"names\": [\"walk\", \"jump\", \"walk\"]", "\"names\": [\"walk\"]", 22, -1,
     "\"names\" holds 1 names; expected one per segment (3) or none"},
    {"NameNotAString", "\"names\": [\"walk\", \"jump\", \"walk\"]", "\"names\": [\"walk\", 2, \"walk\"]", 22, -1,
     "name 2 is 2; expected a string"},
    {"CutOutsideTheClip", "\"cuts\": [1201, 4800]", "\"cuts\": [1201, 12000]", 20, -1,
     "cut 2 is frame 12000; expected a frame after 1201 and at most 10000"},
    {"UnknownMethod", "\"method\": \"exact\"", "\"method\": \"magic\"", 23, -1,
     "clip 1 (86/86_01.amc) params: \"method\" is \"magic\"; expected spectral, exact, pca, ppca or gmm"},
    {"NonPositiveSigma", "\"sigma_frames\": 300", "\"sigma_frames\": 0", 23, -1, "\"sigma_frames\" is 0; expected a number > 0"},
    {"NewerVersion", "\"version\": 1", "\"version\": 2", 3, -1, "\"version\" is 2, written by a newer MotionCuts; expected 1"},
    {"NotALibrary", "\"motioncuts-library\"", "\"something-else\"", 2, -1,
     "\"format\" is a string \"something-else\"; expected \"motioncuts-library\""},
    {"DuplicateLabel", "{\"label\": 1, \"name\": \"jump\"}", "{\"label\": 0, \"name\": \"jump\"}", 7, -1,
     "behaviour 2: \"label\" is 0 again; expected each label once"},
    {"DuplicateClip", "\"path\": \"bvh/take.bvh\"", "\"path\": \"86/86_01.amc\"", 29, 28,
     "clip 2: \"86/86_01.amc\" is listed twice; expected each clip once"},
    {"SyntaxError", "\"first_frame\": 1,\n      \"fps\": 120", "\"first_frame\": 1\n      \"fps\": 120", 16, -1,
     "invalid JSON: syntax error"},
    {"ClipNotAnObject", "\"clips\": [\n    {", "\"clips\": [\n    3, {", 10, -1, "clip 1 is 3; expected an object {...}"},
};

INSTANTIATE_TEST_SUITE_P(Malformed, LibraryFileErrors, ::testing::ValuesIn(kBroken),
                         [](const ::testing::TestParamInfo<Broken>& c) { return std::string(c.param.name); });

TEST(LibraryFile, EmptyTextIsNoLibrary)
{
    const ParseError e = parseError("  \n");
    EXPECT_EQ(e.message(), "empty file; expected a MotionCuts library file (JSON)");
    EXPECT_NE(parseError("[1, 2]").message().find("the library is an array; expected an object"), std::string::npos);
}

} // namespace
} // namespace motioncuts
