// SPDX-License-Identifier: MIT
#pragma once

#include <QString>
#include <QStringList>

#include <vector>

namespace motioncuts {

/// The editable part of a segmentation, in source frame numbers. Segment s runs from
/// (s == 0 ? firstFrame : cuts[s-1]) to (s == cuts.size() ? lastFrame : cuts[s] - 1).
///
/// Every edit is a pure transform returning the new state, so an undo step is just the
/// state before and after (CutStateCommand). Transforms check their arguments against this
/// state only (std::invalid_argument); CutDocument checks the clip's frame range.
struct CutState {
    std::vector<int> cuts;  ///< first frame of each new segment, strictly increasing
    std::vector<int> labels; ///< behaviour label per segment (cuts.size() + 1), for colours
    QStringList names;       ///< user-visible behaviour name per segment (cuts.size() + 1)

    int segmentCount() const { return int(cuts.size()) + 1; }
    /// Segment holding `frame` (a cut frame starts the new segment).
    int segmentAt(int frame) const;
    int labelOf(int segment) const;

    /// A cut at `frame`, which must not be a cut already; both halves keep the split
    /// segment's label and name.
    CutState withCut(int frame) const;
    /// Without cut `cutIndex`: the merged segment keeps the earlier segment's label and name.
    CutState withoutCut(int cutIndex) const;
    /// Cut `cutIndex` at `frame`, which must lie strictly between its neighbours.
    CutState withCutMoved(int cutIndex, int frame) const;
    /// Segments firstSegment..lastSegment (at least two) as one, with the first one's label.
    CutState merged(int firstSegment, int lastSegment) const;
    /// `name` for every segment that carries `segment`'s behaviour label.
    CutState renamed(int segment, const QString& name) const;
    /// How many segments renamed(segment, ...) renames.
    int segmentsLabelled(int label) const;

    bool operator==(const CutState&) const = default;
};

} // namespace motioncuts
