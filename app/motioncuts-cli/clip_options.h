// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/amc_reader.h"
#include "core/skeleton/clip.h"

#include <string>

namespace CLI {
class App;
}

namespace motioncuts::cli {

/// --asf, --fps, --units, --up: how every command that reads clips (AMC or BVH) reads them.
struct ClipOptions {
    std::string asfPath;                 ///< empty: the ASF found beside the AMC (findAsfFor)
    double fps = AmcReadOptions{}.fps;   ///< capture rate of the AMC, which does not store one
    std::string units;                   ///< m, cm, in, mm; empty: the file's (or BVH's guessed) unit
    std::string up;                      ///< y, z; empty: Y for AMC, detected for BVH

    /// Declares --asf and --fps on `command`; the parsed values land in this object.
    void addTo(CLI::App& command);

    /// Reads `path` (.amc or .bvh) with these options. Bad files throw ParseError /
    /// std::runtime_error.
    Clip load(const std::string& path) const;
};

} // namespace motioncuts::cli
