// SPDX-License-Identifier: MIT
// motioncuts-cli's writing commands (export, segment, batch, library, export-library) run in-process through every
// injected fault (core/io/file_system.h's seam): exit code 1, a message naming the file and
// the reason, and an output folder holding what it held before, never a partial export.
#include "command_line.h"

#include "core/io/amc_writer.h"
#include "core/io/clip_loader.h"
#include "core/io/scoped_file_system.h"
#include "tests/core/io/io_test_util.h"
#include "tests/support/faulty_file_system.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <sstream>

namespace motioncuts {
namespace {

namespace fs = std::filesystem;
using test::FaultyFileSystem;
using Step = FaultyFileSystem::Step;

struct CliRun {
    int exitCode = -1;
    std::string out;
    std::string err;
};

CliRun runCli(const std::vector<std::string>& args)
{
    cli::CommandLine commandLine;
    std::ostringstream out, err;
    CliRun run;
    run.exitCode = commandLine.run(args, out, err);
    run.out = out.str();
    run.err = err.str();
    return run;
}

/// Every file under `dir` with its bytes.
std::map<std::string, std::string> contents(const fs::path& dir)
{
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(dir))
        if (entry.is_regular_file())
            files[fs::relative(entry.path(), dir).string()] = test::readAll(entry.path());
    return files;
}

/// The file names of contents(), for failure messages (the bytes would drown them).
std::string names(const std::map<std::string, std::string>& files)
{
    std::string list;
    for (const auto& [name, bytes] : files)
        list += name + " (" + std::to_string(bytes.size()) + " bytes) ";
    return list;
}

std::string demoAmc() { return (test::demoDataDir() / "demo.amc").string(); }

/// How a command line aims a fault at one of its files.
struct Command {
    const char* name;
    std::vector<std::string> args; ///< OUT stands for the output folder
    const char* aimAt;             ///< the fault's pathContains (the second file the command writes)
    bool force;                    ///< run over a folder already holding an earlier export
};

const std::vector<Command>& commands()
{
    static const std::vector<Command> all{
        // AMC + ASF: the ASF is written first, the fault hits the AMC (the half-done export).
        {"ExportAmc", {"export", demoAmc(), "--range", "1:600", "--out", "OUT"}, "demo_1-600.amc", false},
        {"ExportAmcForce", {"export", demoAmc(), "--range", "1:600", "--out", "OUT", "--force"}, "demo_1-600.amc", true},
        {"ExportTwoAmcRanges", {"export", demoAmc(), "--range", "1:600", "--range", "601:900", "--out", "OUT"},
         "demo_601-900.amc", false},
        {"ExportTwoBvhRanges",
         {"export", demoAmc(), "--range", "1:600", "--range", "601:900", "--format", "bvh", "--out", "OUT"},
         "demo_601-900.bvh", false},
        {"ExportBvhForce",
         {"export", demoAmc(), "--range", "1:600", "--range", "601:900", "--format", "bvh", "--out", "OUT", "--force"},
         "demo_601-900.bvh", true},
        {"SegmentCsv", {"segment", demoAmc(), "--sigma", "60", "--k", "6", "--working-fps", "30", "-o", "OUT/cuts.csv"},
         "cuts.csv", false},
        {"SegmentJsonForce",
         {"segment", demoAmc(), "--sigma", "60", "--k", "6", "--working-fps", "30", "-o", "OUT/cuts.json", "--force"},
         "cuts.json", true},
    };
    return all;
}

std::vector<std::string> withFolder(std::vector<std::string> args, const fs::path& folder)
{
    for (std::string& a : args) {
        if (a == "OUT")
            a = folder.string();
        else if (a.rfind("OUT/", 0) == 0)
            a = (folder / a.substr(4)).string();
    }
    return args;
}

class CliWriteFaultsTest : public ::testing::TestWithParam<std::tuple<size_t, size_t>> {};

TEST_P(CliWriteFaultsTest, ExitsWithOneNamingFileAndReasonAndLeavesTheFolderAsItWas)
{
    const Command& command = commands()[std::get<0>(GetParam())];
    FaultyFileSystem::Case fault = FaultyFileSystem::everyFault()[std::get<1>(GetParam())];
    for (FaultyFileSystem::Fault& f : fault.faults)
        f.pathContains = command.aimAt;
    test::TempDir dir;
    const fs::path out = dir.path() / "out";
    fs::create_directories(out);
    if (command.force) {
        // An earlier, different export in place: it must come out of a failed one intact.
        std::vector<std::string> earlier = withFolder(command.args, out);
        earlier.pop_back(); // without --force
        if (earlier[0] == "segment")
            earlier[5] = "4"; // --k 4: other cuts than the failing run's
        else
            earlier.insert(earlier.begin() + 2, {"--export-fps", "60"});
        ASSERT_EQ(runCli(earlier).exitCode, 0);
    }
    const auto before = contents(out);

    FaultyFileSystem faults(fault.faults);
    CliRun run;
    {
        ScopedFileSystem scope(faults);
        run = runCli(withFolder(command.args, out));
    }
    EXPECT_GE(faults.injected(), 1) << "the fault never fired";
    EXPECT_EQ(run.exitCode, 1) << run.err;
    EXPECT_NE(run.err.find("motioncuts-cli: cannot write '" + out.string() + "/"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find(command.aimAt), std::string::npos) << run.err;
    EXPECT_NE(run.err.find(fault.reason), std::string::npos) << run.err;
    EXPECT_EQ(run.out.find("wrote"), std::string::npos) << "nothing may be reported as written:\n" << run.out;
    EXPECT_TRUE(faults.liveTemporaries().empty());
    const auto after = contents(out);
    EXPECT_TRUE(after == before) << "a failed " << command.name << " changed the folder: " << names(before) << "-> "
                                 << names(after);
}

INSTANTIATE_TEST_SUITE_P(EveryCommandAndFault, CliWriteFaultsTest,
                         ::testing::Combine(::testing::Range(size_t(0), commands().size()),
                                            ::testing::Range(size_t(0), FaultyFileSystem::everyFault().size())),
                         [](const auto& param) {
                             std::string name = std::string(commands()[std::get<0>(param.param)].name) + "_"
                                                + FaultyFileSystem::everyFault()[std::get<1>(param.param)].name;
                             for (char& ch : name)
                                 if (!std::isalnum(static_cast<unsigned char>(ch)))
                                     ch = '_';
                             return name;
                         });

// library and export-library through every fault: the library file keeps its previous
// version, and an export into a folder holding an earlier one leaves it as it was.
class CliLibraryWriteFaultsTest : public ::testing::TestWithParam<size_t> {};

TEST_P(CliLibraryWriteFaultsTest, LeaveTheLibraryFileAndTheExportAsTheyWere)
{
    test::TempDir dir;
    const fs::path folder = dir.path() / "clips";
    fs::create_directories(folder);
    fs::copy_file(demoAmc(), folder / "demo.amc");
    fs::copy_file(test::demoDataDir() / "demo.asf", folder / "demo.asf");
    const fs::path file = dir.path() / "demo.mclib";
    const std::vector<std::string> library{"library", folder.string(), "--out", file.string(), "--sigma", "60", "--k", "6"};
    ASSERT_EQ(runCli(library).exitCode, 0);
    const fs::path out = dir.path() / "out";
    std::vector<std::string> exportArgs{"export-library", file.string(), "--out", out.string(), "--format", "both"};
    ASSERT_EQ(runCli(exportArgs).exitCode, 0);
    exportArgs.push_back("--force");
    exportArgs.push_back("--fps");
    exportArgs.push_back("60"); // other files than the earlier export's
    const std::string libraryBefore = test::readAll(file);
    const auto exportBefore = contents(out);
    fs::last_write_time(folder / "demo.amc", fs::last_write_time(folder / "demo.amc") + std::chrono::seconds(3));

    for (const char* aimAt : {"demo.mclib", "manifest.json"}) {
        SCOPED_TRACE(aimAt);
        FaultyFileSystem::Case fault = FaultyFileSystem::everyFault()[GetParam()];
        for (FaultyFileSystem::Fault& f : fault.faults)
            f.pathContains = aimAt;
        FaultyFileSystem faults(fault.faults);
        CliRun run;
        {
            ScopedFileSystem scope(faults);
            run = runCli(std::string(aimAt) == "demo.mclib" ? library : exportArgs);
        }
        EXPECT_GE(faults.injected(), 1) << "the fault never fired";
        EXPECT_EQ(run.exitCode, 1) << run.err;
        EXPECT_NE(run.err.find("motioncuts-cli: cannot write '"), std::string::npos) << run.err;
        EXPECT_NE(run.err.find(aimAt), std::string::npos) << run.err;
        EXPECT_NE(run.err.find(fault.reason), std::string::npos) << run.err;
        EXPECT_TRUE(faults.liveTemporaries().empty());
    }
    EXPECT_EQ(test::readAll(file), libraryBefore);
    const auto exportAfter = contents(out);
    EXPECT_TRUE(exportAfter == exportBefore) << names(exportBefore) << "-> " << names(exportAfter);
}

INSTANTIATE_TEST_SUITE_P(EveryFault, CliLibraryWriteFaultsTest,
                         ::testing::Range(size_t(0), FaultyFileSystem::everyFault().size()),
                         [](const ::testing::TestParamInfo<size_t>& c) { return test::faultCaseName(c.param, true); });

// What a new user saw: exporting a segment into a full disk said "the disk is full" but left
// the ASF of the half-done export behind.
TEST(CliWriteFaults, ExportIntoAFullDiskLeavesNoAsfBehind)
{
    test::TempDir dir;
    FaultyFileSystem fullDisk({{Step::Write, ENOSPC, 1, /*sticky=*/true, /*shortWrite=*/true, ".amc"}});
    CliRun run;
    {
        ScopedFileSystem scope(fullDisk);
        run = runCli({"export", demoAmc(), "--range", "100:700", "--out", dir.path().string()});
    }
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.err.find("the disk is full"), std::string::npos) << run.err;
    EXPECT_TRUE(contents(dir.path()).empty()) << "left behind: " << names(contents(dir.path()));
}

// A short write is no failure: the export is complete and equals one without it.
TEST(CliWriteFaults, ShortWritesGiveTheSameExport)
{
    test::TempDir dir;
    ASSERT_EQ(runCli({"export", demoAmc(), "--range", "1:600", "--out", (dir.path() / "plain").string()}).exitCode, 0);
    FaultyFileSystem shortWrites({{Step::Write, 0, 1, /*sticky=*/false, /*shortWrite=*/true}});
    {
        ScopedFileSystem scope(shortWrites);
        ASSERT_EQ(runCli({"export", demoAmc(), "--range", "1:600", "--out", (dir.path() / "short").string()}).exitCode, 0);
    }
    EXPECT_EQ(shortWrites.injected(), 1);
    EXPECT_EQ(contents(dir.path() / "short"), contents(dir.path() / "plain"));
}

/// Three short clips (a_01..a_03.amc with a.asf) cut from the demo, for batch.
fs::path makeLibrary(const fs::path& dir)
{
    const Clip demo = loadClip(demoAmc());
    const fs::path library = dir / "library";
    fs::create_directories(library);
    for (int i = 1; i <= 3; ++i)
        AmcWriter::write(library / ("a_0" + std::to_string(i) + ".amc"), demo, (i - 1) * 720, i * 720 - 1);
    AmcWriter::copyAsf(library / "a.asf", demo);
    return library;
}

TEST(CliWriteFaults, BatchRecordsAFailedClipAndGoesOn)
{
    for (const FaultyFileSystem::Case& fault : FaultyFileSystem::everyFault()) {
        test::TempDir dir;
        const fs::path library = makeLibrary(dir.path());
        const fs::path out = dir.path() / "out";
        std::vector<FaultyFileSystem::Fault> faults = fault.faults;
        for (FaultyFileSystem::Fault& f : faults)
            f.pathContains = "a_02.json";
        FaultyFileSystem injected(faults);
        CliRun run;
        {
            ScopedFileSystem scope(injected);
            run = runCli({"batch", library.string(), "-o", out.string(), "--sigma", "30", "--k", "3", "--working-fps",
                          "30", "-j", "2"});
        }
        EXPECT_GE(injected.injected(), 1) << fault.name;
        EXPECT_EQ(run.exitCode, 1) << fault.name << "\n" << run.err;
        EXPECT_NE(run.out.find("2 segmented, 0 already done, 1 failed"), std::string::npos) << fault.name << "\n" << run.out;
        EXPECT_NE(run.err.find("error a_02.amc: cannot write '" + (out / "a_02.json").string() + "'"), std::string::npos)
            << fault.name << "\n" << run.err;
        const auto files = contents(out);
        EXPECT_EQ(files.count("a_01.json"), 1u) << fault.name;
        EXPECT_EQ(files.count("a_02.json"), 0u) << fault.name;
        EXPECT_EQ(files.count("a_03.json"), 1u) << fault.name;
        EXPECT_EQ(files.size(), 3u) << fault.name << ": the two results and the summary, no temporary";
        const std::string summary = files.count("summary.csv") ? files.at("summary.csv") : "";
        EXPECT_NE(summary.find("a_01.amc,ok,"), std::string::npos) << summary;
        EXPECT_NE(summary.find("a_02.amc,error,"), std::string::npos) << summary;
        EXPECT_NE(summary.find(fault.reason), std::string::npos) << fault.name << "\n" << summary;
        EXPECT_NE(summary.find("a_03.amc,ok,"), std::string::npos) << summary;

        // The clip that failed is done on the next run; the others are skipped (resumable).
        const CliRun again = runCli({"batch", library.string(), "-o", out.string(), "--sigma", "30", "--k", "3",
                                     "--working-fps", "30"});
        EXPECT_EQ(again.exitCode, 0) << again.err;
        EXPECT_NE(again.out.find("1 segmented, 2 already done, 0 failed"), std::string::npos) << again.out;
    }
}

TEST(CliWriteFaults, BatchSummaryThatCannotBeWrittenExitsWithOne)
{
    test::TempDir dir;
    const fs::path library = makeLibrary(dir.path());
    FaultyFileSystem readOnly({{Step::Rename, EROFS, 1, false, false, "summary.csv"}});
    CliRun run;
    {
        ScopedFileSystem scope(readOnly);
        run = runCli({"batch", library.string(), "-o", (dir.path() / "out").string(), "--sigma", "30", "--k", "3",
                      "--working-fps", "30"});
    }
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.err.find("summary.csv"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("read-only file system"), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(dir.path() / "out" / "summary.csv"));
}

} // namespace
} // namespace motioncuts
