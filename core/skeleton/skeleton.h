// SPDX-License-Identifier: MIT
#pragma once

#include "core/skeleton/joint.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace motioncuts {

/// The axis a skeleton's world stands on. Forward kinematics turns Z-up data to Y up, so
/// everything downstream (features, the viewer) sees Y up.
enum class UpAxis { Y, Z };

/// What an Acclaim ASF says of the whole skeleton beyond the neutral model (for ASF export).
struct AcclaimSkeleton {
    std::string version;
    std::string documentation;
    double mass = 1.0;
    double lengthScale = 1.0;          ///< the ASF `:units length` value (CMU: 0.45)
    bool anglesInDegrees = true;       ///< the ASF `:units angle` value
    glm::dvec3 rootPosition{0.0};      ///< `:root position`, file length units
    glm::dvec3 rootOrientation{0.0};   ///< `:root orientation`, ASF angle unit
    AxisOrder rootAxisOrder{0, 1, 2};  ///< `:root axis`
};

/// A skeleton in the format-neutral model every reader produces and everything downstream
/// (forward kinematics, features, export, the viewer) reads. joints[0] is the top of the
/// hierarchy; every other joint's parent has a smaller index (topological order), so a single
/// forward pass visits parents first.
struct Skeleton {
    std::string name;
    std::vector<Joint> joints;
    double metresPerUnit = 1.0; ///< metres per file length unit
    UpAxis up = UpAxis::Y;
    /// The clip's root: the topmost joint whose channels move (BVH files often carry a fixed
    /// top joint above the hips). Its origin and heading anchor the features.
    int rootJoint = 0;
    std::optional<AcclaimSkeleton> acclaim; ///< set by the ASF reader only

    /// Index of the joint named `name` (case-insensitive), or -1.
    int findJoint(std::string_view name) const;

    /// Total number of channels in one motion row.
    int channelCount() const;

    /// Offset of each joint's first channel within a row, in joint order; size joints.size()+1
    /// (the last entry is channelCount()).
    std::vector<int> channelOffsets() const;

    /// True when `joint` is rootJoint or one of its ancestors (their rotations are the root's
    /// attitude, not a pose of the body).
    bool isRootChain(int joint) const;

    /// Number of end sites (joints with Joint::endSite).
    int endSiteCount() const;
};

} // namespace motioncuts
