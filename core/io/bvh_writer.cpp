// SPDX-License-Identifier: MIT
#include "core/io/bvh_writer.h"

#include "core/io/atomic_file_writer.h"
#include "core/io/number_format.h"
#include "core/skeleton/forward_kinematics.h"

#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace motioncuts {

namespace {

constexpr double kToDegrees = 180.0 / std::numbers::pi;

/// R = Rz(z) * Rx(x) * Ry(y); returns (z, x, y) in degrees.
glm::dvec3 zxyAngles(const glm::dmat3& r)
{
    // GLM is column-major: r[column][row]. With R = Rz Rx Ry:
    // R(2,1) = sin x, R(0,1) = -sin z cos x, R(1,1) = cos z cos x,
    // R(2,0) = -cos x sin y, R(2,2) = cos x cos y.
    const double sx = std::clamp(r[1][2], -1.0, 1.0);
    const double x = std::asin(sx);
    double z = 0;
    double y = 0;
    if (std::abs(sx) < 1.0 - 1e-12) {
        z = std::atan2(-r[1][0], r[1][1]);
        y = std::atan2(-r[0][2], r[2][2]);
    } else {
        // Gimbal lock: only z + y (or z - y) is defined; put it all into z.
        z = std::atan2(r[0][1], r[0][0]);
    }
    return glm::dvec3(z, x, y) * kToDegrees;
}

double unwrapNear(double angle, double previous)
{
    return angle - 360.0 * std::round((angle - previous) / 360.0);
}

void appendVector(std::string& out, const glm::dvec3& v)
{
    appendShortest(out, v.x);
    out += ' ';
    appendShortest(out, v.y);
    out += ' ';
    appendShortest(out, v.z);
}

/// "Xrotation", "Yposition", ...: the BVH name of a rotation or translation channel.
std::string_view bvhChannelName(Channel channel)
{
    switch (channel) {
    case Channel::TX: return "Xposition";
    case Channel::TY: return "Yposition";
    case Channel::TZ: return "Zposition";
    case Channel::RX: return "Xrotation";
    case Channel::RY: return "Yrotation";
    case Channel::RZ: return "Zrotation";
    case Channel::Length: break;
    }
    throw std::invalid_argument("BvhWriter: the Acclaim stretch channel has no BVH equivalent");
}

/// Joints depth first (the order of a BVH's motion columns), with each subtree's depth.
struct Layout {
    std::vector<int> order;
    std::string hierarchy;
};

template <typename WriteChannels>
Layout writeHierarchy(const Skeleton& skeleton, double unitScale, WriteChannels channelsOf, bool rootOffsetZero)
{
    const size_t n = skeleton.joints.size();
    std::vector<std::vector<int>> children(n);
    for (size_t j = 1; j < n; ++j)
        children[size_t(skeleton.joints[j].parent)].push_back(int(j));
    Layout layout;
    layout.hierarchy = "HIERARCHY\n";
    std::string& out = layout.hierarchy;
    struct Item {
        int joint;
        int depth;
        bool closing;
    };
    // An explicit stack: a 10,000-deep chain is no problem.
    std::vector<Item> stack{{0, 0, false}};
    while (!stack.empty()) {
        const Item item = stack.back();
        stack.pop_back();
        const std::string indent(size_t(item.depth) * 2, ' ');
        if (item.closing) {
            out += indent + "}\n";
            continue;
        }
        const Joint& joint = skeleton.joints[size_t(item.joint)];
        layout.order.push_back(item.joint);
        out += indent + (item.joint == 0 ? "ROOT " : "JOINT ") + joint.name + '\n' + indent + "{\n" + indent + "  OFFSET ";
        appendVector(out, item.joint == 0 && rootOffsetZero ? glm::dvec3(0.0) : joint.offset * unitScale);
        out += '\n' + indent + "  CHANNELS " + channelsOf(item.joint) + '\n';
        if (joint.endSite) {
            out += indent + "  End Site\n" + indent + "  {\n" + indent + "    OFFSET ";
            appendVector(out, joint.endSite.value_or(glm::dvec3(0.0)) * unitScale);
            out += '\n' + indent + "  }\n";
        }
        stack.push_back({item.joint, item.depth, true});
        const std::vector<int>& kids = children[size_t(item.joint)];
        for (auto kid = kids.rbegin(); kid != kids.rend(); ++kid)
            stack.push_back({*kid, item.depth + 1, false});
    }
    return layout;
}

void appendMotionHeader(std::string& out, int frames, double fps)
{
    out += "MOTION\nFrames: " + std::to_string(frames) + "\nFrame Time: ";
    appendShortest(out, 1.0 / fps);
    out += '\n';
}

/// A BVH clip as read: its own layout and values, lengths scaled by `unitScale`.
std::string formatAsRead(const Clip& clip, int firstRow, int lastRow, double unitScale)
{
    const Skeleton& skeleton = clip.skeleton;
    const std::vector<int> offsets = skeleton.channelOffsets();
    const Layout layout = writeHierarchy(
        skeleton, unitScale,
        [&](int j) {
            const Joint& joint = skeleton.joints[size_t(j)];
            std::string text = std::to_string(joint.channels.size());
            for (Channel c : joint.channels)
                text += ' ' + std::string(bvhChannelName(c));
            return text;
        },
        false);
    std::string out = layout.hierarchy;
    appendMotionHeader(out, lastRow - firstRow + 1, clip.motion.fps);
    for (int row = firstRow; row <= lastRow; ++row) {
        const std::span<const double> values = clip.motion.frame(row);
        bool first = true;
        for (int j : layout.order) {
            const Joint& joint = skeleton.joints[size_t(j)];
            for (size_t c = 0; c < joint.channels.size(); ++c) {
                if (!first)
                    out += ' ';
                first = false;
                const double value = values[size_t(offsets[size_t(j)]) + c];
                appendShortest(out, isTranslation(joint.channels[c]) && unitScale != 1.0 ? value * unitScale : value);
            }
        }
        out += '\n';
    }
    return out;
}

/// An Acclaim clip, converted (see the class comment).
std::string formatConverted(const Clip& clip, int firstRow, int lastRow, double toUnit)
{
    const Skeleton& skeleton = clip.skeleton;
    const Motion& motion = clip.motion;
    const ForwardKinematics fk(skeleton);
    const Layout layout = writeHierarchy(
        skeleton, skeleton.metresPerUnit * toUnit,
        [](int j) {
            return std::string(j == 0 ? "6 Xposition Yposition Zposition Zrotation Xrotation Yrotation"
                                      : "3 Zrotation Xrotation Yrotation");
        },
        true);
    std::string out = layout.hierarchy;
    appendMotionHeader(out, lastRow - firstRow + 1, motion.fps);
    const size_t jointCount = skeleton.joints.size();
    std::vector<glm::dvec3> tips(jointCount), origins(jointCount);
    std::vector<glm::dmat3> world(jointCount);
    std::vector<glm::dmat3> local(jointCount);
    std::vector<glm::dvec3> previous(jointCount, glm::dvec3(0.0));
    for (int row = firstRow; row <= lastRow; ++row) {
        fk.computeFrame(motion.frame(row), motion.anglesInDegrees, tips, world, origins);
        fk.computeLocalRotations(motion.frame(row), motion.anglesInDegrees, local);
        appendVector(out, origins[0] * toUnit);
        for (int j : layout.order) {
            glm::dvec3 angles = zxyAngles(local[size_t(j)]);
            if (row > firstRow)
                for (int k = 0; k < 3; ++k)
                    angles[k] = unwrapNear(angles[k], previous[size_t(j)][k]);
            previous[size_t(j)] = angles;
            out += ' ';
            appendVector(out, angles);
        }
        out += '\n';
    }
    return out;
}

} // namespace

std::string BvhWriter::format(const Clip& clip, int firstRow, int lastRow, const BvhWriteOptions& options)
{
    const int frames = clip.motion.frameCount();
    if (firstRow < 0 || lastRow >= frames || firstRow > lastRow)
        throw std::invalid_argument("BvhWriter: rows " + std::to_string(firstRow) + ".." + std::to_string(lastRow)
                                    + " are not a range inside the motion's " + std::to_string(frames) + " rows");
    if (!(clip.motion.fps > 0))
        throw std::invalid_argument("BvhWriter: motion fps must be positive");
    if (clip.motion.channelCount != clip.skeleton.channelCount())
        throw std::invalid_argument("BvhWriter: motion has " + std::to_string(clip.motion.channelCount)
                                    + " channels per frame, skeleton has " + std::to_string(clip.skeleton.channelCount()));
    const double toUnit = options.unit == BvhLengthUnit::Centimetres ? 100.0 : 1.0; // from metres
    if (clip.format == ClipFormat::Bvh) {
        const double scale = options.unit == BvhLengthUnit::Source ? 1.0 : clip.skeleton.metresPerUnit * toUnit;
        return formatAsRead(clip, firstRow, lastRow, scale);
    }
    return formatConverted(clip, firstRow, lastRow, toUnit);
}

void BvhWriter::write(const std::filesystem::path& path, const Clip& clip, int firstRow, int lastRow,
                      const BvhWriteOptions& options)
{
    AtomicFileWriter::writeFile(path, format(clip, firstRow, lastRow, options), options.overwrite);
}

} // namespace motioncuts
