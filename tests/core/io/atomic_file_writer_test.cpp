// SPDX-License-Identifier: MIT
#include "core/io/atomic_file_writer.h"

#include "core/io/scoped_file_system.h"
#include "tests/support/faulty_file_system.h"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/resource.h>
#include <unistd.h>

namespace motioncuts {
namespace {

namespace fs = std::filesystem;

class AtomicFileWriterTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        m_dir = fs::temp_directory_path()
                / ("motioncuts-atomic-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
    }
    void TearDown() override
    {
        std::error_code ec;
        fs::permissions(m_dir, fs::perms::owner_all, ec);
        fs::remove_all(m_dir, ec);
    }
    static std::string read(const fs::path& path)
    {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }
    /// Every entry of the folder: a failed write must not leave its temporary behind.
    size_t entries() const { return size_t(std::distance(fs::directory_iterator(m_dir), fs::directory_iterator())); }

    fs::path m_dir;
};

TEST_F(AtomicFileWriterTest, WritesTheWholeFile)
{
    std::string big(300000, 'x'); // larger than the internal buffer
    big[12345] = '\n';
    AtomicFileWriter writer(m_dir / "a.txt", false);
    writer.write("head ");
    writer.write(big);
    EXPECT_FALSE(fs::exists(m_dir / "a.txt")) << "nothing visible before commit";
    writer.commit();
    EXPECT_EQ(read(m_dir / "a.txt"), "head " + big);
    EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFileWriterTest, RefusesToOverwriteWithoutPermission)
{
    AtomicFileWriter::writeFile(m_dir / "a.txt", "old", false);
    try {
        AtomicFileWriter::writeFile(m_dir / "a.txt", "new", false);
        FAIL() << "expected an exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find((m_dir / "a.txt").string()), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("exists; pass --force to overwrite"), std::string::npos) << e.what();
    }
    EXPECT_EQ(read(m_dir / "a.txt"), "old");
    AtomicFileWriter::writeFile(m_dir / "a.txt", "new", true);
    EXPECT_EQ(read(m_dir / "a.txt"), "new");
    EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFileWriterTest, FileCreatedMeanwhileIsNotClobbered)
{
    AtomicFileWriter writer(m_dir / "a.txt", false);
    writer.write("mine");
    AtomicFileWriter::writeFile(m_dir / "a.txt", "theirs", false);
    EXPECT_THROW(writer.commit(), std::runtime_error);
    EXPECT_EQ(read(m_dir / "a.txt"), "theirs");
    EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFileWriterTest, MissingFolderIsNamed)
{
    try {
        AtomicFileWriter::writeFile(m_dir / "no" / "such" / "a.txt", "x", false);
        FAIL() << "expected an exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find((m_dir / "no" / "such").string()), std::string::npos) << e.what();
    }
}

TEST_F(AtomicFileWriterTest, ReadOnlyFolderIsReported)
{
    if (::geteuid() == 0)
        GTEST_SKIP() << "running as root: folder permissions are not enforced";
    fs::create_directories(m_dir / "ro");
    fs::permissions(m_dir / "ro", fs::perms::owner_read | fs::perms::owner_exec);
    try {
        AtomicFileWriter::writeFile(m_dir / "ro" / "a.txt", "x", false);
        FAIL() << "expected an exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("permission denied"), std::string::npos) << e.what();
    }
    fs::permissions(m_dir / "ro", fs::perms::owner_all);
    EXPECT_TRUE(fs::is_empty(m_dir / "ro"));
}

TEST_F(AtomicFileWriterTest, DiscardsTheTemporaryWhenNotCommitted)
{
    {
        AtomicFileWriter writer(m_dir / "a.txt", false);
        writer.write("abandoned");
        EXPECT_EQ(entries(), 1u); // the temporary
    }
    EXPECT_EQ(entries(), 0u);
    EXPECT_FALSE(fs::exists(m_dir / "a.txt"));
}

// A full disk cannot be made without privileges, but a file size limit makes write(2) fail
// the same way (EFBIG instead of ENOSPC): the error must surface and leave nothing behind.
TEST_F(AtomicFileWriterTest, FailedWriteLeavesNoHalfFile)
{
    AtomicFileWriter::writeFile(m_dir / "keep.txt", "previous contents", false);
    rlimit old{};
    ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
    rlimit small = old;
    small.rlim_cur = 4096;
    auto* oldHandler = std::signal(SIGXFSZ, SIG_IGN);
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    std::string error;
    try {
        AtomicFileWriter::writeFile(m_dir / "keep.txt", std::string(100000, 'y'), true);
    } catch (const std::runtime_error& e) {
        error = e.what();
    }
    ::setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, oldHandler);
    EXPECT_NE(error.find("cannot write"), std::string::npos) << error;
    EXPECT_NE(error.find("keep.txt"), std::string::npos) << error;
    EXPECT_EQ(read(m_dir / "keep.txt"), "previous contents");
    EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFileWriterTest, DestinationThatIsAFolderIsRejected)
{
    fs::create_directories(m_dir / "sub");
    EXPECT_THROW(AtomicFileWriter::writeFile(m_dir / "sub", "x", true), std::runtime_error);
    EXPECT_THROW(AtomicFileWriter::writeFile("", "x", true), std::invalid_argument);
}

// A file written in several calls (over the 64 KiB buffer each) through every fault,
// including one at a later write: the old file stays, nothing else is left.
TEST_F(AtomicFileWriterTest, StreamedFileSurvivesEveryFaultUntouched)
{
    using test::FaultyFileSystem;
    const std::string chunk(70000, 'c');
    for (const FaultyFileSystem::Case& fault : FaultyFileSystem::everyFault(3)) {
        AtomicFileWriter::writeFile(m_dir / "a.txt", "old", true);
        FaultyFileSystem faults(fault.faults);
        {
            ScopedFileSystem scope(faults);
            try {
                AtomicFileWriter writer(m_dir / "a.txt", true);
                for (int i = 0; i < 5; ++i)
                    writer.write(chunk);
                writer.commit();
                ADD_FAILURE() << fault.name << ": expected a failure";
            } catch (const std::runtime_error& e) {
                EXPECT_NE(std::string(e.what()).find((m_dir / "a.txt").string()), std::string::npos) << e.what();
                EXPECT_NE(std::string(e.what()).find(fault.reason), std::string::npos) << fault.name << ": " << e.what();
            }
        }
        EXPECT_GE(faults.injected(), 1) << fault.name;
        EXPECT_TRUE(faults.liveTemporaries().empty()) << fault.name;
        EXPECT_EQ(read(m_dir / "a.txt"), "old") << fault.name;
        EXPECT_EQ(entries(), 1u) << fault.name;
    }
}

TEST_F(AtomicFileWriterTest, ReasonsAreInPlainWords)
{
    EXPECT_EQ(AtomicFileWriter::reasonFor(ENOSPC), "the disk is full");
    EXPECT_EQ(AtomicFileWriter::reasonFor(EDQUOT), "the disk is full");
    EXPECT_EQ(AtomicFileWriter::reasonFor(EACCES), "permission denied");
    EXPECT_EQ(AtomicFileWriter::reasonFor(EROFS), "read-only file system");
}

} // namespace
} // namespace motioncuts
