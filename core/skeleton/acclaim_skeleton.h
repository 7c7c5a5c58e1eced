// SPDX-License-Identifier: MIT
#pragma once

#include "core/skeleton/skeleton.h"

#include <string>
#include <vector>

namespace motioncuts {

/// A bone as an Acclaim ASF defines it: `dofs` in file order, the rest in AcclaimBone.
struct AcclaimBoneDefinition {
    std::string name;
    int parent = -1; ///< index into the definitions; -1 only for the root (index 0)
    std::vector<Channel> dofs;
    AcclaimBone bone;
};

/// The neutral Skeleton of an Acclaim skeleton: the one place that knows how an Acclaim bone
/// maps to a Joint. A bone turns at its start (its parent's end) and ends at direction *
/// length, so as a Joint it sits at its parent bone's end; a leaf keeps its own end as End
/// Site; `axis` becomes the rest axes; the `l` dof stretches along the bone's direction.
/// Lengths stay in file units with metresPerUnit = 0.0254 / `:units length` (Acclaim lengths
/// are inches divided by it). `bones` must be in topological order with the root first.
Skeleton skeletonFromAcclaim(std::string name, const AcclaimSkeleton& acclaim, std::vector<AcclaimBoneDefinition> bones);

} // namespace motioncuts
