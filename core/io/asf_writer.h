// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/write_options.h"
#include "core/skeleton/skeleton.h"

#include <filesystem>
#include <string>

namespace motioncuts {

/// Writes a Skeleton read from an ASF (Skeleton::acclaim set) as an Acclaim ASF file (version
/// 1.10 layout, as CMU files); other skeletons are refused with std::invalid_argument.
/// Values keep the skeleton's own units (`:units length/angle` from the Skeleton) and are
/// printed with the shortest text that reads back exactly. AcclaimBone::axis is written as its
/// X, Y, Z angles followed by the axisOrder letters.
class AsfWriter {
public:
    /// The file's text.
    static std::string format(const Skeleton& skeleton);

    /// Writes format(skeleton) through AtomicFileWriter.
    static void write(const std::filesystem::path& path, const Skeleton& skeleton, const WriteOptions& options = {});
};

} // namespace motioncuts
