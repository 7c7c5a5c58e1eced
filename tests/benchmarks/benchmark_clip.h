// SPDX-License-Identifier: MIT
#pragma once

// The real clip the benchmarks run on: 86_01 from MOTIONCUTS_SHARED_DATA_DIR, loaded once.

#include "core/io/clip_loader.h"

#include <filesystem>
#include <optional>
#include <string>

namespace motioncuts::bench {

/// 86_01 with 86.asf, or nullptr when the shared data is absent (benchmarks then report
/// SkipWithError instead of timing nothing).
inline const Clip* clip8601()
{
    static const std::optional<Clip> clip = []() -> std::optional<Clip> {
        const std::string amc = std::string(MOTIONCUTS_SHARED_DATA_DIR) + "/cmu/86/86_01.amc";
        const std::string asf = std::string(MOTIONCUTS_SHARED_DATA_DIR) + "/cmu/86/86.asf";
        if (!std::filesystem::exists(amc) || !std::filesystem::exists(asf))
            return std::nullopt;
        return loadClip(amc, asf);
    }();
    return clip ? &*clip : nullptr;
}

} // namespace motioncuts::bench
