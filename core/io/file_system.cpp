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

FileSystem& FileSystem::current()
{
    static FileSystem real;
    FileSystem* installed = s_installed.load(std::memory_order_acquire);
    return installed ? *installed : real;
}

} // namespace motioncuts
