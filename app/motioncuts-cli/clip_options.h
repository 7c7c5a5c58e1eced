// SPDX-License-Identifier: MIT
#pragma once

#include "arguments.h"

#include "core/engine/segmentation_params.h"
#include "core/skeleton/clip.h"

namespace motioncuts::cli {

/// Reads CLIP.amc with --asf and --fps (the clip's capture rate, default 120).
Clip loadClipFrom(const Arguments& args, const std::string& amcPath);

/// --sigma (working frames) or --sigma-seconds, --k, --method, --features, --working-fps,
/// --min-segment (seconds), --auto / --auto-sigma / --auto-k. Defaults: the best measured
/// configuration (exact Ncut on windowed joint-angle features, sigma 150 at 30 fps).
SegmentationParams segmentationParamsFrom(const Arguments& args);

} // namespace motioncuts::cli
