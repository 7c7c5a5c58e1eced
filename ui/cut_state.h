// SPDX-License-Identifier: MIT
#pragma once

#include <QString>
#include <QStringList>

#include <vector>

namespace motioncuts {

/// The editable part of a segmentation, in source frame numbers. Segment s runs from
/// (s == 0 ? firstFrame : cuts[s-1]) to (s == cuts.size() ? lastFrame : cuts[s] - 1).
struct CutState {
    std::vector<int> cuts;  ///< first frame of each new segment, strictly increasing
    std::vector<int> labels; ///< cluster label per segment (cuts.size() + 1), for colours
    QStringList names;       ///< user-visible label per segment (cuts.size() + 1)

    int segmentCount() const { return int(cuts.size()) + 1; }
    bool operator==(const CutState&) const = default;
};

} // namespace motioncuts
