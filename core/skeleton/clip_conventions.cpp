// SPDX-License-Identifier: MIT
#include "core/skeleton/clip_conventions.h"

#include "core/skeleton/forward_kinematics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace motioncuts {

namespace {

constexpr int kSampledFrames = 200;
constexpr double kPersonMetres = 1.7;

/// Per sampled frame, the extent of the body (the origins and End Sites of Skeleton::rootJoint
/// and the joints below it) along Y and along Z of the file's own axes, in file units.
std::array<std::vector<double>, 2> extents(const Skeleton& skeleton, const Motion& motion)
{
    std::array<std::vector<double>, 2> out;
    const int frames = motion.frameCount();
    if (frames == 0 || skeleton.joints.empty() || motion.channelCount != skeleton.channelCount())
        return out;
    Skeleton unitLess = skeleton;
    unitLess.metresPerUnit = 1.0;
    unitLess.up = UpAxis::Y; // measure in the file's axes
    const ForwardKinematics fk(unitLess);
    Motion sample;
    sample.channelCount = motion.channelCount;
    sample.anglesInDegrees = motion.anglesInDegrees;
    const int step = (frames + kSampledFrames - 1) / kSampledFrames; // at most kSampledFrames
    for (int f = 0; f < frames; f += step)
        sample.values.insert(sample.values.end(), motion.frame(f).begin(), motion.frame(f).end());
    const JointTrajectories points = fk.computeDrawing(sample);
    // Only the body: the root and what hangs below it. A fixed joint above the root (Bandai's
    // joint_Root at the world origin) is no part of the figure's height.
    const std::vector<int> parents = fk.drawingParents();
    std::vector<char> inBody(parents.size(), 0);
    const int root
        = skeleton.rootJoint >= 0 && size_t(skeleton.rootJoint) < skeleton.joints.size() ? skeleton.rootJoint : 0;
    for (size_t p = 0; p < parents.size(); ++p) // parents precede their points (End Sites come last)
        inBody[p] = int(p) == root || (parents[p] >= 0 && inBody[size_t(parents[p])]);
    for (int f = 0; f < points.frameCount; ++f) {
        glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
        for (int j = 0; j < points.jointCount; ++j) {
            if (!inBody[size_t(j)])
                continue;
            lo = glm::min(lo, points.at(f, j));
            hi = glm::max(hi, points.at(f, j));
        }
        out[0].push_back(hi.y - lo.y);
        out[1].push_back(hi.z - lo.z);
    }
    return out;
}

double median(std::vector<double> values)
{
    if (values.empty())
        return 0.0;
    const auto middle = values.begin() + std::ptrdiff_t(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    return *middle;
}

} // namespace

int topMovingJoint(const Skeleton& skeleton, const Motion& motion)
{
    const std::vector<int> offsets = skeleton.channelOffsets();
    const int frames = motion.frameCount();
    if (skeleton.joints.empty() || motion.channelCount != skeleton.channelCount() || frames == 0)
        return 0;
    const size_t stride = size_t(motion.channelCount);
    // A channel's value in the rest pose: 0, or the offset a position channel replaces.
    auto restValue = [&](const Joint& joint, Channel channel) {
        if (!joint.translationReplacesOffset || !isTranslation(channel))
            return 0.0;
        return joint.offset[channel == Channel::TX ? 0 : channel == Channel::TY ? 1 : 2];
    };
    // A joint moves when one of its channels changes over the clip; in a clip that never
    // changes (a single frame), when one of them leaves its rest value.
    std::vector<char> moves(skeleton.joints.size(), 0);
    bool anyChange = false;
    for (size_t j = 0; j < skeleton.joints.size(); ++j)
        for (int c = offsets[j]; c < offsets[j + 1] && !moves[j]; ++c)
            for (int f = 1; f < frames; ++f)
                if (motion.values[size_t(f) * stride + size_t(c)] != motion.values[size_t(c)]) {
                    moves[j] = 1;
                    anyChange = true;
                    break;
                }
    if (!anyChange)
        for (size_t j = 0; j < skeleton.joints.size(); ++j) {
            const Joint& joint = skeleton.joints[j];
            for (size_t k = 0; k < joint.channels.size(); ++k)
                if (motion.values[size_t(offsets[j]) + k] != restValue(joint, joint.channels[k]))
                    moves[j] = 1;
        }
    // Topmost: the fewest steps from joints[0] (joint order is depth-first, so the first moving
    // joint in that order may sit deep in one branch while another branch moves higher up).
    int best = 0, bestDepth = std::numeric_limits<int>::max();
    std::vector<int> depth(skeleton.joints.size(), 0);
    for (size_t j = 0; j < skeleton.joints.size(); ++j) {
        const int parent = skeleton.joints[j].parent;
        depth[j] = parent >= 0 && size_t(parent) < j ? depth[size_t(parent)] + 1 : 0;
        if (moves[j] && depth[j] < bestDepth) {
            bestDepth = depth[j];
            best = int(j);
        }
    }
    return best;
}

namespace {

UpAxis upFromExtents(const std::array<std::vector<double>, 2>& e)
{
    const double y = median(e[0]), z = median(e[1]);
    // A body lying along Y or Z is rare; standing, it is ~3x taller than deep. Y wins ties.
    return z > 1.5 * y ? UpAxis::Z : UpAxis::Y;
}

double unitFromHeight(double height)
{
    if (!(height > 0.0) || !std::isfinite(height))
        return 0.01;
    double best = 0.01, bestDistance = std::numeric_limits<double>::infinity();
    for (double unit : {1.0, 0.01, 0.0254, 0.001}) {
        const double distance = std::abs(std::log(height * unit / kPersonMetres));
        if (distance < bestDistance) {
            bestDistance = distance;
            best = unit;
        }
    }
    return best;
}

} // namespace

UpAxis detectUpAxis(const Skeleton& skeleton, const Motion& motion) { return upFromExtents(extents(skeleton, motion)); }

double medianBodyHeight(const Skeleton& skeleton, const Motion& motion, UpAxis up)
{
    const auto e = extents(skeleton, motion);
    return median(e[up == UpAxis::Y ? 0 : 1]);
}

double guessMetresPerUnit(const Skeleton& skeleton, const Motion& motion, UpAxis up)
{
    return unitFromHeight(medianBodyHeight(skeleton, motion, up));
}

UpAndUnit guessUpAndUnit(const Skeleton& skeleton, const Motion& motion, std::optional<UpAxis> up)
{
    const auto e = extents(skeleton, motion);
    UpAndUnit guess;
    guess.up = up ? *up : upFromExtents(e);
    guess.metresPerUnit = unitFromHeight(median(e[guess.up == UpAxis::Y ? 0 : 1]));
    return guess;
}

std::optional<double> metresPerUnitFromName(std::string_view name)
{
    if (name == "m")
        return 1.0;
    if (name == "cm")
        return 0.01;
    if (name == "in")
        return 0.0254;
    if (name == "mm")
        return 0.001;
    return std::nullopt;
}

std::optional<UpAxis> upAxisFromName(std::string_view name)
{
    if (name == "y" || name == "Y")
        return UpAxis::Y;
    if (name == "z" || name == "Z")
        return UpAxis::Z;
    return std::nullopt;
}

} // namespace motioncuts
