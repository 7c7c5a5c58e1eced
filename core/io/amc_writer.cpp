// SPDX-License-Identifier: MIT
#include "core/io/amc_writer.h"

#include "core/io/asf_writer.h"
#include "core/io/atomic_file_writer.h"
#include "core/io/number_format.h"

#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace motioncuts {

namespace {

void checkRange(const Clip& clip, int firstRow, int lastRow)
{
    const int frames = clip.motion.frameCount();
    if (firstRow < 0 || lastRow >= frames || firstRow > lastRow)
        throw std::invalid_argument("AmcWriter: rows " + std::to_string(firstRow) + ".." + std::to_string(lastRow)
                                    + " are not a range inside the motion's " + std::to_string(frames) + " rows");
    if (!clip.skeleton.acclaim)
        throw std::invalid_argument("an Acclaim ASF/AMC can only be written for a clip read from ASF/AMC; this skeleton"
                                    " came from a BVH file (export it as BVH instead)");
    if (clip.motion.channelCount != clip.skeleton.channelCount())
        throw std::invalid_argument("AmcWriter: motion has " + std::to_string(clip.motion.channelCount)
                                    + " channels per frame, skeleton has " + std::to_string(clip.skeleton.channelCount()));
}

} // namespace

std::string AmcWriter::format(const Clip& clip, int firstRow, int lastRow)
{
    checkRange(clip, firstRow, lastRow);
    const Skeleton& skeleton = clip.skeleton;
    const Motion& motion = clip.motion;
    const std::vector<int> offsets = skeleton.channelOffsets();

    std::string out;
    out.reserve(size_t(lastRow - firstRow + 1) * size_t(motion.channelCount) * 10);
    for (std::string line : motion.headerLines) {
        while (!line.empty() && (line.back() == '\r' || line.back() == '\n'))
            line.pop_back();
        out += line.rfind('#', 0) == 0 ? line : "#" + line;
        out += '\n';
    }
    out += ":FULLY-SPECIFIED\n";
    out += motion.anglesInDegrees ? ":DEGREES\n" : ":RADIANS\n";
    for (int row = firstRow; row <= lastRow; ++row) {
        out += std::to_string(row - firstRow + 1);
        out += '\n';
        const std::span<const double> values = motion.frame(row);
        for (size_t b = 0; b < skeleton.joints.size(); ++b) {
            if (offsets[b] == offsets[b + 1])
                continue; // bones without dofs have no line in AMC files
            out += skeleton.joints[b].name;
            for (int c = offsets[b]; c < offsets[b + 1]; ++c) {
                out += ' ';
                appendShortest(out, values[size_t(c)]);
            }
            out += '\n';
        }
    }
    return out;
}

void AmcWriter::write(const std::filesystem::path& path, const Clip& clip, int firstRow, int lastRow,
                      const WriteOptions& options)
{
    const std::string text = format(clip, firstRow, lastRow);
    AtomicFileWriter::writeFile(path, text, options.overwrite);
}

std::string AmcWriter::asfText(const Clip& clip)
{
    if (!clip.skeletonPath.empty()) {
        std::ifstream in(clip.skeletonPath, std::ios::binary);
        if (in) {
            std::ostringstream bytes;
            bytes << in.rdbuf();
            if (in.good() || in.eof())
                return bytes.str();
        }
    }
    return AsfWriter::format(clip.skeleton);
}

void AmcWriter::copyAsf(const std::filesystem::path& asfDestination, const Clip& clip, const WriteOptions& options)
{
    AtomicFileWriter::writeFile(asfDestination, asfText(clip), options.overwrite);
}

} // namespace motioncuts
