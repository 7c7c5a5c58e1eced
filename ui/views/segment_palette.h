// SPDX-License-Identifier: MIT
#pragma once

#include "ui/views/segment_overlay.h"

#include <QColor>

class QPainter;
class QRectF;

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

    /// The one cut style of every view: near-black for a matched cut, vermillion for an
    /// unmatched one, grey without ground truth.
    static QColor cutColour(CutMatch match);
    /// A cut's handle in `handle`: filled, or (unmatched) hollow on `background` with a
    /// cross, so shape tells matched from unmatched without colour.
    static void drawCutHandle(QPainter& painter, const QRectF& handle, CutMatch match, const QColor& background);
};

} // namespace motioncuts
