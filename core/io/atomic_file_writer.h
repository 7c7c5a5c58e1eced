// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace motioncuts {

/// Writes one file so that readers only ever see the old file or the complete new one:
/// the data goes to a temporary file in the destination folder, is flushed to disk
/// (fsync) and then renamed over the destination by commit().
///
/// Every failure (missing or read-only folder, full disk, a destination that already
/// exists without `overwrite`) throws std::runtime_error naming the destination path, and
/// leaves no temporary or half-written file behind. Destroying the writer without
/// commit() discards the temporary file.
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

    /// Flushes, fsyncs, closes and renames the temporary file onto the destination.
    void commit();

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
    int m_fd = -1;
    bool m_overwrite = false;
    bool m_committed = false;
};

} // namespace motioncuts
