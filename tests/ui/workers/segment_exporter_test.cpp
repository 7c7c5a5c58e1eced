// SPDX-License-Identifier: MIT
// SegmentExporter (the editor's export) through every injected write fault: all or nothing,
// one error naming the file and the reason.
#include "ui/workers/segment_exporter.h"

#include "core/io/clip_loader.h"
#include "core/io/scoped_file_system.h"
#include "tests/support/faulty_file_system.h"
#include "tests/support/read_bytes.h"
#include "tests/support/shared_data.h"

#include <QDir>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <filesystem>
#include <map>

using namespace motioncuts;

namespace {

namespace fs = std::filesystem;
using test::FaultyFileSystem;

std::shared_ptr<const Clip> demo()
{
    static const auto clip = std::make_shared<const Clip>(loadClip((test::demoDataDir() / "demo.amc").string()));
    return clip;
}

ExportRequest requestInto(const QString& folder)
{
    ExportRequest request;
    request.clip = demo();
    request.folder = folder;
    request.baseName = QStringLiteral("demo_take");
    request.segments = {{1, 600, "walk"}, {601, 1000, "jump"}, {1001, 1500, "punch"}};
    request.bvh = true;
    request.audacity = true;
    request.jsonMetadata = {{"k", "3"}};
    return request;
}

std::map<std::string, std::string> contents(const QString& folder)
{
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::directory_iterator(folder.toStdString()))
        files[entry.path().filename().string()] = test::readBytes(entry.path());
    return files;
}

TEST(SegmentExporter, WritesEveryPlannedFile)
{
    QTemporaryDir dir;
    const ExportRequest request = requestInto(dir.path());
    const ExportReport report = SegmentExporter::run(request);
    EXPECT_TRUE(report.errors.isEmpty()) << report.errors.join(QLatin1Char('\n')).toStdString();
    EXPECT_EQ(report.written, SegmentExporter::plannedFiles(request));
    EXPECT_EQ(contents(dir.path()).size(), size_t(SegmentExporter::plannedFiles(request).size()));
    const Clip jump = loadClip(QDir(dir.path()).filePath(QStringLiteral("demo_take_02_jump.amc")).toStdString());
    EXPECT_EQ(jump.motion.frameCount(), 400);
}

TEST(SegmentExporter, CancelledWritesNothing)
{
    QTemporaryDir dir;
    int calls = 0;
    const ExportReport report = SegmentExporter::run(requestInto(dir.path()), [&](int, int) { return ++calls < 4; });
    EXPECT_TRUE(report.cancelled);
    EXPECT_TRUE(report.written.isEmpty());
    EXPECT_TRUE(contents(dir.path()).empty());
}

class SegmentExporterFaultTest : public ::testing::TestWithParam<std::tuple<size_t, bool>> {};

// The fault hits the second segment's BVH (files of the first are complete by then) or the
// third rename: the folder holds what it held before.
TEST_P(SegmentExporterFaultTest, AllOrNothing)
{
    const auto [c, overwrite] = GetParam();
    FaultyFileSystem::Case fault = FaultyFileSystem::everyFault()[c];
    for (FaultyFileSystem::Fault& f : fault.faults) {
        if (f.step == FaultyFileSystem::Step::Rename)
            f.call = 3;
        else
            f.pathContains = "demo_take_02_jump.bvh";
    }
    QTemporaryDir dir;
    ExportRequest request = requestInto(dir.path());
    request.overwrite = overwrite;
    if (overwrite) {
        ExportRequest earlier = requestInto(dir.path());
        earlier.segments = {{1, 500, "walk"}, {501, 1000, "jump"}, {1001, 1300, "punch"}};
        ASSERT_TRUE(SegmentExporter::run(earlier).errors.isEmpty());
    }
    const auto before = contents(dir.path());

    FaultyFileSystem faults(fault.faults);
    ExportReport report;
    {
        ScopedFileSystem scope(faults);
        report = SegmentExporter::run(request);
    }
    EXPECT_GE(faults.injected(), 1);
    EXPECT_TRUE(faults.liveTemporaries().empty());
    ASSERT_EQ(report.errors.size(), 1);
    const std::string error = report.errors[0].toStdString();
    EXPECT_NE(error.find(dir.path().toStdString() + "/demo_take_"), std::string::npos) << error;
    EXPECT_NE(error.find(fault.reason), std::string::npos) << error;
    EXPECT_TRUE(report.written.isEmpty());
    EXPECT_EQ(contents(dir.path()), before) << fault.name;
}

INSTANTIATE_TEST_SUITE_P(EveryFault, SegmentExporterFaultTest,
                         ::testing::Combine(::testing::Range(size_t(0), FaultyFileSystem::everyFault().size()),
                                            ::testing::Bool()),
                         [](const auto& param) { return test::faultCaseName(std::get<0>(param.param), std::get<1>(param.param)); });

} // namespace
