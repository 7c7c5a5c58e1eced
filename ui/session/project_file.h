// SPDX-License-Identifier: MIT
#pragma once

#include "core/engine/segmentation_params.h"
#include "ui/session/cut_state.h"

#include <QString>

namespace motioncuts {

/// A saved editing session (JSON): which clip, the parameters, the cuts and labels as
/// edited, and the ground truth used. Frames are source frame numbers.
struct ProjectFile {
    QString clipPath;              ///< AMC or BVH, absolute
    QString skeletonPath;          ///< the ASF of an AMC clip; may be empty (found beside the AMC)
    SegmentationParams params;
    CutState cuts;
    bool handEdited = false;
    QString groundTruthPath;       ///< may be empty
    double toleranceSeconds = 1.0;

    /// Writes JSON (atomically replaces `path`). Throws std::runtime_error naming the path.
    void save(const QString& path) const;
    /// Reads a project; malformed files throw ParseError with the line of the problem.
    /// Relative clip/ground-truth paths are resolved against the project's folder.
    static ProjectFile load(const QString& path);
};

} // namespace motioncuts
