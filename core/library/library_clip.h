// SPDX-License-Identifier: MIT
#pragma once

#include "core/skeleton/clip.h"

#include <filesystem>
#include <string>

namespace motioncuts {

/// One clip found in a library folder (ClipLibrary::scan), before it is read.
struct LibraryClip {
    std::string relativePath; ///< from the library folder, '/'-separated (generic form)
    std::filesystem::path absolutePath; ///< the AMC or BVH file
    std::filesystem::path skeletonPath; ///< an AMC's ASF (findAsfFor); empty for BVH or when none was found
    ClipFormat format = ClipFormat::Acclaim;
    /// Why the clip cannot be read as it stands (an AMC without a findable ASF); empty when
    /// nothing is known to be wrong. Such clips are still listed, so a library shows them.
    std::string error;

    bool operator==(const LibraryClip&) const = default;
};

} // namespace motioncuts
