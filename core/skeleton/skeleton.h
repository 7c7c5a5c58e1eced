// SPDX-License-Identifier: MIT
#pragma once

#include "core/skeleton/bone.h"

#include <string>
#include <string_view>
#include <vector>

namespace motioncuts {

/// An Acclaim skeleton (ASF). bones[0] is always the root; every other bone's parent has a
/// smaller index (topological order), so a single forward pass visits parents first.
struct Skeleton {
    std::string version;
    std::string name;
    std::string documentation;
    double mass = 1.0;
    double lengthScale = 1.0;        ///< the ASF `:units length` value (CMU: 0.45)
    bool asfAnglesInDegrees = true;  ///< the ASF `:units angle` value

    std::vector<Bone> bones;         ///< bones[0] is the root (its dofs are the root `order`)
    glm::dvec3 rootPosition{0.0};    ///< `:root position`, file length units
    glm::dvec3 rootOrientation{0.0}; ///< `:root orientation`, ASF angle unit
    AxisOrder rootAxisOrder{0, 1, 2}; ///< `:root axis`

    /// Metres per file length unit. Acclaim lengths are inches divided by `length`
    /// (CMU: 0.0254 / 0.45); files without `:units length` give inches.
    double metresPerUnit() const { return 0.0254 / lengthScale; }

    /// Index of the bone named `name` (case-insensitive), or -1.
    int findBone(std::string_view name) const;

    /// Total number of channels in one AMC frame (sum of dofs of all bones, root included).
    int channelCount() const;

    /// Offset of each bone's first channel within a frame, in bone order; size bones.size()+1
    /// (the last entry is channelCount()).
    std::vector<int> channelOffsets() const;
};

} // namespace motioncuts
