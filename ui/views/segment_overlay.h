// SPDX-License-Identifier: MIT
#pragma once

#include <QStringList>

#include <cstddef>
#include <vector>

namespace motioncuts {

/// How a reported cut compares with the ground truth.
enum class CutMatch { Unknown, Matched, Unmatched };

/// What every view draws on top of its data: the current segmentation and its comparison
/// with the ground truth. All frame numbers are SOURCE frame numbers (Motion::firstFrame +
/// row, the clip's own numbering), never working-rate indices. A plain value; copy freely.
struct SegmentOverlay {
    int firstFrame = 1, lastFrame = 1;  ///< clip range, source frame numbers, inclusive
    std::vector<int> cuts;              ///< first frame of each new segment (sorted ascending)
    std::vector<int> labels;            ///< colour index per segment (cuts.size() + 1 entries)
    QStringList names;                  ///< behaviour name per segment, drawn on its strip; may be empty
    std::vector<int> groundTruthCuts;   ///< human cuts, source frames; may be empty
    std::vector<bool> cutMatched;       ///< per cut: matched a ground-truth cut (may be empty)
    int selectedSegment = -1;           ///< segment index highlighted in every view, or -1

    int segmentCount() const { return int(cuts.size()) + 1; }
    /// First source frame of segment `s` (0 <= s < segmentCount()).
    int segmentStart(int s) const { return s == 0 ? firstFrame : cuts[std::size_t(s - 1)]; }
    /// Last source frame (inclusive) of segment `s`.
    int segmentEnd(int s) const { return s + 1 < segmentCount() ? cuts[std::size_t(s)] - 1 : lastFrame; }
    /// Segment holding source frame `frame` (frames outside the range map to the end segments).
    int segmentAt(int frame) const
    {
        int s = 0;
        while (s < int(cuts.size()) && frame >= cuts[std::size_t(s)]) ++s;
        return s;
    }
    QString nameOf(int s) const { return names.value(s); }
    /// Colour label of segment `s`: labels[s] when given, else the segment index itself.
    int labelOf(int s) const { return s >= 0 && s < int(labels.size()) ? labels[std::size_t(s)] : s; }
    /// Whether cut `c` matched a ground-truth cut; false when cutMatched is not filled in.
    bool isMatched(int c) const { return c >= 0 && c < int(cutMatched.size()) && cutMatched[std::size_t(c)]; }
    /// Unknown without a ground truth, else whether cut `c` matched one of its cuts.
    CutMatch matchOf(int c) const
    {
        return cutMatched.empty() ? CutMatch::Unknown : isMatched(c) ? CutMatch::Matched : CutMatch::Unmatched;
    }
};

} // namespace motioncuts
