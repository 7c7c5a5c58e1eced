// SPDX-License-Identifier: MIT
#include "core/io/clip_loader.h"

#include "core/io/asf_reader.h"
#include "core/io/bvh_reader.h"
#include "core/io/amc_reader.h"
#include "core/io/parse_error.h"
#include "core/io/text_file.h"
#include "core/io/text_scanner.h"

#include <filesystem>
#include <stdexcept>

namespace motioncuts {

namespace {
bool hasAsfExtension(const std::filesystem::path& path)
{
    return equalsIgnoringCase(path.extension().string(), ".asf");
}
} // namespace

std::string findAsfFor(const std::string& amcPath)
{
    namespace fs = std::filesystem;
    const fs::path amc(amcPath);
    fs::path folder = amc.parent_path();
    const std::string stem = amc.stem().string();
    const std::string subject = stem.substr(0, stem.find('_'));

    std::error_code ec;
    fs::directory_iterator it(folder.empty() ? fs::path(".") : folder, ec);
    if (ec)
        return {};
    std::string only;
    int asfCount = 0;
    for (const fs::directory_entry& entry : it) {
        if (!hasAsfExtension(entry.path()) || !entry.is_regular_file(ec))
            continue;
        const fs::path candidate = folder.empty() ? entry.path().filename() : entry.path();
        if (equalsIgnoringCase(entry.path().stem().string(), subject))
            return candidate.string();
        ++asfCount;
        only = candidate.string();
    }
    return asfCount == 1 ? only : std::string();
}

bool isBvhPath(const std::string& path)
{
    return equalsIgnoringCase(std::filesystem::path(path).extension().string(), ".bvh");
}

namespace {
BvhReadOptions bvhOptions(const ClipLoadOptions& options)
{
    BvhReadOptions bvh;
    bvh.metresPerUnit = options.metresPerUnit;
    bvh.up = options.up;
    return bvh;
}

void checkOptions(const ClipLoadOptions& options)
{
    if (options.metresPerUnit && !(*options.metresPerUnit > 0.0))
        throw std::invalid_argument("the length unit must be positive");
}

Clip withOverrides(Clip clip, const ClipLoadOptions& options)
{
    if (options.metresPerUnit)
        clip.skeleton.metresPerUnit = *options.metresPerUnit;
    if (options.up)
        clip.skeleton.up = *options.up;
    return clip;
}
} // namespace

Clip loadClip(const std::string& path, const ClipLoadOptions& options)
{
    checkOptions(options);
    const ClipFormat format = options.format.value_or(isBvhPath(path) ? ClipFormat::Bvh : ClipFormat::Acclaim);
    if (format == ClipFormat::Bvh)
        return BvhReader::readFile(path, bvhOptions(options));
    AmcReadOptions amc;
    amc.fps = options.amcFps;
    return withOverrides(loadClip(path, options.skeletonPath, amc), options);
}

Clip parseClip(std::string_view text, const std::string& nameForErrors, ClipFormat format, const ClipLoadOptions& options)
{
    checkOptions(options);
    if (format == ClipFormat::Bvh) {
        return BvhReader::parse(text, nameForErrors, bvhOptions(options));
    }
    if (options.skeletonPath.empty())
        throw ParseError(nameForErrors, 0, 0, "an AMC clip needs its skeleton; pass --asf");
    AmcReadOptions amc;
    amc.fps = options.amcFps;
    Clip clip;
    clip.motionPath = nameForErrors;
    clip.skeletonPath = options.skeletonPath;
    clip.skeleton = AsfReader::readFile(clip.skeletonPath);
    clip.motion = AmcReader::parse(text, clip.skeleton, nameForErrors, amc);
    return withOverrides(std::move(clip), options);
}

Clip loadClip(const std::string& amcPath, const std::string& asfPath, const AmcReadOptions& options)
{
    // A directory or FIFO is refused as such, before looking for an ASF beside it.
    if (std::filesystem::exists(amcPath))
        TextFile::requireRegularFile(amcPath);
    Clip clip;
    clip.motionPath = amcPath;
    clip.skeletonPath = asfPath.empty() ? findAsfFor(amcPath) : asfPath;
    if (clip.skeletonPath.empty()) {
        if (!std::filesystem::exists(amcPath))
            throw ParseError(amcPath, 0, 0, "cannot open file: no such file");
        throw ParseError(amcPath, 0, 0, "no ASF found beside " + amcPath + "; pass --asf");
    }
    clip.skeleton = AsfReader::readFile(clip.skeletonPath);
    clip.motion = AmcReader::readFile(amcPath, clip.skeleton, options);
    return clip;
}

} // namespace motioncuts
