// SPDX-License-Identifier: MIT
#pragma once

#include "core/skeleton/channel.h"

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace motioncuts {

/// Order of three elementary rotations, e.g. Acclaim's "XYZ": indices 0=X, 1=Y, 2=Z, the
/// first applied first (rightmost matrix).
using AxisOrder = std::array<int, 3>;

/// What an Acclaim ASF says of a bone beyond the neutral model, kept so that an ASF written
/// back is the one read. Lengths in file units, angles in the ASF's angle unit.
struct AcclaimBone {
    int id = 0;
    glm::dvec3 direction{0.0};      ///< unit direction in the global (rest) frame
    double length = 0.0;            ///< >= 0
    glm::dvec3 axis{0.0};           ///< rest-frame orientation angles
    AxisOrder axisOrder{0, 1, 2};   ///< order of the `axis` angles
    std::vector<glm::dvec2> limits; ///< one (min, max) per dof when given; may be empty
};

/// One joint of a skeleton, whatever file it came from. A joint sits at its parent's origin
/// plus `offset` (turned by the parent's world rotation) and turns the segments below it by
/// the rotation its channels describe. Positions are in file length units
/// (Skeleton::metresPerUnit converts them); angles as in the motion (Motion::anglesInDegrees).
///
/// Rest pose convention: every joint's rest frame is the global frame, as in BVH and in an
/// Acclaim rest pose. `restAxes` (Acclaim's `axis`, identity for BVH) are the axes the
/// rotation channels turn about: the joint's local rotation is L = C * M * C^-1 for the
/// rotation M its channels compose, and its world rotation G = G_parent * L.
struct Joint {
    std::string name;                ///< as written (spaces, colons kept); lookups ignore case
    int parent = -1;                 ///< index into Skeleton::joints; -1 only for joints[0]
    glm::dvec3 offset{0.0};          ///< rest position relative to the parent's origin
    glm::dmat3 restAxes{1.0};        ///< C
    std::vector<Channel> channels;   ///< layout of this joint's values in a motion row
    /// Which listed rotation acts first: Acclaim dofs "rx ry rz" compose M = Rz Ry Rx (the first
    /// listed first); BVH "Zrotation Xrotation Yrotation" composes M = Rz Rx Ry (the last first).
    bool firstListedRotationFirst = true;
    /// A position channel gives the joint's place relative to its parent in place of `offset`
    /// along that axis (BVH, where exporters write the offset again as the value); false: it
    /// is added to the offset (Acclaim `:root position` + TX TY TZ).
    bool translationReplacesOffset = false;
    std::optional<glm::dvec3> endSite; ///< a leaf's segment end relative to its origin (BVH End Site)
    /// The Acclaim `l` channel lengthens the segment below this joint along this unit axis.
    glm::dvec3 stretchAxis{0.0};
    std::optional<AcclaimBone> acclaim; ///< set by the ASF reader only
};

} // namespace motioncuts
