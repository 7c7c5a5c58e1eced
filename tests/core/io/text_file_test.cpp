// SPDX-License-Identifier: MIT
#include "core/io/text_file.h"

#include "core/io/parse_error.h"
#include "tests/core/io/io_test_util.h"

#include <gtest/gtest.h>

#include <filesystem>

#include <sys/stat.h>

using motioncuts::ParseError;
using motioncuts::TextFile;
using motioncuts::test::TempDir;

namespace {

std::string errorOf(const std::string& path)
{
    try {
        TextFile::read(path);
    } catch (const ParseError& e) {
        return e.what();
    }
    return "no error";
}

TEST(TextFile, ReadsTheWholeFileByteForByte)
{
    TempDir dir;
    const std::string content("line 1\r\nline 2\n\xEF\xBB\xBFtail");
    EXPECT_EQ(TextFile::read(dir.write("a.txt", content)).text(), content);
}

TEST(TextFile, ReadsFilesAroundTheHugePageSizeByteForByte)
{
    // From 2 MB on the bytes sit in a mapping rounded up to whole 2 MB pages.
    TempDir dir;
    for (const std::size_t size : {(std::size_t(2) << 20) - 1, std::size_t(2) << 20, (std::size_t(2) << 20) + 1,
                                   std::size_t(5) << 20}) {
        std::string content(size, '\0');
        for (std::size_t i = 0; i < size; ++i)
            content[i] = char('a' + (i * 7919) % 26);
        content.back() = '\n';
        EXPECT_TRUE(TextFile::read(dir.write("big.txt", content)).text() == content) << size << " bytes";
    }
}

TEST(TextFile, EmptyFileGivesEmptyText)
{
    TempDir dir;
    EXPECT_EQ(TextFile::read(dir.write("empty.txt", "")).text(), "");
}

TEST(TextFile, MissingFileNamesPath)
{
    TempDir dir;
    const std::string path = (dir.path() / "nope.amc").string();
    const std::string message = errorOf(path);
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("no such file"), std::string::npos) << message;
}

TEST(TextFile, DirectoryIsRefused)
{
    TempDir dir;
    const std::string message = errorOf(dir.path().string());
    EXPECT_NE(message.find("is a directory, not a file"), std::string::npos) << message;
}

TEST(TextFile, FifoIsRefusedWithoutBlocking)
{
    TempDir dir;
    const std::string fifo = (dir.path() / "pipe.amc").string();
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    // Opening a FIFO with no writer would block: the refusal must come before any open().
    const std::string message = errorOf(fifo);
    EXPECT_EQ(message, fifo + ": is a named pipe (FIFO), not a regular file");
    EXPECT_THROW(TextFile::requireRegularFile(fifo), ParseError);
    EXPECT_NO_THROW(TextFile::requireRegularFile(dir.write("a.amc", "x")));
}

TEST(TextFile, DeviceIsRefused)
{
    EXPECT_EQ(errorOf("/dev/null"), "/dev/null: is a device, not a regular file");
}

TEST(TextFile, FileLargerThanTwoGibIsRefusedWithoutReading)
{
    TempDir dir;
    const std::filesystem::path big = dir.path() / "big.amc";
    dir.write("big.amc", "1\n");
    std::error_code ec;
    // Sparse: takes no disk space on the usual file systems.
    std::filesystem::resize_file(big, TextFile::kMaxBytes + 1, ec);
    if (ec)
        GTEST_SKIP() << "cannot make a sparse 2 GiB file here: " << ec.message();
    const std::string message = errorOf(big.string());
    EXPECT_NE(message.find("larger than the 2 GiB limit"), std::string::npos) << message;
}

} // namespace
