// SPDX-License-Identifier: MIT
#include "core/io/atomic_file_writer.h"

#include "core/io/file_system.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace motioncuts {

namespace {

constexpr size_t kBufferLimit = 1 << 16;

std::string quoted(const std::filesystem::path& path) { return "'" + path.string() + "'"; }

std::runtime_error existsError(const std::filesystem::path& destination)
{
    return std::runtime_error(destination.string() + " exists; pass --force to overwrite");
}

} // namespace

std::string AtomicFileWriter::reasonFor(int error)
{
    switch (error) {
    case ENOSPC:
    case EDQUOT:
        return "the disk is full";
    case EFBIG:
        return "the file is too large for this file system or process limit";
    case EACCES:
    case EPERM:
        return "permission denied";
    case EROFS:
        return "read-only file system";
    case EIO:
        return "input/output error (the disk or the network failed)";
    default:
        return std::strerror(error);
    }
}

AtomicFileWriter::AtomicFileWriter(std::filesystem::path destination, bool overwrite)
    : m_destination(std::move(destination))
    , m_fs(&FileSystem::current())
    , m_overwrite(overwrite)
{
    if (m_destination.empty())
        throw std::invalid_argument("AtomicFileWriter: empty destination path");
    std::filesystem::path folder = m_destination.parent_path();
    if (folder.empty())
        folder = ".";
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec))
        throw std::runtime_error("cannot write " + quoted(m_destination) + ": folder " + quoted(folder)
                                 + " does not exist");
    if (std::filesystem::is_directory(m_destination, ec))
        throw std::runtime_error("cannot write " + quoted(m_destination) + ": it is a folder");
    if (!m_overwrite && std::filesystem::exists(std::filesystem::symlink_status(m_destination, ec)))
        throw existsError(m_destination);

    // The temporary lives beside the destination so the final rename never crosses file systems.
    std::string pattern = (folder / ("." + m_destination.filename().string() + ".tmp-XXXXXX")).string();
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    m_fd = m_fs->mkstemp(name.data());
    if (m_fd < 0)
        throw std::runtime_error("cannot write " + quoted(m_destination) + ": " + reasonFor(errno));
    m_temporary = name.data();
    // mkstemp creates 0600; a written clip should be as readable as any other file.
    ::fchmod(m_fd, 0644);
}

AtomicFileWriter::~AtomicFileWriter()
{
    if (!m_committed)
        discard();
}

void AtomicFileWriter::discard() noexcept
{
    if (m_fd >= 0) {
        m_fs->close(m_fd);
        m_fd = -1;
    }
    if (!m_temporary.empty()) {
        m_fs->unlink(m_temporary.c_str());
        m_temporary.clear();
    }
}

void AtomicFileWriter::fail(const std::string& what, int error)
{
    discard();
    throw std::runtime_error("cannot write " + quoted(m_destination) + ": " + what + ": " + reasonFor(error));
}

void AtomicFileWriter::write(std::string_view bytes)
{
    if (m_fd < 0 || m_finished)
        throw std::logic_error("AtomicFileWriter::write after finish, commit or failure");
    m_buffer.append(bytes);
    if (m_buffer.size() >= kBufferLimit)
        flushBuffer();
}

void AtomicFileWriter::flushBuffer()
{
    const char* data = m_buffer.data();
    size_t left = m_buffer.size();
    while (left > 0) {
        const ssize_t written = m_fs->write(m_fd, data, left);
        if (written < 0) {
            if (errno == EINTR)
                continue;
            fail("write failed", errno);
        }
        // A short write is not an error (a full disk or a signal may cut one short); the
        // next call then writes the rest or reports why it cannot.
        if (written == 0)
            fail("write failed", ENOSPC);
        data += written;
        left -= size_t(written);
    }
    m_buffer.clear();
}

void AtomicFileWriter::commit()
{
    finish();
    publish();
}

void AtomicFileWriter::finish()
{
    if (m_fd < 0 || m_finished)
        throw std::logic_error("AtomicFileWriter::finish twice or after failure");
    flushBuffer();
    // Delayed-allocation file systems report a full disk only here, so both calls are checked.
    if (m_fs->fsync(m_fd) != 0)
        fail("fsync failed", errno);
    const int fd = m_fd;
    m_fd = -1;
    if (m_fs->close(fd) != 0)
        fail("close failed", errno);
    m_finished = true;
}

void AtomicFileWriter::publish()
{
    if (!m_finished || m_committed || m_temporary.empty())
        throw std::logic_error("AtomicFileWriter::publish before finish, twice or after failure");
    if (m_overwrite) {
        if (m_fs->rename(m_temporary.c_str(), m_destination.c_str()) != 0)
            fail("rename failed", errno);
    } else {
        // link() refuses an existing destination atomically, so a file created meanwhile by
        // someone else is never clobbered.
        if (m_fs->link(m_temporary.c_str(), m_destination.c_str()) != 0) {
            const int error = errno;
            if (error == EEXIST) {
                discard();
                throw existsError(m_destination);
            }
            if (error != EPERM && error != ENOTSUP && error != EOPNOTSUPP && error != ENOSYS)
                fail("rename failed", error);
            // File systems without hard links: fall back to a checked rename.
            std::error_code ec;
            if (std::filesystem::exists(m_destination, ec)) {
                discard();
                throw existsError(m_destination);
            }
            if (m_fs->rename(m_temporary.c_str(), m_destination.c_str()) != 0)
                fail("rename failed", errno);
        } else {
            m_fs->unlink(m_temporary.c_str());
        }
    }
    m_temporary.clear();
    m_committed = true;
    // The rename is durable once the folder's entry is on disk. Best effort: the file is
    // complete and visible already, some file systems cannot sync a folder (EINVAL), and a
    // failure here must not make an export that is in place look failed (or be rolled back).
    const std::filesystem::path folder = m_destination.parent_path().empty() ? std::filesystem::path(".") : m_destination.parent_path();
    m_fs->syncDirectory(folder.c_str());
}

void AtomicFileWriter::writeFile(const std::filesystem::path& destination, std::string_view contents, bool overwrite)
{
    AtomicFileWriter writer(destination, overwrite);
    writer.write(contents);
    writer.commit();
}

} // namespace motioncuts
