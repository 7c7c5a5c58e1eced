// SPDX-License-Identifier: MIT
#pragma once

#include <atomic>
#include <cstddef>

#include <sys/types.h>

namespace motioncuts {

/// The system calls every file writer in core/io makes (AtomicFileWriter, AtomicFileSet),
/// behind one seam so tests can make them fail (tests/support/faulty_file_system.h). Each
/// function behaves like the POSIX call of the same name: the result, and errno on failure.
/// The base class is the real file system; normal use pays one atomic load per writer.
class FileSystem {
public:
    virtual ~FileSystem() = default;

    /// mkstemp(3): `pattern` ends in XXXXXX, replaced in place by the created file's name.
    virtual int mkstemp(char* pattern);
    virtual ssize_t write(int fd, const void* data, std::size_t size);
    virtual int fsync(int fd);
    virtual int close(int fd);
    virtual int rename(const char* from, const char* to);
    virtual int link(const char* from, const char* to);
    virtual int unlink(const char* path);
    /// fsync(2) of the folder `path`: makes a rename inside it durable.
    virtual int syncDirectory(const char* path);

    /// The file system writers use: the innermost live ScopedFileSystem's, else the real one.
    static FileSystem& current();

private:
    friend class ScopedFileSystem;
    static std::atomic<FileSystem*> s_installed;
};

} // namespace motioncuts
