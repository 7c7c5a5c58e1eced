// SPDX-License-Identifier: MIT
#pragma once

#include "core/skeleton/channel.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <string>
#include <vector>

namespace motioncuts {

/// Order of the three elementary rotations of an Acclaim `axis`/`order` field, e.g. "XYZ".
/// The first letter is applied first (rightmost matrix), as in the Acclaim spec.
using AxisOrder = std::array<int, 3>; // indices 0=X, 1=Y, 2=Z

/// One bone of an Acclaim skeleton as written in the ASF `:bonedata` section.
/// Lengths are in file length units (see Skeleton::metresPerUnit), angles as in the ASF's
/// `:units angle` (Skeleton::asfAnglesInDegrees).
struct Bone {
    std::string name;              ///< as written in the file (case kept); lookups ignore case
    int id = 0;                    ///< the `id` field (informational)
    int parent = -1;               ///< index into Skeleton::bones; -1 only for the root
    glm::dvec3 direction{0.0};     ///< unit direction in the global (rest) frame
    double length = 0.0;           ///< file length units, >= 0
    glm::dvec3 axis{0.0};          ///< rest-frame orientation angles
    AxisOrder axisOrder{0, 1, 2};  ///< order of the `axis` angles
    std::vector<Channel> dofs;     ///< channels in file order (any subset, any order)
    std::vector<glm::dvec2> limits; ///< one (min, max) per dof when given; may be empty
};

} // namespace motioncuts
