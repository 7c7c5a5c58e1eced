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
    if (skeleton.bones.empty() || skeleton.bones[0].parent != -1)
        throw std::invalid_argument("AsfWriter: skeleton needs a root as bones[0]");
    std::string out;
    out += "# ASF file written by MotionCuts\n";
    out += ":version " + (skeleton.version.empty() ? std::string("1.10") : skeleton.version) + '\n';
    out += ":name " + (skeleton.name.empty() ? std::string("skeleton") : skeleton.name) + '\n';
    out += ":units\n  mass ";
    appendShortest(out, skeleton.mass);
    out += "\n  length ";
    appendShortest(out, skeleton.lengthScale);
    out += skeleton.asfAnglesInDegrees ? "\n  angle deg\n" : "\n  angle rad\n";
    if (!skeleton.documentation.empty()) {
        out += ":documentation\n";
        std::istringstream lines(skeleton.documentation);
        for (std::string line; std::getline(lines, line);)
            out += "   " + line + '\n';
    }
    const Bone& root = skeleton.bones[0];
    out += ":root\n   order";
    for (Channel dof : root.dofs)
        out += ' ' + upper(channelName(dof));
    out += "\n   axis " + orderLetters(skeleton.rootAxisOrder) + "\n   position ";
    appendVector(out, skeleton.rootPosition);
    out += "\n   orientation ";
    appendVector(out, skeleton.rootOrientation);
    out += "\n:bonedata\n";
    for (size_t i = 1; i < skeleton.bones.size(); ++i) {
        const Bone& bone = skeleton.bones[i];
        out += "  begin\n     id " + std::to_string(bone.id) + "\n     name " + bone.name + "\n     direction ";
        appendVector(out, bone.direction);
        out += "\n     length ";
        appendShortest(out, bone.length);
        out += "\n     axis ";
        appendVector(out, bone.axis);
        out += ' ' + orderLetters(bone.axisOrder) + '\n';
        if (!bone.dofs.empty()) {
            out += "     dof";
            for (Channel dof : bone.dofs)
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
    for (size_t p = 0; p < skeleton.bones.size(); ++p) {
        std::string line;
        for (size_t c = 1; c < skeleton.bones.size(); ++c)
            if (skeleton.bones[c].parent == int(p))
                line += ' ' + skeleton.bones[c].name;
        if (!line.empty())
            out += "    " + skeleton.bones[p].name + line + '\n';
    }
    out += "  end\n";
    return out;
}

void AsfWriter::write(const std::filesystem::path& path, const Skeleton& skeleton, const WriteOptions& options)
{
    AtomicFileWriter::writeFile(path, format(skeleton), options.overwrite);
}

} // namespace motioncuts
