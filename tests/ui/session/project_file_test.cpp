// SPDX-License-Identifier: MIT
// ProjectFile: saving through every injected write fault keeps the previous project; loading
// refuses folders and FIFOs at once and reads paths with spaces and non-ASCII characters.
#include "ui/session/project_file.h"

#include "core/io/parse_error.h"
#include "core/io/scoped_file_system.h"
#include "tests/support/faulty_file_system.h"
#include "tests/support/read_bytes.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <filesystem>

#include <sys/stat.h>

using namespace motioncuts;

namespace {

using test::FaultyFileSystem;

ProjectFile sample(int k)
{
    ProjectFile project;
    project.clipPath = QStringLiteral("/clips/86_01.amc");
    project.params.k = k;
    project.cuts.cuts = {100, 200};
    project.cuts.labels = {0, 1, 2};
    project.cuts.names = {QStringLiteral("walk"), QStringLiteral("jump"), QStringLiteral("kick")};
    return project;
}

TEST(ProjectFile, AFailedSaveKeepsThePreviousProjectAndSaysWhy)
{
    for (const FaultyFileSystem::Case& fault : FaultyFileSystem::everyFault()) {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("session.mcproj"));
        sample(3).save(path);
        const std::string before = test::readBytes(path.toStdString());
        FaultyFileSystem faults(fault.faults);
        {
            ScopedFileSystem scope(faults);
            try {
                sample(7).save(path);
                ADD_FAILURE() << fault.name << ": expected a failure";
            } catch (const std::runtime_error& e) {
                EXPECT_NE(std::string(e.what()).find(path.toStdString()), std::string::npos) << e.what();
                EXPECT_NE(std::string(e.what()).find(fault.reason), std::string::npos) << fault.name << ": " << e.what();
            }
        }
        EXPECT_GE(faults.injected(), 1) << fault.name;
        EXPECT_EQ(test::readBytes(path.toStdString()), before) << fault.name;
        EXPECT_EQ(QDir(dir.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot).size(), 1)
            << fault.name << ": a temporary was left";
        EXPECT_EQ(ProjectFile::load(path).params.k, 3);
    }
}

TEST(ProjectFile, LoadingAFolderOrAFifoFailsAtOnceNamingIt)
{
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("looks like.mcproj"));
    ASSERT_TRUE(QDir().mkdir(folder));
    const QString fifo = dir.filePath(QStringLiteral("pipe.mcproj"));
    ASSERT_EQ(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
    for (const auto& [path, reason] : {std::pair{folder, "is a directory"}, std::pair{fifo, "named pipe (FIFO)"}}) {
        try {
            ProjectFile::load(path); // would block forever in open() on the FIFO without the check
            ADD_FAILURE() << "expected a ParseError";
        } catch (const ParseError& e) {
            EXPECT_NE(std::string(e.what()).find(path.toStdString()), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
        }
    }
}

TEST(ProjectFile, PathsWithSpacesAndNonAsciiCharactersRoundTrip)
{
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("Prises de vue été/東京 take"));
    ASSERT_TRUE(QDir().mkpath(folder));
    const QString path = QDir(folder).filePath(QStringLiteral("séance 1 ü.mcproj"));
    ProjectFile project = sample(5);
    project.clipPath = QDir(folder).filePath(QStringLiteral("clip ñ.amc"));
    project.save(path);
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(QFile::encodeName(path).toStdString())));
    const ProjectFile loaded = ProjectFile::load(path);
    EXPECT_EQ(loaded.clipPath, project.clipPath);
    EXPECT_EQ(loaded.params.k, 5);
}

} // namespace
