// SPDX-License-Identifier: MIT
#pragma once

#include "core/skeleton/clip.h"

#include <filesystem>
#include <string>

namespace motioncuts {

/// Length unit of a written BVH file.
enum class BvhLengthUnit {
    Source,      ///< a BVH clip's own unit; Acclaim clips (inches / `length`) are written in metres
    Metres,      ///< 1 BVH unit = 1 m: Blender's importer at scale 1.0 gives true size
    Centimetres, ///< 1 BVH unit = 1 cm (MotionBuilder, many game tools)
};

struct BvhWriteOptions {
    bool overwrite = false; ///< see WriteOptions
    BvhLengthUnit unit = BvhLengthUnit::Source;
};

/// Writes (a range of) a clip as a BVH file whose playback reproduces ForwardKinematics
/// exactly, up to the printed precision.
///
/// A clip read from a BVH keeps its layout: hierarchy, joint names, OFFSETs, End Sites,
/// channel lists and rotation orders as read, values as read (lengths converted when another
/// unit is asked for).
///
/// An Acclaim clip is converted: one BVH joint per Joint (an Acclaim bone, placed at the
/// bone's start) with its rest offset, leaf bones with their End Site. The root has OFFSET 0
/// and six channels `Xposition Yposition Zposition Zrotation Xrotation Yrotation` holding the
/// absolute root position (so players that add the OFFSET and players that do not agree);
/// every other joint has `Zrotation Xrotation Yrotation`. A joint's rotation is its local
/// rotation C * M * C^-1 (the BVH rest pose has every joint frame aligned with the world, as
/// an Acclaim rest pose) as ZXY Euler angles in degrees: R = Rz * Rx * Ry on column vectors,
/// the BVH (and Blender importer) reading of the channel order. Angles are unwrapped to stay
/// continuous from frame to frame. The Acclaim `l` (stretch) dof and non-root translation dofs
/// cannot be expressed and are ignored. `Frame Time` is 1 / motion.fps; Y is up.
class BvhWriter {
public:
    /// Text of rows firstRow..lastRow (0-based motion rows, inclusive).
    /// Throws std::invalid_argument for an empty or out-of-range row range.
    static std::string format(const Clip& clip, int firstRow, int lastRow, const BvhWriteOptions& options = {});

    /// Writes format(...) to `path` through AtomicFileWriter.
    static void write(const std::filesystem::path& path, const Clip& clip, int firstRow, int lastRow,
                      const BvhWriteOptions& options = {});
};

} // namespace motioncuts
