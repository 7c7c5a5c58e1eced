// SPDX-License-Identifier: MIT
#include "core/io/asf_writer.h"

#include "core/io/atomic_file_writer.h"
#include "core/io/number_format.h"

#include <cctype>
#include <sstream>
#include <stdexcept>

namespace motioncuts {

namespace {

std::string orderLetters(const AxisOrder& order)
{
    std::string letters;
    for (int axis : order)
        letters += char('X' + axis);
    return letters;
}

std::string upper(std::string_view text)
{
    std::string out(text);
    for (char& c : out)
        c = char(std::toupper(static_cast<unsigned char>(c)));
    return out;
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

std::string AsfWriter::format(const Skeleton& skeleton)
{
    if (skeleton.joints.empty() || skeleton.joints[0].parent != -1)
        throw std::invalid_argument("AsfWriter: skeleton needs a root as joints[0]");
    // An ASF bone has one end, where all its children start; a BVH joint's children may start
    // anywhere. Only a skeleton read from an ASF carries what the file needs.
    if (!skeleton.acclaim)
        throw std::invalid_argument("an Acclaim ASF/AMC can only be written for a clip read from ASF/AMC; this skeleton"
                                    " came from a BVH file (export it as BVH instead)");
    for (size_t i = 1; i < skeleton.joints.size(); ++i)
        if (!skeleton.joints[i].acclaim)
            throw std::invalid_argument("AsfWriter: joint '" + skeleton.joints[i].name + "' has no Acclaim bone data");
    const AcclaimSkeleton& acclaim = *skeleton.acclaim;
    std::string out;
    out += "# ASF file written by MotionCuts\n";
    out += ":version " + (acclaim.version.empty() ? std::string("1.10") : acclaim.version) + '\n';
    out += ":name " + (skeleton.name.empty() ? std::string("skeleton") : skeleton.name) + '\n';
    out += ":units\n  mass ";
    appendShortest(out, acclaim.mass);
    out += "\n  length ";
    appendShortest(out, acclaim.lengthScale);
    out += acclaim.anglesInDegrees ? "\n  angle deg\n" : "\n  angle rad\n";
    if (!acclaim.documentation.empty()) {
        out += ":documentation\n";
        std::istringstream lines(acclaim.documentation);
        for (std::string line; std::getline(lines, line);)
            out += "   " + line + '\n';
    }
    const Joint& root = skeleton.joints[0];
    out += ":root\n   order";
    for (Channel dof : root.channels)
        out += ' ' + upper(channelName(dof));
    out += "\n   axis " + orderLetters(acclaim.rootAxisOrder) + "\n   position ";
    appendVector(out, acclaim.rootPosition);
    out += "\n   orientation ";
    appendVector(out, acclaim.rootOrientation);
    out += "\n:bonedata\n";
    for (size_t i = 1; i < skeleton.joints.size(); ++i) {
        const Joint& joint = skeleton.joints[i];
        const AcclaimBone& bone = *joint.acclaim;
        out += "  begin\n     id " + std::to_string(bone.id) + "\n     name " + joint.name + "\n     direction ";
        appendVector(out, bone.direction);
        out += "\n     length ";
        appendShortest(out, bone.length);
        out += "\n     axis ";
        appendVector(out, bone.axis);
        out += ' ' + orderLetters(bone.axisOrder) + '\n';
        if (!joint.channels.empty()) {
            out += "     dof";
            for (Channel dof : joint.channels)
                out += ' ' + std::string(channelName(dof));
            out += '\n';
        }
        for (size_t l = 0; l < bone.limits.size(); ++l) {
            out += l == 0 ? "     limits (" : "            (";
            appendShortest(out, bone.limits[l].x);
            out += ' ';
            appendShortest(out, bone.limits[l].y);
            out += ")\n";
        }
        out += "  end\n";
    }
    out += ":hierarchy\n  begin\n";
    for (size_t p = 0; p < skeleton.joints.size(); ++p) {
        std::string line;
        for (size_t c = 1; c < skeleton.joints.size(); ++c)
            if (skeleton.joints[c].parent == int(p))
                line += ' ' + skeleton.joints[c].name;
        if (!line.empty())
            out += "    " + skeleton.joints[p].name + line + '\n';
    }
    out += "  end\n";
    return out;
}

void AsfWriter::write(const std::filesystem::path& path, const Skeleton& skeleton, const WriteOptions& options)
{
    AtomicFileWriter::writeFile(path, format(skeleton), options.overwrite);
}

} // namespace motioncuts
