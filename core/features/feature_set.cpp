// SPDX-License-Identifier: MIT
#include "core/features/feature_set.h"

#include <array>

namespace motioncuts {

namespace {
constexpr std::array<std::string_view, 4> kNames = {"root-distances", "joint-angles", "quaternions", "windowed"};
}

std::string_view featureSetName(FeatureSet set) { return kNames[static_cast<size_t>(set)]; }

std::optional<FeatureSet> featureSetFromName(std::string_view name)
{
    for (size_t i = 0; i < kNames.size(); ++i)
        if (kNames[i] == name)
            return static_cast<FeatureSet>(i);
    return std::nullopt;
}

} // namespace motioncuts
