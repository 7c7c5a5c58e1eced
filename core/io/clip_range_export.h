// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/bvh_writer.h"
#include "core/skeleton/clip.h"

#include <filesystem>
#include <vector>

namespace motioncuts {

class AtomicFileSet;

/// File format of an exported range.
enum class ExportFormat { Amc, Bvh };

/// Exports frame ranges of a clip into an AtomicFileSet, the one way `export` and the library
/// export write motion files: BVH through BvhWriter, AMC through AmcWriter with its skeleton
/// beside it. Exports of several ranges into one folder share one ASF.
class ClipRangeExport {
public:
    /// Adds rows firstRow..lastRow (0-based, inclusive) of `clip` to `files` as `target`; for
    /// AMC also the skeleton at asfTarget(clip, target) unless the set already holds it or an
    /// identical file is already there (a previous export). Returns the files added, the motion
    /// file first. Throws std::invalid_argument for AMC from a clip not read from ASF/AMC (a BVH
    /// joint's children may start anywhere, an ASF bone's all start at its end) and for rows
    /// outside the motion; AtomicFileSet's errors otherwise.
    static std::vector<std::filesystem::path> add(AtomicFileSet& files, const Clip& clip, int firstRow, int lastRow,
                                                  const std::filesystem::path& target, ExportFormat format,
                                                  const BvhWriteOptions& bvh = {});

    /// Where the ASF of an AMC exported at `amcTarget` goes: beside it, under the source ASF's
    /// own name (so findAsfFor("86_01_100-250.amc") finds "86.asf" again), or <stem>.asf for a
    /// skeleton without a file.
    static std::filesystem::path asfTarget(const Clip& clip, const std::filesystem::path& amcTarget);
};

} // namespace motioncuts
