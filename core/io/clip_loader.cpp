// SPDX-License-Identifier: MIT
#include "core/io/clip_loader.h"

#include "core/io/asf_reader.h"
#include "core/io/parse_error.h"
#include "core/io/text_scanner.h"

#include <filesystem>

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

Clip loadClip(const std::string& amcPath, const std::string& asfPath, const AmcReadOptions& options)
{
    Clip clip;
    clip.amcPath = amcPath;
    clip.asfPath = asfPath.empty() ? findAsfFor(amcPath) : asfPath;
    if (clip.asfPath.empty()) {
        if (!std::filesystem::exists(amcPath))
            throw ParseError(amcPath, 0, 0, "cannot open file: no such file");
        throw ParseError(amcPath, 0, 0, "no ASF found beside " + amcPath + "; pass --asf");
    }
    clip.skeleton = AsfReader::readFile(clip.asfPath);
    clip.motion = AmcReader::readFile(amcPath, clip.skeleton, options);
    return clip;
}

} // namespace motioncuts
