// SPDX-License-Identifier: MIT
#pragma once

#include "core/library/library_clip.h"

#include <filesystem>
#include <vector>

namespace motioncuts {

/// The clips of a folder: every .amc (with its ASF) and .bvh below it, recursively.
class ClipLibrary {
public:
    /// Walks `folder` recursively and lists every regular file ending in .amc or .bvh (any
    /// case), sorted by path (element by element, as std::filesystem::path compares). An AMC's skeleton is
    /// findAsfFor's; an AMC without one is listed with LibraryClip::error set. Folders that cannot be read (permission
    /// denied, removed while walking) are skipped; symbolic links to folders are not followed (no cycles). Throws
    /// std::runtime_error when `folder` itself is not a readable folder.
    static ClipLibrary scan(const std::filesystem::path& folder);

    const std::filesystem::path& folder() const { return m_folder; }
    /// Sorted by path.
    const std::vector<LibraryClip>& clips() const { return m_clips; }

private:
    std::filesystem::path m_folder;
    std::vector<LibraryClip> m_clips;
};

} // namespace motioncuts
