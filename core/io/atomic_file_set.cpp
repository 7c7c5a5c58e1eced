// SPDX-License-Identifier: MIT
#include "core/io/atomic_file_set.h"

#include "core/io/atomic_file_writer.h"
#include "core/io/file_system.h"

#include <stdexcept>
#include <string>

namespace motioncuts {

struct AtomicFileSet::Entry {
    std::unique_ptr<AtomicFileWriter> writer;
    /// A second name of the file this export replaces (overwrite only), so a rollback can
    /// put it back; empty when there was none or the file system has no hard links (then a
    /// rollback can only remove the new file).
    std::string backup;
};

AtomicFileSet::AtomicFileSet(bool overwrite)
    : m_overwrite(overwrite)
{
}

AtomicFileSet::~AtomicFileSet()
{
    if (m_committed)
        return;
    // Not committed: the writers' destructors delete their temporaries.
    FileSystem& fs = FileSystem::current();
    for (const Entry& entry : m_entries)
        if (!entry.backup.empty())
            fs.unlink(entry.backup.c_str());
}

void AtomicFileSet::add(const std::filesystem::path& destination, std::string_view contents)
{
    if (m_committed)
        throw std::logic_error("AtomicFileSet::add after commit");
    for (const Entry& entry : m_entries)
        if (entry.writer->destination() == destination)
            throw std::invalid_argument("AtomicFileSet: " + destination.string() + " added twice");
    auto writer = std::make_unique<AtomicFileWriter>(destination, m_overwrite);
    writer->write(contents);
    writer->finish();
    m_entries.push_back({std::move(writer), {}});
}

void AtomicFileSet::commit()
{
    if (m_committed)
        throw std::logic_error("AtomicFileSet::commit twice");
    FileSystem& fs = FileSystem::current();
    size_t published = 0;
    try {
        for (Entry& entry : m_entries) {
            if (m_overwrite) {
                // Keep the file about to be replaced under a second name until the whole set is in.
                const std::filesystem::path& destination = entry.writer->destination();
                const std::string backup
                    = (destination.parent_path() / ("." + destination.filename().string() + ".old")).string();
                fs.unlink(backup.c_str());
                if (fs.link(entry.writer->destination().c_str(), backup.c_str()) == 0)
                    entry.backup = backup;
            }
            entry.writer->publish();
            ++published;
        }
    } catch (...) {
        rollBack(published);
        throw;
    }
    m_committed = true;
    for (const Entry& entry : m_entries)
        if (!entry.backup.empty())
            fs.unlink(entry.backup.c_str());
}

void AtomicFileSet::rollBack(size_t published) noexcept
{
    FileSystem& fs = FileSystem::current();
    for (size_t i = 0; i < m_entries.size(); ++i) {
        Entry& entry = m_entries[i];
        const char* destination = entry.writer->destination().c_str();
        if (!entry.backup.empty()) {
            // Published: the old file comes back; not published: its second name goes.
            if (i < published)
                fs.rename(entry.backup.c_str(), destination);
            else
                fs.unlink(entry.backup.c_str());
            entry.backup.clear();
        } else if (i < published) {
            fs.unlink(destination);
        }
    }
}

std::vector<std::filesystem::path> AtomicFileSet::destinations() const
{
    std::vector<std::filesystem::path> paths;
    for (const Entry& entry : m_entries)
        paths.push_back(entry.writer->destination());
    return paths;
}

} // namespace motioncuts
