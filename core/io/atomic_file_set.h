// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <memory>
#include <string_view>
#include <vector>

namespace motioncuts {

class AtomicFileWriter;

/// Writes several files as one export, all or nothing: add() writes each file completely
/// under a temporary name beside its destination (AtomicFileWriter, fsynced), commit() then
/// renames them onto their destinations in turn. When any step fails, the files this set
/// already renamed are removed again (a file it replaced is put back) and every temporary is
/// deleted, so the destinations hold either the whole export or what they held before.
/// A process killed between two renames may leave some of the files, each complete, never a
/// partial one. Errors throw std::runtime_error naming the file and the reason
/// (AtomicFileWriter's messages); destroying the set without commit() writes nothing.
class AtomicFileSet {
public:
    /// `overwrite`: replace existing destinations; otherwise add() refuses one that exists
    /// ("... exists; pass --force to overwrite") before anything is visible.
    explicit AtomicFileSet(bool overwrite);
    ~AtomicFileSet();

    AtomicFileSet(const AtomicFileSet&) = delete;
    AtomicFileSet& operator=(const AtomicFileSet&) = delete;

    /// Writes `contents` for `destination` (under a temporary name until commit()). Throws
    /// std::invalid_argument when the set already holds that destination.
    void add(const std::filesystem::path& destination, std::string_view contents);

    /// Renames every file onto its destination, in the order they were added.
    void commit();

    /// The destinations added so far, in order.
    std::vector<std::filesystem::path> destinations() const;

private:
    void rollBack(size_t published) noexcept;

    struct Entry;
    std::vector<Entry> m_entries;
    bool m_overwrite;
    bool m_committed = false;
};

} // namespace motioncuts
