// SPDX-License-Identifier: MIT
#include "core/io/file_system.h"

#include <cstdlib>

#include <fcntl.h>
#include <unistd.h>

namespace motioncuts {

std::atomic<FileSystem*> FileSystem::s_installed{nullptr};

int FileSystem::mkstemp(char* pattern) { return ::mkstemp(pattern); }
ssize_t FileSystem::write(int fd, const void* data, std::size_t size) { return ::write(fd, data, size); }
int FileSystem::fsync(int fd) { return ::fsync(fd); }
int FileSystem::close(int fd) { return ::close(fd); }
int FileSystem::rename(const char* from, const char* to) { return ::rename(from, to); }
int FileSystem::link(const char* from, const char* to) { return ::link(from, to); }
int FileSystem::unlink(const char* path) { return ::unlink(path); }

int FileSystem::syncDirectory(const char* path)
{
    const int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0)
        return -1;
    const int result = ::fsync(fd);
    const int error = errno;
    ::close(fd);
    errno = error;
    return result;
}

FileSystem& FileSystem::current()
{
    static FileSystem real;
    FileSystem* installed = s_installed.load(std::memory_order_acquire);
    return installed ? *installed : real;
}

} // namespace motioncuts
