// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/cut_segment.h"
#include "core/io/cuts_writer.h"
#include "core/skeleton/clip.h"

#include <QMetaType>
#include <QString>
#include <QStringList>

#include <memory>
#include <vector>

namespace motioncuts {

/// What to export and where. Segments are in source frame numbers (inclusive).
struct ExportRequest {
    std::shared_ptr<const Clip> clip;
    QString folder;                     ///< destination folder (must exist)
    QString baseName;                   ///< clip name used in file names, e.g. "86_01"
    std::vector<CutSegment> segments;   ///< every segment of the document, in order
    std::vector<int> selected;          ///< indices into `segments` to export as motion files (empty: all)
    bool amc = true;                    ///< one AMC per segment, plus the ASF beside them
    bool bvh = false;                   ///< one BVH per segment
    bool cutsCsv = true;                ///< the cut list, start_frame,end_frame,label
    bool cutsJson = true;               ///< the cut list with the parameters used
    bool audacity = false;              ///< Audacity label track
    JsonMetadata jsonMetadata;          ///< entries placed before "segments" in the JSON
    bool overwrite = false;             ///< replace existing files (after the user agreed)
};

/// Outcome of an export.
struct ExportReport {
    QStringList written;  ///< absolute paths; empty unless the whole export succeeded
    QStringList errors;   ///< the failure (file and reason) that stopped the export, if any
    bool cancelled = false; ///< cancelled before the end: nothing was written
};

} // namespace motioncuts

Q_DECLARE_METATYPE(motioncuts::ExportReport)
