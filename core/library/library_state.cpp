// SPDX-License-Identifier: MIT
#include "core/library/library_state.h"

#include <algorithm>

namespace motioncuts {

const char* libraryClipStatusName(LibraryClipStatus status)
{
    switch (status) {
    case LibraryClipStatus::New:
        return "new";
    case LibraryClipStatus::Segmented:
        return "segmented";
    case LibraryClipStatus::HandEdited:
        return "hand-edited";
    case LibraryClipStatus::Error:
        return "error";
    }
    return "error";
}

std::optional<LibraryClipStatus> libraryClipStatusFromName(std::string_view name)
{
    for (LibraryClipStatus status : {LibraryClipStatus::New, LibraryClipStatus::Segmented, LibraryClipStatus::HandEdited,
                                     LibraryClipStatus::Error})
        if (name == libraryClipStatusName(status))
            return status;
    return std::nullopt;
}

const LibraryClipState* LibraryState::find(const std::string& relativePath) const
{
    const auto it = std::find_if(clips.begin(), clips.end(),
                                 [&](const LibraryClipState& clip) { return clip.relativePath == relativePath; });
    return it == clips.end() ? nullptr : &*it;
}

} // namespace motioncuts
