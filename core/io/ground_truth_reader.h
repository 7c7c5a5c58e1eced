// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/ground_truth.h"

#include <string>
#include <string_view>
#include <vector>

namespace motioncuts {

/// Reads human segmentations (120 fps frame numbers) in the formats of
/// /work/shared/data/cmu/86/groundtruth:
/// - the ACA label table `aca_mocap.txt` ("86 01" header lines, then `label a b c` rows), or
///   its CSV form `trial,row,label,frame_a,frame_b,frame_c`. ACA convention: segment 1 starts at
///   frame 1, segment m ends at b_m, segment m+1 starts at b_m + 1; the last row's b is the
///   frame count. b must increase (ParseError naming the line otherwise). Windows that are not
///   monotone (a > b or c < b in the original) are widened to hold the cut and clamped inside
///   the neighbouring segments, keeping the file's numbers wherever they make sense.
/// - a cut list as the project writes it (writeCutsCsv, writeCutsJson: `segment -o x.csv|x.json`,
///   the editor's export): the CSV `start_frame,end_frame,label` (RFC 4180, read with
///   CsvReader: quoted labels may hold commas, quotes and line breaks), or the JSON object
///   with a `"segments": [{"start_frame", "end_frame", "label"}, ...]` array (other keys are
///   ignored). 1-based inclusive, contiguous rows; labels may be empty; each cut's window is
///   [frame, frame].
/// The format is told by the content: a first line starting with '{' is JSON, a CSV header
/// names its form, anything else is the ACA text table.
/// All problems in a file throw ParseError (path, line, column, message).
class GroundTruthReader {
public:
    /// Every trial of an ACA table (.txt or .csv form), in file order.
    static std::vector<GroundTruth> readTable(const std::string& path);
    /// A cuts CSV (not JSON); the trial is named after the file's stem.
    static GroundTruth readCutsCsv(const std::string& path);
    /// A cut list, CSV or JSON; the trial is named after the file's stem.
    static GroundTruth readCuts(const std::string& path);
    /// Sniffs the format. With several trials picks `trial` ("86_01"; "86 01" also accepted);
    /// an error when `trial` is empty and the file holds several, or when it is not there.
    static GroundTruth read(const std::string& path, const std::string& trial = "");

    /// The same, on text already in memory (`pathForErrors` only names it in messages).
    static std::vector<GroundTruth> parseTable(std::string_view text, const std::string& pathForErrors);
    static GroundTruth parseCutsCsv(std::string_view text, const std::string& pathForErrors,
                                    const std::string& trialName = "");
    static GroundTruth parseCuts(std::string_view text, const std::string& pathForErrors,
                                 const std::string& trialName = "");
    static GroundTruth parse(std::string_view text, const std::string& pathForErrors, const std::string& trial = "");
};

} // namespace motioncuts
