// SPDX-License-Identifier: MIT
#pragma once

#include "core/engine/segmentation_params.h"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace motioncuts {

/// Where a clip of a library stands.
enum class LibraryClipStatus {
    New,        ///< found, not segmented yet
    Segmented,  ///< cuts and labels from a segmentation run (replaced when the clip changes)
    HandEdited, ///< cuts or labels edited by a person: never replaced by a run
    Error,      ///< could not be read or segmented; LibraryClipState::error says why
};

/// "new", "segmented", "hand-edited", "error".
const char* libraryClipStatusName(LibraryClipStatus status);
std::optional<LibraryClipStatus> libraryClipStatusFromName(std::string_view name);

/// What a library knows of one clip.
struct LibraryClipState {
    std::string relativePath;      ///< from the library folder, '/'-separated
    std::uintmax_t fileSize = 0;   ///< bytes of the motion file when it was segmented
    /// Modification time of the motion file when it was segmented, nanoseconds since the Unix
    /// epoch. Size and time together tell a changed clip, whose result is then stale.
    std::int64_t modifiedNanoseconds = 0;
    int frames = 0;                ///< source frames
    int firstFrame = 1;            ///< source frame number of the first frame
    double fps = 0.0;              ///< source frames per second
    std::string skeletonName;      ///< Skeleton::name
    LibraryClipStatus status = LibraryClipStatus::New;
    std::string error;             ///< status Error: the reason
    std::vector<int> cuts;         ///< source frame number of each new segment's first frame, increasing
    std::vector<int> labels;       ///< library-wide behaviour label per segment (cuts.size() + 1), or empty
    std::vector<std::string> names; ///< per-segment name (cuts.size() + 1), or empty
    std::optional<SegmentationParams> params; ///< as used (automatic sigma/K filled in)
    double ncutValue = 0.0;        ///< Ncut of the partition on the graph of `params`

    int segmentCount() const { return int(cuts.size()) + 1; }
    /// Source frame numbers of segment `index`, inclusive.
    int segmentFirstFrame(int index) const { return index == 0 ? firstFrame : cuts[size_t(index - 1)]; }
    int segmentLastFrame(int index) const
    {
        return index + 1 < segmentCount() ? cuts[size_t(index)] - 1 : firstFrame + frames - 1;
    }
    bool operator==(const LibraryClipState&) const = default;
};

/// A library's persisted state (LibraryFile).
struct LibraryState {
    static constexpr int kFormatVersion = 1;
    int formatVersion = kFormatVersion;
    std::string folder;                     ///< the library folder the relative paths start from
    std::vector<LibraryClipState> clips;    ///< sorted by relativePath
    std::map<int, std::string> behaviours;  ///< library-wide label -> behaviour name

    /// The clip at `relativePath`, or nullptr.
    const LibraryClipState* find(const std::string& relativePath) const;
    bool operator==(const LibraryState&) const = default;
};

} // namespace motioncuts
