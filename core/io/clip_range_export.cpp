// SPDX-License-Identifier: MIT
#include "core/io/clip_range_export.h"

#include "core/io/amc_writer.h"
#include "core/io/atomic_file_set.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace motioncuts {

namespace fs = std::filesystem;

namespace {

std::string readBytes(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

} // namespace

fs::path ClipRangeExport::asfTarget(const Clip& clip, const fs::path& amcTarget)
{
    const fs::path folder = amcTarget.parent_path();
    return folder / (clip.skeletonPath.empty() ? fs::path(amcTarget.stem().string() + ".asf")
                                               : fs::path(clip.skeletonPath).filename());
}

std::vector<fs::path> ClipRangeExport::add(AtomicFileSet& files, const Clip& clip, int firstRow, int lastRow,
                                           const fs::path& target, ExportFormat format, const BvhWriteOptions& bvh)
{
    if (format == ExportFormat::Bvh) {
        files.add(target, BvhWriter::format(clip, firstRow, lastRow, bvh));
        return {target};
    }
    if (clip.format == ClipFormat::Bvh)
        throw std::invalid_argument(clip.motionPath + ": an Acclaim ASF/AMC can only be written for a clip read from ASF/AMC");
    const std::string amc = AmcWriter::format(clip, firstRow, lastRow);
    std::vector<fs::path> added;
    const fs::path asf = asfTarget(clip, target);
    // An identical skeleton already in the folder (an earlier export) is kept as it is.
    // (is_regular_file: a FIFO of that name would block the comparison forever.)
    std::error_code ec;
    const bool asfPresent = !clip.skeletonPath.empty() && fs::is_regular_file(asf, ec)
                            && (fs::equivalent(asf, clip.skeletonPath, ec) || readBytes(asf) == readBytes(clip.skeletonPath));
    const std::vector<fs::path> held = files.destinations();
    // The skeleton goes in first: a set whose commit stops half way has published it before
    // any motion file that needs it.
    if (!asfPresent && std::find(held.begin(), held.end(), asf) == held.end()) {
        files.add(asf, AmcWriter::asfText(clip));
        added.push_back(asf);
    }
    files.add(target, amc);
    added.insert(added.begin(), target);
    return added;
}

} // namespace motioncuts
