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

} // namespace

std::string BvhWriter::format(const Clip& clip, int firstRow, int lastRow, const BvhWriteOptions& options)
{
    const Skeleton& skeleton = clip.skeleton;
    const Motion& motion = clip.motion;
    const int frames = motion.frameCount();
    if (firstRow < 0 || lastRow >= frames || firstRow > lastRow)
        throw std::invalid_argument("BvhWriter: rows " + std::to_string(firstRow) + ".." + std::to_string(lastRow)
                                    + " are not a range inside the motion's " + std::to_string(frames) + " rows");
    if (!(motion.fps > 0))
        throw std::invalid_argument("BvhWriter: motion fps must be positive");
    const ForwardKinematics fk(skeleton); // validates the skeleton's order
    const double unitScale = skeleton.metresPerUnit() * (options.unit == BvhLengthUnit::Centimetres ? 100.0 : 1.0);
    const size_t boneCount = skeleton.bones.size();

    std::vector<std::vector<int>> children(boneCount);
    for (size_t b = 1; b < boneCount; ++b)
        children[size_t(skeleton.bones[b].parent)].push_back(int(b));
    auto boneVector = [&](int b) {
        return skeleton.bones[size_t(b)].direction * (skeleton.bones[size_t(b)].length * unitScale);
    };

    // Hierarchy, depth first with an explicit stack; the motion lines use the same joint order.
    std::vector<int> jointOrder;
    std::string out = "HIERARCHY\n";
    struct Item {
        int bone;
        int depth;
        bool closing;
    };
    std::vector<Item> stack{{0, 0, false}};
    while (!stack.empty()) {
        const Item item = stack.back();
        stack.pop_back();
        const std::string indent(size_t(item.depth) * 2, ' ');
        if (item.closing) {
            out += indent + "}\n";
            continue;
        }
        const Bone& bone = skeleton.bones[size_t(item.bone)];
        jointOrder.push_back(item.bone);
        if (item.bone == 0) {
            out += "ROOT " + bone.name + "\n{\n  OFFSET 0 0 0\n"
                   "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
        } else {
            out += indent + "JOINT " + bone.name + '\n' + indent + "{\n" + indent + "  OFFSET ";
            appendVector(out, boneVector(bone.parent));
            out += '\n' + indent + "  CHANNELS 3 Zrotation Xrotation Yrotation\n";
        }
        const std::vector<int>& kids = children[size_t(item.bone)];
        if (kids.empty()) {
            out += indent + "  End Site\n" + indent + "  {\n" + indent + "    OFFSET ";
            appendVector(out, boneVector(item.bone));
            out += '\n' + indent + "  }\n";
        }
        stack.push_back({item.bone, item.depth, true});
        for (auto kid = kids.rbegin(); kid != kids.rend(); ++kid)
            stack.push_back({*kid, item.depth + 1, false});
    }

    out += "MOTION\nFrames: " + std::to_string(lastRow - firstRow + 1) + "\nFrame Time: ";
    appendShortest(out, 1.0 / motion.fps);
    out += '\n';

    std::vector<glm::dvec3> positions(boneCount);
    std::vector<glm::dmat3> world(boneCount);
    std::vector<glm::dmat3> local(boneCount);
    std::vector<glm::dvec3> previous(boneCount, glm::dvec3(0.0));
    const double toUnit = options.unit == BvhLengthUnit::Centimetres ? 100.0 : 1.0;
    for (int row = firstRow; row <= lastRow; ++row) {
        fk.computeFrame(motion.frame(row), motion.anglesInDegrees, positions, world);
        fk.computeLocalRotations(motion.frame(row), motion.anglesInDegrees, local);
        appendVector(out, positions[0] * toUnit);
        for (int b : jointOrder) {
            glm::dvec3 angles = zxyAngles(local[size_t(b)]);
            if (row > firstRow)
                for (int k = 0; k < 3; ++k)
                    angles[k] = unwrapNear(angles[k], previous[size_t(b)][k]);
            previous[size_t(b)] = angles;
            out += ' ';
            appendVector(out, angles);
        }
        out += '\n';
    }
    return out;
}

void BvhWriter::write(const std::filesystem::path& path, const Clip& clip, int firstRow, int lastRow,
                      const BvhWriteOptions& options)
{
    AtomicFileWriter::writeFile(path, format(clip, firstRow, lastRow, options), options.overwrite);
}

} // namespace motioncuts
