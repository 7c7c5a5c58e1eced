// SPDX-License-Identifier: MIT
#include "core/io/scoped_file_system.h"

#include "core/io/atomic_file_writer.h"
#include "tests/core/io/io_test_util.h"
#include "tests/support/faulty_file_system.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace motioncuts {
namespace {

using test::FaultyFileSystem;

TEST(ScopedFileSystem, InstallsForItsLifetimeAndNestsAndRestores)
{
    test::TempDir dir;
    FileSystem& real = FileSystem::current();
    FaultyFileSystem outer({{FaultyFileSystem::Step::Open, EACCES, 1, true}});
    FaultyFileSystem inner({{FaultyFileSystem::Step::Open, EROFS, 1, true}});
    {
        ScopedFileSystem a(outer);
        EXPECT_EQ(&FileSystem::current(), &outer);
        {
            ScopedFileSystem b(inner);
            EXPECT_EQ(&FileSystem::current(), &inner);
            EXPECT_THROW(AtomicFileWriter::writeFile(dir.path() / "a", "x", false), std::runtime_error);
        }
        EXPECT_EQ(&FileSystem::current(), &outer);
        EXPECT_THROW(AtomicFileWriter::writeFile(dir.path() / "a", "x", false), std::runtime_error);
    }
    EXPECT_EQ(&FileSystem::current(), &real);
    EXPECT_EQ(inner.injected(), 1);
    EXPECT_EQ(outer.injected(), 1);
    // No fault outlives its scope.
    AtomicFileWriter::writeFile(dir.path() / "a", "x", false);
    EXPECT_EQ(test::readAll(dir.path() / "a"), "x");
}

} // namespace
} // namespace motioncuts
