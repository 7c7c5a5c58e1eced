// SPDX-License-Identifier: MIT
#include "ui/views/skeleton_poses.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <string>

namespace motioncuts {

namespace {

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

/// Left-side joints: CMU names them "l..." with a mirror "r..." ("lowerback" has none); BVH
/// exporters say "Left" ("LeftArm", "mixamorig:LeftHand") or end in "_L" ("Hand_L", Bandai).
bool isLeftSide(const Skeleton& skeleton, const std::string& name)
{
    const std::string folded = lower(name);
    if (folded.find("left") != std::string::npos) return true;
    if (folded.size() > 2 && folded.compare(folded.size() - 2, 2, "_l") == 0) return true;
    const std::size_t colon = folded.rfind(':');
    const std::string base = colon == std::string::npos ? folded : folded.substr(colon + 1);
    if (base.size() > 1 && base[0] == 'l') {
        const std::string prefix = colon == std::string::npos ? std::string() : name.substr(0, colon + 1);
        return skeleton.findJoint(prefix + "r" + name.substr(prefix.size() + 1)) >= 0;
    }
    return false;
}

const std::shared_ptr<const Clip>& checked(const std::shared_ptr<const Clip>& clip)
{
    if (!clip)
        throw std::invalid_argument("SkeletonPoses needs a clip");
    return clip;
}

} // namespace

SkeletonPoses::SkeletonPoses(std::shared_ptr<const Clip> clip)
    : m_clip(checked(clip))
    , m_fk(m_clip->skeleton)
{
    // Joints' origins and End Sites: what any hierarchy looks like, drawn parent to child.
    // Only the body, the root and what hangs below it: a fixed joint above the root (a BVH's
    // joint_Root left at the world origin) would draw a line across the room. Parents precede
    // children, so the root is point 0.
    const Skeleton& skeleton = m_clip->skeleton;
    const std::vector<int> allParents = m_fk.drawingParents();
    std::vector<bool> allLeft(allParents.size(), false);
    // A joint's segment runs from its parent, an End Site's from its own joint.
    for (std::size_t j = 0; j < skeleton.joints.size(); ++j)
        allLeft[j] = isLeftSide(skeleton, skeleton.joints[j].name);
    for (std::size_t p = skeleton.joints.size(); p < allParents.size(); ++p)
        allLeft[p] = allLeft[std::size_t(allParents[p])];
    std::vector<int> index(allParents.size(), -1); // each drawing point's index in the body
    for (std::size_t p = 0; p < allParents.size(); ++p) {
        const int parent = allParents[p];
        const bool body = int(p) == skeleton.rootJoint || (parent >= 0 && index[std::size_t(parent)] >= 0);
        if (!body) continue;
        index[p] = int(m_parents.size());
        m_kept.push_back(int(p));
        m_parents.push_back(int(p) == skeleton.rootJoint ? -1 : index[std::size_t(parent)]);
        m_leftSide.push_back(allLeft[p]);
    }
    m_all.resize(allParents.size());
    m_body.resize(m_kept.size());

    const int frames = frameCount();
    if (frames == 0 || m_kept.empty())
        return;
    glm::dvec3 lo(1e30), hi(-1e30);
    const int samples = std::min(frames, kBoundsFrames);
    for (int s = 0; s < samples; ++s) {
        const int row = samples == frames ? s : int((long long)(frames - 1) * s / (samples - 1));
        for (const glm::dvec3& p : pose(row)) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    }
    m_boundsMin = glm::vec3(lo);
    m_boundsMax = glm::vec3(hi);
}

const std::vector<glm::dvec3>& SkeletonPoses::pose(int row) const
{
    if (row != m_cachedRow) {
        m_fk.computeDrawingFrame(m_clip->motion.frame(row), m_clip->motion.anglesInDegrees, m_all);
        for (std::size_t k = 0; k < m_kept.size(); ++k)
            m_body[k] = m_all[std::size_t(m_kept[k])];
        m_cachedRow = row;
    }
    return m_body;
}

glm::vec3 SkeletonPoses::at(int row, int point) const
{
    return glm::vec3(pose(std::clamp(row, 0, frameCount() - 1))[std::size_t(point)]);
}

} // namespace motioncuts
