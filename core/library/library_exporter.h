// SPDX-License-Identifier: MIT
#pragma once

#include "core/library/library_state.h"
#include "core/progress.h"

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace motioncuts {

/// How LibraryExporter writes a library's segments.
struct LibraryExportOptions {
    enum class Format {
        Source, ///< each clip's own: AMC (with its ASF) for Acclaim clips, BVH for BVH clips
        Amc,    ///< AMC with its ASF; a BVH clip cannot be written so (the export is refused)
        Bvh,
        Both,   ///< AMC + ASF and BVH
    };
    std::filesystem::path outFolder; ///< created when missing
    Format format = Format::Source;
    /// File name of each segment, without extension. Placeholders: {clip} (the clip file's
    /// stem), {index} (segment number from 1, two digits at least), {label} (the behaviour's
    /// name), {start} and {end} (the segment's first and last source frame numbers). The
    /// result is made a safe file name (LibraryExporter::sanitisedFileName).
    std::string nameTemplate = "{clip}_{index}_{label}";
    /// Export only segments with these library-wide labels; unset: every segment.
    std::optional<std::set<int>> behaviours;
    /// Move each export over the floor so the root is at the horizontal origin in the
    /// segment's first frame (recentredMotion); the height is kept.
    bool recentre = false;
    /// Source frames of context written before and after each segment, clamped to the clip.
    int handleFrames = 0;
    /// Resample every export to this rate (interpolatedMotion: linear translations, slerp
    /// rotations); unset: the clip's own rate and frames.
    std::optional<double> fps;
    /// Replace existing files; otherwise an export that would overwrite anything writes nothing.
    bool overwrite = false;
};

/// One written segment: a row of the manifest.
struct LibraryExportEntry {
    std::string clip;           ///< the clip's relative path in the library
    int segment = 0;            ///< 1-based index within the clip
    int startFrame = 0;         ///< the segment, source frame numbers, inclusive
    int endFrame = 0;
    int firstWrittenFrame = 0;  ///< with the handles, source frame numbers, inclusive
    int lastWrittenFrame = 0;
    int label = -1;             ///< library-wide behaviour label; -1 when the clip has none
    std::string labelName;
    std::vector<std::filesystem::path> files; ///< relative to the output folder, motion files first
    double fps = 0.0;           ///< frames per second of the written files
    int frames = 0;             ///< frames in each written file

    bool operator==(const LibraryExportEntry&) const = default;
};

/// Writes segments of every segmented (or hand-edited) clip of a library as motion files,
/// plus one manifest in CSV (manifest.csv) and JSON (manifest.json) listing them. Everything
/// goes through one AtomicFileSet: the whole export appears, or none of it.
class LibraryExporter {
public:
    /// Exports `state` (clips read from state.folder / relativePath, an AMC with the ASF
    /// beside it, at the clip's recorded rate). Reports progress in [0, 1] per segment;
    /// returning false cancels (throws OperationCancelled; nothing is written).
    /// Throws std::invalid_argument for a bad template (unknown placeholder, unclosed brace,
    /// empty name), options (negative handles, fps not positive, AMC of a BVH clip) or cuts
    /// outside their clip, and
    /// std::runtime_error for a clip that changed since it was segmented (frame count), two
    /// segments given the same file name, existing files without `overwrite`, and write errors
    /// (AtomicFileSet's). Clip read errors are ParseError.
    static std::vector<LibraryExportEntry> exportLibrary(const LibraryState& state, const LibraryExportOptions& options,
                                                         const ProgressCallback& progress = {});

    /// The file stem the template gives (before the format's extension), sanitised. Throws
    /// std::invalid_argument for an unknown placeholder ("unknown placeholder {foo} in the
    /// name template; expected {clip}, {index}, {label}, {start} or {end}") or an unclosed '{'.
    static std::string fileStem(const std::string& nameTemplate, const std::string& clip, int index, int segmentCount,
                                const std::string& label, int start, int end);

    /// `name` with the characters file systems refuse or shells and the manifest trip on
    /// replaced by '_': '/', '\', control characters, space, : * ? " < > | , and ; (the
    /// manifest's file separator); leading dots too (no hidden files, no "..").
    static std::string sanitisedFileName(const std::string& name);
};

} // namespace motioncuts
