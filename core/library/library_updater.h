// SPDX-License-Identifier: MIT
#pragma once

#include "core/engine/segmentation_params.h"
#include "core/library/clip_library.h"
#include "core/library/library_state.h"
#include "core/progress.h"
#include "core/segment/behaviour_labels.h"

#include <functional>
#include <string>
#include <vector>

namespace motioncuts {

/// How LibraryUpdater brings a library up to date.
struct LibraryUpdateOptions {
    /// Parameters of every run (automatic sigma/K are resolved per clip by the engine).
    /// Their feature set, working rate and window also give the features behaviours are
    /// grouped on.
    SegmentationParams params;
    /// Grouping of segments into library-wide behaviours (behaviours: 0 = from the data).
    BehaviourLabelParams behaviours;
    int jobs = 1; ///< clips segmented at once (parallelFor)
    /// Reads a clip; default: loadClip(absolutePath) with the ASF beside it. Must be
    /// thread-safe; throws (ParseError, ...) for a clip that cannot be read.
    std::function<Clip(const LibraryClip&)> load;
    /// Told about each clip as it is done: (relative path, outcome, detail). Outcomes:
    /// "segmented", "unchanged", "hand-edited" (kept), "error" (detail: the reason), "removed".
    /// Called from one thread at a time.
    std::function<void(const std::string& clip, const std::string& outcome, const std::string& detail)> report;
    /// Fraction of the clips to segment that are done, in [0, 1], from one thread at a time;
    /// returning false cancels: clips not started are not segmented and update() throws
    /// OperationCancelled (the caller's previous state stays as it was).
    ProgressCallback progress;
};

/// What an update did.
struct LibraryUpdateSummary {
    int segmented = 0; ///< clips segmented by this update
    int unchanged = 0; ///< segmented before, file unchanged: kept
    int handEdited = 0; ///< kept as edited, whatever happened to the file
    int failed = 0;    ///< status Error
    int removed = 0;   ///< in the previous state but no longer in the folder (hand-edited ones are kept)
};

/// Brings a library's state up to date with its folder: segments new clips and clips whose
/// file changed (size or modification time), keeps unchanged results and never replaces a
/// hand-edited one, then groups the segments of all segmented clips into library-wide
/// behaviours (LibraryBehaviours) and rebuilds the behaviour table.
class LibraryUpdater {
public:
    /// `scanned` is the folder as it is now, `previous` the state read from the library file
    /// (empty for a new library). Hand-edited clips keep their labels; behaviours found by the
    /// grouping are numbered after the largest hand-edited label, named "behaviour<label>"
    /// unless the previous table named a hand-edited one. Throws OperationCancelled when
    /// options.progress asks to stop.
    static LibraryState update(const ClipLibrary& scanned, const LibraryState& previous, const LibraryUpdateOptions& options,
                               LibraryUpdateSummary* summary = nullptr);

    /// Size and modification time (ns since the Unix epoch) of `path`; false when it cannot be read.
    static bool fileStamp(const std::filesystem::path& path, std::uintmax_t& size, std::int64_t& modifiedNanoseconds);
};

} // namespace motioncuts
