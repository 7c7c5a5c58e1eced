// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/cut_segment.h"
#include "core/io/write_options.h"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace motioncuts {

/// Writers for segmentations; all go through AtomicFileWriter (see WriteOptions).
/// Segments are in source frame numbers, 1-based and inclusive (CutSegment).

/// CSV with the header `start_frame,end_frame,label` and one row per segment: the plain
/// ground-truth format, RFC 4180 via CsvWriter (labels holding a comma, quote, line break or
/// leading/trailing blank are quoted). Labels' bytes are kept as they are, UTF-8 or not;
/// GroundTruthReader reads the file back to the same segments.
void writeCutsCsv(const std::filesystem::path& path, const std::vector<CutSegment>& segments,
                  const WriteOptions& options = {});
/// The text writeCutsCsv writes (for an AtomicFileSet).
std::string formatCutsCsv(const std::vector<CutSegment>& segments);

/// (key, value) pairs for writeCutsJson: `value` must already be valid JSON text
/// (e.g. `"0.5"`, `"\"spectral\""`, `"[1,2]"`); keys are escaped by the writer.
using JsonMetadata = std::vector<std::pair<std::string, std::string>>;

/// A JSON object holding the metadata entries in order, then
/// `"segments": [{"start_frame": .., "end_frame": .., "label": ".."}, ...]`. Always valid
/// JSON: bytes of labels or keys that are not UTF-8 become U+FFFD. Throws
/// std::invalid_argument when a metadata value is not JSON text.
void writeCutsJson(const std::filesystem::path& path, const std::vector<CutSegment>& segments,
                   const JsonMetadata& metadata, const WriteOptions& options = {});
/// The text writeCutsJson writes.
std::string formatCutsJson(const std::vector<CutSegment>& segments, const JsonMetadata& metadata);

/// Audacity label track: `start<TAB>end<TAB>label` in seconds. Frame f (1-based, at `fps`
/// frames per second) spans [(f - originFrame) / fps, (f - originFrame + 1) / fps).
void writeAudacityLabels(const std::filesystem::path& path, const std::vector<CutSegment>& segments, double fps,
                         const WriteOptions& options = {}, int originFrame = 1);
/// The text writeAudacityLabels writes.
std::string formatAudacityLabels(const std::vector<CutSegment>& segments, double fps, int originFrame = 1);

/// JSON string literal (with quotes) for `text`, with bytes that are not UTF-8 replaced by
/// U+FFFD; exposed for callers building metadata.
std::string jsonQuoted(const std::string& text);

} // namespace motioncuts
