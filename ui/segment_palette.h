// SPDX-License-Identifier: MIT
#pragma once

#include <QColor>

namespace motioncuts {

/// Distinct, colour-blind friendly colours for segment labels. The first seven are the
/// Okabe-Ito palette (without black); then three Tableau 10 colours (brown, pink, olive)
/// that stay apart from those. Labels past the table repeat it, darker each round, so any
/// non-negative label gets a colour. Negative labels get neutral grey.
class SegmentPalette {
public:
    /// Number of distinct base colours before the palette repeats.
    static int baseCount();
    /// Fill colour for `label` (opaque).
    static QColor colour(int label);
    /// A colour for text/lines drawn on top of colour(label): black or white by luminance.
    static QColor contrastingText(int label);
};

} // namespace motioncuts
