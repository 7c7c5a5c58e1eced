// SPDX-License-Identifier: MIT
#pragma once

// A FileSystem that fails on purpose, for the fault-injection tests of every writer.

#include "core/io/file_system.h"

#include <cctype>
#include <cerrno>
#include <cstddef>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace motioncuts::test {

/// Fails chosen system calls of the file writers. Install it with ScopedFileSystem:
///
///     FaultyFileSystem faults({{FaultyFileSystem::Step::Write, ENOSPC}});
///     ScopedFileSystem scope(faults);
///
/// Thread-safe (a batch writes from a pool). injected() tells whether a fault fired, so a
/// test never passes because its fault missed.
class FaultyFileSystem : public FileSystem {
public:
    enum class Step {
        Open,    ///< creating the temporary (mkstemp)
        Write,   ///< write(2) into a temporary
        Fsync,   ///< fsync of a temporary
        Close,   ///< close of a temporary
        Rename,  ///< publishing a temporary: rename(2) or link(2) from it
    };
    struct Fault {
        Fault(Step step_, int error_, int call_ = 1, bool sticky_ = false, bool shortWrite_ = false,
              std::string pathContains_ = {})
            : step(step_), error(error_), call(call_), sticky(sticky_), shortWrite(shortWrite_),
              pathContains(std::move(pathContains_))
        {
        }
        Step step;
        int error;                 ///< errno of the failing call; 0 with shortWrite: only short
        int call;                  ///< fail the call-th matching call (1-based)...
        bool sticky;               ///< ...and every matching call after it (a disk that stays full)
        bool shortWrite;           ///< Write: the call-th write stores half its bytes and succeeds
        std::string pathContains;  ///< only files whose temporary's name holds this; empty: any
    };

    /// One row of the fault matrix every writer is run through.
    struct Case {
        std::string name;           ///< for test output, e.g. "write2-ENOSPC"
        std::vector<Fault> faults;
        std::string reason;         ///< what the message must say
    };
    /// Every failing fault: at open, at the first and at a later write, a short write into
    /// a full disk, at fsync, at close, at rename; ENOSPC, EACCES, EROFS, EIO. `laterWrite` > 1
    /// adds a fault at that write call, for writers that stream (a whole file handed over at
    /// once is one write call).
    static std::vector<Case> everyFault(int laterWrite = 0)
    {
        using S = Step;
        std::vector<Case> cases{
            {"open-ENOSPC", {{S::Open, ENOSPC}}, "the disk is full"},
            {"open-EACCES", {{S::Open, EACCES}}, "permission denied"},
            {"open-EROFS", {{S::Open, EROFS}}, "read-only file system"},
            {"write1-ENOSPC", {{S::Write, ENOSPC, 1, true}}, "the disk is full"},
            {"short-write-then-ENOSPC", {{S::Write, ENOSPC, 1, true, true}}, "the disk is full"},
            {"write1-EIO", {{S::Write, EIO}}, "input/output error"},
            {"fsync-ENOSPC", {{S::Fsync, ENOSPC}}, "the disk is full"},
            {"fsync-EIO", {{S::Fsync, EIO}}, "input/output error"},
            {"close-ENOSPC", {{S::Close, ENOSPC}}, "the disk is full"},
            {"rename-EACCES", {{S::Rename, EACCES}}, "permission denied"},
            {"rename-EROFS", {{S::Rename, EROFS}}, "read-only file system"},
        };
        if (laterWrite > 1)
            cases.push_back({"write" + std::to_string(laterWrite) + "-ENOSPC", {{S::Write, ENOSPC, laterWrite, true}},
                             "the disk is full"});
        return cases;
    }

    explicit FaultyFileSystem(std::vector<Fault> faults)
        : m_faults(std::move(faults))
        , m_counts(m_faults.size(), 0)
    {
    }

    /// How many calls failed (or were cut short) on purpose.
    int injected() const
    {
        std::lock_guard lock(m_mutex);
        return m_injected;
    }
    /// Temporaries created and not yet renamed or removed (none may be left after a failure).
    std::set<std::string> liveTemporaries() const
    {
        std::lock_guard lock(m_mutex);
        return m_temporaries;
    }

    int mkstemp(char* pattern) override
    {
        if (const Fault* f = fire(Step::Open, pattern)) {
            errno = f->error;
            return -1;
        }
        const int fd = FileSystem::mkstemp(pattern);
        if (fd >= 0) {
            std::lock_guard lock(m_mutex);
            m_paths[fd] = pattern;
            m_temporaries.insert(pattern);
        }
        return fd;
    }
    ssize_t write(int fd, const void* data, std::size_t size) override
    {
        bool first = false;
        if (const Fault* f = fire(Step::Write, pathOf(fd), &first)) {
            // A short write first, like a disk that fills up in the middle of a call.
            if (f->shortWrite && first)
                return FileSystem::write(fd, data, size > 1 ? size / 2 : size);
            if (f->error) {
                errno = f->error;
                return -1;
            }
        }
        return FileSystem::write(fd, data, size);
    }
    int fsync(int fd) override { return failOr(Step::Fsync, pathOf(fd), [&] { return FileSystem::fsync(fd); }); }
    int close(int fd) override
    {
        const std::string path = pathOf(fd);
        {
            std::lock_guard lock(m_mutex);
            m_paths.erase(fd);
        }
        // A failing close still closes the descriptor, as close(2) does on Linux.
        const int result = FileSystem::close(fd);
        if (const Fault* f = fire(Step::Close, path)) {
            errno = f->error;
            return -1;
        }
        return result;
    }
    int rename(const char* from, const char* to) override
    {
        const int result = failOr(Step::Rename, publishing(from), [&] { return FileSystem::rename(from, to); });
        if (result == 0)
            forget(from);
        return result;
    }
    int link(const char* from, const char* to) override
    {
        return failOr(Step::Rename, publishing(from), [&] { return FileSystem::link(from, to); });
    }
    int unlink(const char* path) override
    {
        const int result = FileSystem::unlink(path);
        if (result == 0)
            forget(path);
        return result;
    }

private:
    /// The matching fault for this call, counted; null when the call goes through.
    const Fault* fire(Step step, const std::string& path, bool* first = nullptr)
    {
        if (path.empty())
            return nullptr; // not one of the writers' temporaries (a backup, a rollback)
        const std::string name = path.substr(path.find_last_of('/') + 1);
        std::lock_guard lock(m_mutex);
        for (size_t i = 0; i < m_faults.size(); ++i) {
            const Fault& f = m_faults[i];
            if (f.step != step || (!f.pathContains.empty() && name.find(f.pathContains) == std::string::npos))
                continue;
            const int n = ++m_counts[i];
            if (n == f.call || (f.sticky && n > f.call)) {
                ++m_injected;
                if (first)
                    *first = n == f.call;
                return &f;
            }
        }
        return nullptr;
    }
    template <typename Call>
    int failOr(Step step, const std::string& path, Call call)
    {
        if (const Fault* f = fire(step, path)) {
            errno = f->error;
            return -1;
        }
        return call();
    }
    std::string pathOf(int fd) const
    {
        std::lock_guard lock(m_mutex);
        const auto it = m_paths.find(fd);
        return it == m_paths.end() ? std::string() : it->second;
    }
    /// `from` when it is one of the writers' temporaries, else empty (rename of a backup).
    std::string publishing(const char* from) const
    {
        std::lock_guard lock(m_mutex);
        return m_temporaries.count(from) ? std::string(from) : std::string();
    }
    void forget(const char* path)
    {
        std::lock_guard lock(m_mutex);
        m_temporaries.erase(path);
    }

    std::vector<Fault> m_faults;
    std::vector<int> m_counts;
    std::map<int, std::string> m_paths;
    std::set<std::string> m_temporaries;
    int m_injected = 0;
    mutable std::mutex m_mutex;
};

/// A gtest parameter name for fault case `fault` of everyFault(), new file or overwrite,
/// after `prefix` (e.g. a writer's name): letters, digits and underscores only.
inline std::string faultCaseName(std::size_t fault, bool overwrite, const std::string& prefix = {})
{
    std::string name = (prefix.empty() ? std::string() : prefix + "_") + FaultyFileSystem::everyFault()[fault].name
        + (overwrite ? "_Overwrite" : "_New");
    for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch)))
            ch = '_';
    return name;
}

} // namespace motioncuts::test
