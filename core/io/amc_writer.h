// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/write_options.h"
#include "core/skeleton/clip.h"

#include <filesystem>
#include <string>

namespace motioncuts {

/// Writes (a range of) a clip's motion as an Acclaim AMC file: the source's leading
/// comment lines, `:FULLY-SPECIFIED`, `:DEGREES` or `:RADIANS` as in the source, then one
/// block per frame, renumbered from 1, with one line per bone that has dofs (skeleton bone
/// order). Values are the clip's raw channel values in the shortest text that reads back
/// as exactly the same double, so read -> write -> read is lossless.
class AmcWriter {
public:
    /// Text of rows firstRow..lastRow (0-based motion rows, inclusive).
    /// Throws std::invalid_argument when the range is empty or outside the motion.
    static std::string format(const Clip& clip, int firstRow, int lastRow);

    /// Writes format(clip, firstRow, lastRow) to `path` through AtomicFileWriter.
    static void write(const std::filesystem::path& path, const Clip& clip, int firstRow, int lastRow,
                      const WriteOptions& options = {});

    /// Puts the clip's skeleton beside an exported AMC: a byte copy of clip.skeletonPath when that
    /// file can be read, otherwise an ASF written from clip.skeleton (AsfWriter).
    static void copyAsf(const std::filesystem::path& asfDestination, const Clip& clip,
                        const WriteOptions& options = {});
    /// The bytes copyAsf writes.
    static std::string asfText(const Clip& clip);
};

} // namespace motioncuts
