// SPDX-License-Identifier: MIT
// motioncuts-cli export CLIP.amc --range A:B --out DIR [--format amc|bvh] [--asf FILE] [--force]
#include "arguments.h"
#include "clip_options.h"
#include "command.h"

#include "core/io/amc_writer.h"
#include "core/io/bvh_writer.h"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace motioncuts::cli {

namespace {

namespace fs = std::filesystem;

/// "A:B" -> (A, B); anything else is a usage error.
std::pair<int, int> parseRange(const std::string& text)
{
    const auto colon = text.find(':');
    auto parse = [&](std::string_view part, int& value) {
        const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
        return !part.empty() && ec == std::errc() && end == part.data() + part.size();
    };
    std::pair<int, int> range;
    if (colon == std::string::npos || !parse(std::string_view(text).substr(0, colon), range.first)
        || !parse(std::string_view(text).substr(colon + 1), range.second))
        throw UsageError{"--range expects FIRST:LAST frame numbers, e.g. 100:250; got '" + text + "'"};
    return range;
}

std::string readBytes(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

} // namespace

int runExport(const std::vector<std::string>& args, std::ostream& out)
{
    const Arguments arguments(args, {"range", "out", "format", "asf", "fps"}, {"force"});
    if (arguments.positionals().size() != 1)
        throw UsageError{"export needs exactly one CLIP.amc"};
    const auto [first, last] = parseRange(arguments.required("range"));
    const fs::path folder = arguments.required("out");
    const std::string format = arguments.value("format").value_or("amc");
    if (format != "amc" && format != "bvh")
        throw UsageError{"--format must be amc or bvh, got '" + format + "'"};
    const bool force = arguments.has("force");

    const std::string amcPath = arguments.positionals()[0];
    const Clip clip = loadClipFrom(arguments, amcPath);
    const Motion& motion = clip.motion;
    const int lastFrame = motion.firstFrame + motion.frameCount() - 1;
    if (first > last)
        throw std::runtime_error("--range " + std::to_string(first) + ":" + std::to_string(last)
                                 + ": the first frame is after the last");
    if (first < motion.firstFrame || last > lastFrame)
        throw std::runtime_error("--range " + std::to_string(first) + ":" + std::to_string(last) + " is outside "
                                 + amcPath + ", which has frames " + std::to_string(motion.firstFrame) + " to "
                                 + std::to_string(lastFrame));

    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec)
        throw std::runtime_error("cannot create output folder '" + folder.string() + "': " + ec.message());

    const std::string base = fs::path(amcPath).stem().string() + "_" + std::to_string(first) + "-" + std::to_string(last);
    const int firstRow = first - motion.firstFrame;
    const int lastRow = last - motion.firstFrame;
    if (format == "bvh") {
        const fs::path target = folder / (base + ".bvh");
        BvhWriter::write(target, clip, firstRow, lastRow, {force, BvhLengthUnit::Metres});
        out << "wrote " << target.string() << " (" << (last - first + 1) << " frames, metres)\n";
        return ExitOk;
    }

    const fs::path target = folder / (base + ".amc");
    // The ASF keeps its own name, so exports of several ranges share one skeleton file and
    // findAsfFor("86_01_100-250.amc") finds "86.asf" again.
    const fs::path asfTarget = folder / (clip.skeletonPath.empty() ? fs::path(base + ".asf") : fs::path(clip.skeletonPath).filename());
    if (!force && fs::exists(target))
        throw std::runtime_error(target.string() + " exists; pass --force to overwrite");
    // An identical skeleton already in the folder (an earlier export) is kept as it is.
    const bool asfPresent = !clip.skeletonPath.empty() && fs::exists(asfTarget)
                            && (fs::equivalent(asfTarget, clip.skeletonPath, ec) || readBytes(asfTarget) == readBytes(clip.skeletonPath));
    if (!asfPresent)
        AmcWriter::copyAsf(asfTarget, clip, {force});
    AmcWriter::write(target, clip, firstRow, lastRow, {force});
    out << "wrote " << target.string() << " (" << (last - first + 1) << " frames) and " << asfTarget.string() << '\n';
    return ExitOk;
}

} // namespace motioncuts::cli
