// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/file_system.h"

namespace motioncuts {

/// Makes every file writer of this process use `fileSystem` while the object lives, and
/// puts back the previous one when destroyed, so an injected fault never outlives the test
/// that installed it. Scopes nest; install and remove them from one thread, before and after
/// the writers they affect run (writers on other threads see the scope, e.g. a batch pool).
/// `fileSystem` is not owned and must outlive the scope.
class ScopedFileSystem {
public:
    explicit ScopedFileSystem(FileSystem& fileSystem);
    ~ScopedFileSystem();

    ScopedFileSystem(const ScopedFileSystem&) = delete;
    ScopedFileSystem& operator=(const ScopedFileSystem&) = delete;

private:
    FileSystem* m_previous;
};

} // namespace motioncuts
