// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/write_options.h"
#include "core/library/library_state.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace motioncuts {

/// The library file (.mclib): a LibraryState as JSON,
///
///     {"format": "motioncuts-library", "version": 1, "folder": "...",
///      "behaviours": [{"label": 0, "name": "walk"}, ...],
///      "clips": [{"path": "86_01.amc", "size": 123, "modified_ns": 1700000000000000000,
///                 "frames": 10000, "first_frame": 1, "fps": 120, "skeleton": "86",
///                 "status": "segmented", "error": "", "cuts": [...], "labels": [...],
///                 "names": [...], "params": {...describeParams...}, "ncut": 0.12}, ...]}
///
/// Parameters use describeParams' keys, so they read like the `segment` and `batch` JSON.
class LibraryFile {
public:
    /// The file's text (indented JSON, names kept byte for byte where UTF-8).
    static std::string format(const LibraryState& state);

    /// Writes format(state) through AtomicFileWriter: readers see the old file or the new one.
    static void write(const std::filesystem::path& path, const LibraryState& state, const WriteOptions& options = {});

    /// Reads a library file. Throws ParseError naming the file, the line and column of the
    /// offending value and what was expected (invalid JSON, a missing or mistyped field, an
    /// unknown status, cuts that do not increase, labels or names whose count is not the
    /// number of segments, a newer format version).
    static LibraryState read(const std::filesystem::path& path);

    /// read() of text already in memory; `pathForErrors` names it in messages.
    static LibraryState parse(std::string_view text, const std::string& pathForErrors);
};

} // namespace motioncuts
