// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string_view>

namespace motioncuts {

/// Per-frame feature sets.
enum class FeatureSet {
    RootDistances, ///< the paper's F^k: distance from the root to every other joint (metres)
    JointAngles,   ///< each joint's local rotation matrix, plus root attitude, height and heading-frame velocities
    Quaternions,   ///< Barbic et al.: each joint's local rotation as a quaternion (4 per joint)
    Windowed,      ///< JointAngles summarised by mean and spread over a ~1 s window (default)
};

std::string_view featureSetName(FeatureSet set); ///< "root-distances", "joint-angles", "quaternions", "windowed"
std::optional<FeatureSet> featureSetFromName(std::string_view name);

} // namespace motioncuts
