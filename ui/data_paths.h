// SPDX-License-Identifier: MIT
#pragma once

#include <QString>

namespace motioncuts {

/// Where the bundled demo data lives: data/demo.amc, data/demo.asf, data/demo_groundtruth.csv.
class DataPaths {
public:
    /// The first folder holding demo.amc among: beside the executable (data/, ../data,
    /// ../share/motioncuts/data, and up to three levels above a build folder), then the
    /// source tree's data/ (a compile definition). Empty when none has it.
    static QString demoDataDir();
    static QString demoClip();        ///< demoDataDir()/demo.amc, or empty
    static QString demoGroundTruth(); ///< demoDataDir()/demo_groundtruth.csv, or empty
};

} // namespace motioncuts
