// SPDX-License-Identifier: MIT
#pragma once

#include "core/progress.h"
#include "core/skeleton/clip.h"
#include "core/skeleton/joint_trajectories.h"
#include "core/skeleton/skeleton.h"

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <span>
#include <vector>

namespace motioncuts {

/// Acclaim forward kinematics (the ASF/AMC spec, as in CMU's amc viewer), double precision.
///
/// For bone b with parent p, local frame C_b (from `axis`, ASF angle unit) and motion
/// rotation M_b (its rotation dofs composed in ASF dof order, the first dof applied first:
/// dofs "rx ry rz" give M = Rz * Ry * Rx on column vectors):
///     L_b = C_b * M_b * C_b^-1,   G_b = G_p * L_b,
///     end_b = end_p + G_b * direction_b * (length_b + l) * metresPerUnit
/// The root uses `:root orientation`/`axis` for C and its RX RY RZ channels (in `order`)
/// for M; its position is (`:root position` + TX TY TZ) * metresPerUnit. Translation dofs
/// of non-root bones are ignored (they do not occur in CMU data).
///
/// `axis` angles are read as rotations about X, Y and Z respectively (Bone::axis.x is the
/// X angle), applied in Bone::axisOrder.
///
/// The object copies what it needs from the skeleton; it holds no reference to it.
class ForwardKinematics {
public:
    /// Precomputes C and C^-1 per bone. Throws std::invalid_argument when bones[0] is not
    /// a root or a parent does not precede its child.
    explicit ForwardKinematics(const Skeleton& skeleton);

    int boneCount() const { return int(m_bones.size()); }
    int channelCount() const { return m_channelCount; }

    /// One frame: `channels` is one Motion row (Skeleton::channelOffsets layout), angles in
    /// degrees when `anglesInDegrees` else radians. Writes each bone's end point in metres
    /// (positions[0]: the root position) and, when `rotations` is not empty, each bone's
    /// world rotation G_b (bone rest frame, i.e. the global frame at rest, -> world).
    /// Spans must hold boneCount() entries; wrong sizes throw std::invalid_argument.
    void computeFrame(std::span<const double> channels, bool anglesInDegrees, std::span<glm::dvec3> positions,
                      std::span<glm::dmat3> rotations = {}) const;

    /// Sine and cosine of each rotation channel of one frame (the angles in radians), written at
    /// the channel's index; other entries are left as they are. With the overload of
    /// computeFrame below, callers that also need these (the joint-angle features) compute
    /// them once. Sizes must match channelCount(): std::invalid_argument otherwise.
    void sinCos(std::span<const double> channels, bool anglesInDegrees, std::span<double> sines,
                std::span<double> cosines) const;

    /// computeFrame from the frame's sinCos() (non-rotation channels are read from `channels`).
    void computeFrame(std::span<const double> channels, std::span<const double> sines, std::span<const double> cosines,
                      std::span<glm::dvec3> positions, std::span<glm::dmat3> rotations = {}) const;

    /// The root's world rotation G_0 from a frame's sinCos() (what computeFrame's rotations[0] holds).
    glm::dmat3 rootRotation(std::span<const double> sines, std::span<const double> cosines) const;

    /// Each bone's local rotation L_b = C_b * M_b * C_b^-1 for one frame (L_0 = G_root).
    /// This is the rotation a BVH joint at the start of bone b carries.
    void computeLocalRotations(std::span<const double> channels, bool anglesInDegrees,
                               std::span<glm::dmat3> localRotations) const;

    /// All frames of `motion`. Reports progress in [0, 1]; throws OperationCancelled when
    /// the callback returns false. Throws std::invalid_argument when the motion's channel
    /// count does not match the skeleton.
    JointTrajectories computeAll(const Motion& motion, const ProgressCallback& progress = {}) const;

    /// Rotation matrix (column vectors) of three elementary rotations by `angles` (radians;
    /// angles.x about X, .y about Y, .z about Z) applied in `order`, first letter first.
    static glm::dmat3 eulerToMatrix(const glm::dvec3& angles, const AxisOrder& order);

    /// Rotation by `radians` about coordinate axis `axis` (0 = X, 1 = Y, 2 = Z).
    static glm::dmat3 axisRotation(int axis, double radians);

private:
    struct BoneData {
        int parent = -1;
        glm::dmat3 c{1.0};
        glm::dmat3 cInverse{1.0};
        glm::dmat3 fromParentAxes{1.0}; ///< C_p^-1 C_b (the root: C_0)
        glm::dvec3 direction{0.0};
        glm::dvec3 localDirection{0.0}; ///< C_b^-1 direction
        double lengthMetres = 0.0;
        std::vector<std::pair<int, int>> rotationDofs; ///< (axis, channel index) in dof order
        int lengthChannel = -1;
        int translationChannels[3] = {-1, -1, -1};
    };

    glm::dmat3 localRotation(const BoneData& bone, std::span<const double> channels, double toRadians) const;
    /// x = x * M_b (the bone's motion rotation), column by column.
    static void applyMotion(const BoneData& bone, std::span<const double> sines, std::span<const double> cosines,
                            glm::dmat3& x);
    void checkChannels(std::span<const double> channels) const;

    std::vector<BoneData> m_bones;
    std::vector<int> m_rotationChannels; ///< every bone's rotation channels, in channel order
    glm::dvec3 m_rootOffsetMetres{0.0};
    double m_metresPerUnit = 1.0;
    int m_channelCount = 0;
};

} // namespace motioncuts
