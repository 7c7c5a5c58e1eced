// SPDX-License-Identifier: MIT
#pragma once

#include "core/engine/segmentation_result.h"
#include "core/io/cut_segment.h"
#include "core/io/cuts_writer.h"

#include <vector>

namespace motioncuts {

/// The result's segments as inclusive source-frame ranges over [firstFrame, lastFrame];
/// each is labelled "behaviour<label>" (segments of one behaviour share it) when `names` is empty, else
/// names[segment index].
std::vector<CutSegment> toCutSegments(const SegmentationResult& result, int firstFrame, int lastFrame,
                                      const std::vector<std::string>& names = {});

/// The parameters as JSON metadata, one entry per field (sigma_seconds derived), in the keys
/// and order every writer uses: method, features, working_fps, sigma_frames, sigma_seconds, k,
/// auto_sigma, auto_k, min_segment_seconds, feature_window_seconds, refine_cuts,
/// behaviours_requested. (memoryBudgetBytes is a limit of the machine, not of the result.)
JsonMetadata describeParams(const SegmentationParams& params);

/// `value` as JSON number text (shortest round-trip form); null when it is not finite.
std::string jsonNumber(double value);

/// Every parameter used (describeParams) and the outcome, as JSON metadata for writeCutsJson.
JsonMetadata describeResult(const SegmentationResult& result, const std::string& clipPath, double sourceFps);

} // namespace motioncuts
