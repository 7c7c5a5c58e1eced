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

/// Every parameter used and the outcome, as JSON metadata for writeCutsJson.
JsonMetadata describeResult(const SegmentationResult& result, const std::string& clipPath, double sourceFps);

} // namespace motioncuts
