// SPDX-License-Identifier: MIT
#include "core/io/scoped_file_system.h"

namespace motioncuts {

ScopedFileSystem::ScopedFileSystem(FileSystem& fileSystem)
    : m_previous(FileSystem::s_installed.exchange(&fileSystem, std::memory_order_acq_rel))
{
}

ScopedFileSystem::~ScopedFileSystem() { FileSystem::s_installed.store(m_previous, std::memory_order_release); }

} // namespace motioncuts
