// SPDX-License-Identifier: MIT
#pragma once

#include "core/skeleton/clip.h"
#include "core/skeleton/forward_kinematics.h"

#include <glm/vec3.hpp>

#include <memory>
#include <vector>

namespace motioncuts {

/// What SkeletonGlWidget draws of a clip: the body's points (joints' origins and End Sites,
/// without fixed joints above the root) at any frame, computed when a frame is first asked
/// for. One frame's forward kinematics takes microseconds, while holding every frame would
/// cost ~400 MB and seconds on the GUI thread for an hour at 120 fps. Not thread-safe: the
/// last frame computed is cached (the widget asks for one frame many times per paint).
class SkeletonPoses {
public:
    /// Frames up to this many are all visited for the bounds; longer clips are sampled evenly.
    /// The bounds are made on the GUI thread when a clip opens, at ~4 us a frame: 10,000
    /// frames stalled it 42-52 ms on an hour of capture, 2,000 take a fifth of that, and the
    /// grid and floor they place do not need every frame (one every 2.3 at 86_01's 4,579).
    static constexpr int kBoundsFrames = 2000;

    /// Throws std::invalid_argument on a null clip or a skeleton ForwardKinematics refuses.
    explicit SkeletonPoses(std::shared_ptr<const Clip> clip);

    int frameCount() const { return m_clip->motion.frameCount(); }
    int pointCount() const { return int(m_parents.size()); }
    int firstFrame() const { return m_clip->motion.firstFrame; }
    double fps() const { return m_clip->motion.fps; }
    /// Each point's parent point, -1 for point 0 (the root, which the camera follows).
    const std::vector<int>& parents() const { return m_parents; }
    /// Points on the body's left (by name), drawn darker so the figure reads in 3D.
    const std::vector<bool>& leftSide() const { return m_leftSide; }
    /// Point `point` at row `row` (source frame firstFrame() + row), metres, Y up.
    glm::vec3 at(int row, int point) const;
    /// Lowest and highest coordinates any point reaches (sampled on long clips).
    glm::vec3 boundsMin() const { return m_boundsMin; }
    glm::vec3 boundsMax() const { return m_boundsMax; }

private:
    const std::vector<glm::dvec3>& pose(int row) const;

    std::shared_ptr<const Clip> m_clip;
    ForwardKinematics m_fk;
    std::vector<int> m_kept; ///< for each point of the body, its index among the drawing points
    std::vector<int> m_parents;
    std::vector<bool> m_leftSide;
    glm::vec3 m_boundsMin{-1.0f}, m_boundsMax{1.0f};
    mutable int m_cachedRow = -1;
    mutable std::vector<glm::dvec3> m_all; ///< every drawing point of m_cachedRow
    mutable std::vector<glm::dvec3> m_body; ///< the body's points of m_cachedRow
};

} // namespace motioncuts
