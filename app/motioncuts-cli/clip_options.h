// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/amc_reader.h"
#include "core/skeleton/clip.h"

#include <string>

namespace CLI {
class App;
}

namespace motioncuts::cli {

/// --asf, --fps, --units, --up, --input-format: how every command that reads clips (AMC or
/// BVH) reads them. A clip named `-` is read from standard input.
struct ClipOptions {
    /// What a clip read from standard input is called in messages and outputs.
    static constexpr const char* kStdinName = "<stdin>";

    std::string asfPath;                 ///< empty: the ASF found beside the AMC (findAsfFor)
    double fps = AmcReadOptions{}.fps;   ///< capture rate of the AMC, which does not store one
    std::string units;                   ///< m, cm, in, mm; empty: the file's (or BVH's guessed) unit
    std::string up;                      ///< y, z; empty: Y for AMC, detected for BVH
    std::string inputFormat;             ///< amc, bvh; empty: from the extension (required for -)

    /// Declares the options on `command`; the parsed values land in this object.
    /// `singleClip`: the command takes one clip path per argument (which may be `-`), so
    /// --input-format applies; batch and bench, which walk folders, pass false.
    void addTo(CLI::App& command, bool singleClip = true);

    /// Reads `path` (.amc or .bvh, or `-` for standard input with --input-format) with these
    /// options. Bad files throw ParseError / std::runtime_error; bad option combinations
    /// (`-` without --input-format, an AMC on stdin without --asf) throw UsageError.
    Clip load(const std::string& path) const;
};

} // namespace motioncuts::cli
