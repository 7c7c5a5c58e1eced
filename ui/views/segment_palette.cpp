// SPDX-License-Identifier: MIT
#include "ui/views/segment_palette.h"

#include <QPainter>
#include <QPen>

#include <algorithm>
#include <array>

namespace motioncuts {

namespace {
constexpr std::array<QRgb, 10> kBase = {
    0xFFE69F00, // orange          (Okabe-Ito)
    0xFF56B4E9, // sky blue        (Okabe-Ito)
    0xFF009E73, // bluish green    (Okabe-Ito)
    0xFFF0E442, // yellow          (Okabe-Ito)
    0xFF0072B2, // blue            (Okabe-Ito)
    0xFFD55E00, // vermillion      (Okabe-Ito)
    0xFFCC79A7, // reddish purple  (Okabe-Ito)
    0xFF8C564B, // brown           (Tableau 10)
    0xFFE377C2, // pink            (Tableau 10)
    0xFFBCBD22, // olive           (Tableau 10)
};
} // namespace

int SegmentPalette::baseCount() { return int(kBase.size()); }

QColor SegmentPalette::colour(int label)
{
    if (label < 0) return QColor(0x9E, 0x9E, 0x9E);
    const int round = label / baseCount();
    QColor c = QColor::fromRgb(kBase[std::size_t(label % baseCount())]);
    // Later rounds alternate darker/lighter so neighbours in label order stay apart.
    for (int r = 0; r < round; ++r) c = (r % 2 == 0) ? c.darker(140) : c.lighter(160);
    return c;
}

QColor SegmentPalette::contrastingText(int label)
{
    const QColor c = colour(label);
    const double luma = 0.2126 * c.redF() + 0.7152 * c.greenF() + 0.0722 * c.blueF();
    return luma > 0.45 ? QColor(Qt::black) : QColor(Qt::white);
}

QColor SegmentPalette::cutColour(CutMatch match)
{
    switch (match) {
    case CutMatch::Matched: return QColor(0x1A, 0x1A, 0x1A);
    case CutMatch::Unmatched: return QColor(0xD5, 0x5E, 0x00); // Okabe-Ito vermillion
    case CutMatch::Unknown: break;
    }
    return QColor(0x55, 0x55, 0x55);
}

void SegmentPalette::drawCutHandle(QPainter& painter, const QRectF& handle, CutMatch match, const QColor& background)
{
    const QColor colour = cutColour(match);
    painter.setPen(QPen(colour, 1.4));
    painter.setBrush(match == CutMatch::Unmatched ? QBrush(background) : QBrush(colour));
    painter.drawRoundedRect(handle, 2, 2);
    if (match == CutMatch::Unmatched) {
        const double dx = std::min(2.5, handle.width() / 4), dy = std::min(3.0, handle.height() / 4);
        painter.drawLine(handle.topLeft() + QPointF(dx, dy), handle.bottomRight() - QPointF(dx, dy));
        painter.drawLine(handle.topRight() + QPointF(-dx, dy), handle.bottomLeft() + QPointF(dx, -dy));
    }
}

} // namespace motioncuts
