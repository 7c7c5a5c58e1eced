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

/// Forward kinematics of the format-neutral skeleton (Joint), double precision: one code path
/// for ASF/AMC and BVH clips.
///
/// For joint j with parent p, rest axes C_j and channel rotation M_j (its rotation channels
/// composed in Joint::firstListedRotationFirst order):
///     L_j = C_j M_j C_j^-1,   G_j = G_p L_j,
///     origin_j = origin_p + G_p (offset_j + t_j + l_p stretch_p),
///     tip_j = origin_j + G_j (segment end_j + l_j stretch_j)
/// where t_j are the joint's translation channels (in place of the offset's components when
/// Joint::translationReplacesOffset), l the Acclaim stretch channel, and the
/// segment end is the joint's End Site or else its first child's offset (an Acclaim bone's
/// end). The top joint's origin is offset_0 + t_0. Lengths are scaled by
/// Skeleton::metresPerUnit; a Z-up skeleton is turned to Y up.
///
/// "Points" are the tips: for an Acclaim skeleton the bones' end points, for a BVH one the
/// end of each joint's first segment. The origins (where each joint turns) are what a viewer
/// draws; Skeleton::rootJoint's origin is the clip's root position.
///
/// The object copies what it needs from the skeleton; it holds no reference to it.
class ForwardKinematics {
public:
    /// Throws std::invalid_argument when joints[0] has a parent, a parent does not precede its
    /// child, or the length unit is not positive.
    explicit ForwardKinematics(const Skeleton& skeleton);

    int jointCount() const { return int(m_joints.size()); }
    int channelCount() const { return m_channelCount; }
    int rootJoint() const { return m_rootJoint; }

    /// One frame: `channels` is one Motion row (Skeleton::channelOffsets layout), angles in
    /// degrees when `anglesInDegrees` else radians. Writes each joint's tip in metres and, when
    /// given, each joint's world rotation G_j (rest frame -> world) and origin.
    /// Spans must hold jointCount() entries; wrong sizes throw std::invalid_argument.
    void computeFrame(std::span<const double> channels, bool anglesInDegrees, std::span<glm::dvec3> tips,
                      std::span<glm::dmat3> rotations = {}, std::span<glm::dvec3> origins = {}) const;

    /// Sine and cosine of each rotation channel of one frame (the angles in radians), written at
    /// the channel's index; other entries are left as they are. With the overload of
    /// computeFrame below, callers that also need these (the joint-angle features) compute
    /// them once. Sizes must match channelCount(): std::invalid_argument otherwise.
    void sinCos(std::span<const double> channels, bool anglesInDegrees, std::span<double> sines,
                std::span<double> cosines) const;

    /// computeFrame from the frame's sinCos() (non-rotation channels are read from `channels`).
    void computeFrame(std::span<const double> channels, std::span<const double> sines, std::span<const double> cosines,
                      std::span<glm::dvec3> tips, std::span<glm::dmat3> rotations = {},
                      std::span<glm::dvec3> origins = {}) const;

    /// The root joint's world rotation from a frame's sinCos() (what computeFrame's
    /// rotations[rootJoint()] holds).
    glm::dmat3 rootRotation(std::span<const double> sines, std::span<const double> cosines) const;

    /// Each joint's local rotation L_j = C_j M_j C_j^-1 for one frame; for joints[0] the up-axis
    /// turn is included (L_0 = G_0). This is the rotation a BVH joint carries.
    void computeLocalRotations(std::span<const double> channels, bool anglesInDegrees,
                               std::span<glm::dmat3> localRotations) const;

    /// Tips of all frames of `motion`. Reports progress in [0, 1]; throws OperationCancelled
    /// when the callback returns false; std::invalid_argument when the motion's channel count
    /// does not match the skeleton.
    JointTrajectories computeAll(const Motion& motion, const ProgressCallback& progress = {}) const;

    /// What a viewer draws, all frames: the joints' origins followed by one point per End Site
    /// (in joint order). drawingParents() gives each point's parent point (-1 for joints[0]).
    JointTrajectories computeDrawing(const Motion& motion) const;
    std::vector<int> drawingParents() const;
    int drawingPointCount() const { return int(m_joints.size() + m_endSites.size()); }
    /// computeDrawing for one Motion row: `points` must hold drawingPointCount() entries
    /// (std::invalid_argument otherwise). A viewer that shows one frame at a time calls this
    /// instead of holding every frame (an hour at 120 fps would be ~400 MB of points).
    void computeDrawingFrame(std::span<const double> channels, bool anglesInDegrees, std::span<glm::dvec3> points) const;

    /// Rotation matrix (column vectors) of three elementary rotations by `angles` (radians;
    /// angles.x about X, .y about Y, .z about Z) applied in `order`, first letter first.
    static glm::dmat3 eulerToMatrix(const glm::dvec3& angles, const AxisOrder& order);

    /// Rotation by `radians` about coordinate axis `axis` (0 = X, 1 = Y, 2 = Z).
    static glm::dmat3 axisRotation(int axis, double radians);

    /// The world turn that makes `up` the Y axis (identity for Y up).
    static glm::dmat3 upToY(UpAxis up);

private:
    struct JointData {
        int parent = -1;
        glm::dmat3 cInverse{1.0};
        glm::dmat3 fromParentAxes{1.0}; ///< C_p^-1 C_j (joints[0]: U C_0, U the up turn)
        glm::dvec3 localOffset{0.0};    ///< C_p^-1 offset_j, metres (joints[0]: U offset_0)
        glm::dvec3 offset{0.0};         ///< offset_j, metres (for channels that replace it)
        glm::dvec3 localTip{0.0};       ///< C_j^-1 segment end, metres
        glm::dvec3 localStretch{0.0};   ///< C_j^-1 stretch axis (for the `l` channel)
        glm::dvec3 parentStretch{0.0};  ///< C_p^-1 stretch axis of the parent
        std::vector<std::pair<int, int>> rotationDofs; ///< (axis, channel index), first applied first
        int lengthChannel = -1;
        int parentLengthChannel = -1;
        int translationChannels[3] = {-1, -1, -1};
        bool translates = false;
        bool translationReplacesOffset = false;
    };

    glm::dmat3 localRotation(const JointData& joint, std::span<const double> channels, double toRadians) const;
    /// x = x * M_j (the joint's channel rotation), column by column.
    static void applyMotion(const JointData& joint, std::span<const double> sines, std::span<const double> cosines,
                            glm::dmat3& x);
    void checkChannels(std::span<const double> channels) const;

    std::vector<JointData> m_joints;
    std::vector<glm::dmat3> m_c;          ///< C_j per joint
    std::vector<int> m_rotationChannels;  ///< every joint's rotation channels, in channel order
    std::vector<int> m_rootChain;         ///< joints[0] .. rootJoint
    std::vector<int> m_endSiteJoints;     ///< joints with an End Site, in joint order
    std::vector<glm::dvec3> m_endSites;   ///< C_j^-1 End Site, metres
    glm::dmat3 m_up{1.0};
    bool m_turnUp = false;
    double m_metresPerUnit = 1.0;
    int m_channelCount = 0;
    int m_rootJoint = 0;
};

} // namespace motioncuts
