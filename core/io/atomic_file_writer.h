// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace motioncuts {

class FileSystem;

/// Writes one file so that readers only ever see the old file or the complete new one:
/// the data goes to a temporary file in the destination folder, is flushed to disk
/// (fsync) and then renamed over the destination by commit(), whose folder is then synced
/// too (best effort), so the new name survives a power cut.
///
/// Every failure (missing or read-only folder, full disk, a destination that already
/// exists without `overwrite`) throws std::runtime_error naming the destination path and the
/// reason in plain words ("the disk is full", "permission denied", "read-only file system"),
/// and leaves no temporary or half-written file behind. Destroying the writer without
/// commit() discards the temporary file. System calls go through FileSystem::current(),
/// taken once at construction.
class AtomicFileWriter {
public:
    /// Opens the temporary file. Throws std::runtime_error when the destination exists and
    /// `overwrite` is false ("... exists; pass --force to overwrite"), or when the folder
    /// is missing or not writable.
    AtomicFileWriter(std::filesystem::path destination, bool overwrite);
    ~AtomicFileWriter();

    AtomicFileWriter(const AtomicFileWriter&) = delete;
    AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

    /// Appends bytes; buffered, so errors may also surface in a later write() or commit().
    void write(std::string_view bytes);

    /// Flushes, fsyncs, closes and renames the temporary file onto the destination:
    /// finish() then publish().
    void commit();

    /// First half of commit(): the data is complete and on disk under the temporary name;
    /// nothing is visible at the destination yet.
    void finish();
    /// Second half of commit(), after finish(): renames (or, without `overwrite`, links) the
    /// temporary onto the destination. AtomicFileSet runs it for several files in turn.
    void publish();

    /// The plain-words reason for an errno value, as the messages give it.
    static std::string reasonFor(int error);

    const std::filesystem::path& destination() const { return m_destination; }

    /// Convenience: the whole file in one call.
    static void writeFile(const std::filesystem::path& destination, std::string_view contents, bool overwrite);

private:
    void flushBuffer();
    [[noreturn]] void fail(const std::string& what, int error);
    void discard() noexcept;

    std::filesystem::path m_destination;
    std::filesystem::path m_temporary;
    std::string m_buffer;
    FileSystem* m_fs;
    int m_fd = -1;
    bool m_overwrite = false;
    bool m_finished = false;
    bool m_committed = false;
};

} // namespace motioncuts
