// SPDX-License-Identifier: MIT
#include "ui/views/timeline_widget.h"

#include "ui/views/cut_handle_drag.h"
#include "ui/views/ruler_ticks.h"
#include "ui/views/segment_palette.h"

#include <QFontMetricsF>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace motioncuts {

namespace {
constexpr double Margin = 10.0;
constexpr double RulerHeight = 16.0;
constexpr double HandleGrabPixels = 5.0;
} // namespace

TimelineWidget::TimelineWidget(QWidget* parent)
    : QWidget(parent)
{
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    setAccessibleName(tr("Timeline"));
    m_cutDrag = new CutHandleDrag(this);
    connect(m_cutDrag, &CutHandleDrag::cutDragStarted, this, &TimelineWidget::cutDragStarted);
    connect(m_cutDrag, &CutHandleDrag::cutDragMoved, this, &TimelineWidget::cutDragMoved);
    connect(m_cutDrag, &CutHandleDrag::cutDragFinished, this, &TimelineWidget::cutDragFinished);
    connect(m_cutDrag, &CutHandleDrag::cutClicked, this, &TimelineWidget::cutClicked);
}

QSize TimelineWidget::sizeHint() const { return {800, 62}; }
QSize TimelineWidget::minimumSizeHint() const { return {200, 62}; }

void TimelineWidget::setOverlay(const SegmentOverlay& overlay)
{
    // The drag's own edits come back with the same cuts; another set ends it.
    if (m_cutDrag->isArmed() && overlay.cuts.size() != m_overlay.cuts.size())
        m_cutDrag->abandon();
    m_overlay = overlay;
    update();
}

void TimelineWidget::setPlayhead(int frame)
{
    if (frame == m_playhead)
        return;
    m_playhead = frame;
    update();
}

void TimelineWidget::setFps(double fps)
{
    m_fps = fps > 0 ? fps : 120.0;
    update();
}

QRectF TimelineWidget::barRect() const
{
    return QRectF(Margin, RulerHeight + 8.0, width() - 2 * Margin, height() - RulerHeight - 16.0);
}

double TimelineWidget::frameToX(int frame) const
{
    const QRectF bar = barRect();
    const int span = std::max(1, m_overlay.lastFrame + 1 - m_overlay.firstFrame);
    return bar.left() + bar.width() * double(frame - m_overlay.firstFrame) / double(span);
}

int TimelineWidget::xToFrame(double x) const
{
    const QRectF bar = barRect();
    const int span = std::max(1, m_overlay.lastFrame + 1 - m_overlay.firstFrame);
    const int frame = m_overlay.firstFrame + int(std::lround((x - bar.left()) / std::max(1.0, bar.width()) * span));
    return std::clamp(frame, m_overlay.firstFrame, m_overlay.lastFrame);
}

int TimelineWidget::cutNear(double x) const
{
    int best = -1;
    double bestDistance = HandleGrabPixels;
    for (int i = 0; i < int(m_overlay.cuts.size()); ++i) {
        const double d = std::abs(frameToX(m_overlay.cuts[size_t(i)]) - x);
        if (d <= bestDistance) {
            bestDistance = d;
            best = i;
        }
    }
    return best;
}

void TimelineWidget::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QPalette pal = palette();
    p.fillRect(rect(), pal.color(QPalette::Window));
    const QRectF bar = barRect();

    // Ruler: ticks every "nice" number of seconds.
    p.setPen(pal.color(QPalette::WindowText));
    QFont small = font();
    small.setPointSizeF(std::max(7.0, small.pointSizeF() * 0.85));
    p.setFont(small);
    const double seconds = (m_overlay.lastFrame - m_overlay.firstFrame + 1) / m_fps;
    const QFontMetricsF metrics(small);
    const auto textWidth = [&metrics](const QString& text) { return metrics.horizontalAdvance(text); };
    for (const RulerTicks::Tick& tick : RulerTicks::layout(seconds, bar.left(), bar.width(), width(), RulerHeight, textWidth)) {
        p.drawLine(QPointF(tick.x, RulerHeight + 2), QPointF(tick.x, RulerHeight + 6));
        if (!tick.label.isEmpty())
            p.drawText(tick.label, Qt::AlignCenter | Qt::TextDontClip, tick.text);
    }

    // Segments in their label colours; the selected one drawn full strength, others softer.
    for (int s = 0; s < m_overlay.segmentCount(); ++s) {
        const double x0 = frameToX(m_overlay.segmentStart(s));
        const double x1 = frameToX(m_overlay.segmentEnd(s) + 1);
        QColor c = SegmentPalette::colour(m_overlay.labelOf(s));
        if (m_overlay.selectedSegment >= 0 && s != m_overlay.selectedSegment)
            c.setAlphaF(0.55);
        const QRectF strip(x0, bar.top(), x1 - x0, bar.height());
        p.fillRect(strip, c);
        // Its behaviour's name, where it fits: the label says what the colour means.
        const QString name = m_overlay.nameOf(s);
        if (!name.isEmpty() && p.fontMetrics().horizontalAdvance(name) + 6 <= strip.width()) {
            p.setPen(SegmentPalette::contrastingText(m_overlay.labelOf(s)));
            p.drawText(strip, Qt::AlignCenter, name);
        }
    }
    if (m_overlay.selectedSegment >= 0 && m_overlay.selectedSegment < m_overlay.segmentCount()) {
        const int s = m_overlay.selectedSegment;
        p.setPen(QPen(pal.color(QPalette::Highlight), 2.0));
        p.setBrush(Qt::NoBrush);
        p.drawRect(QRectF(frameToX(m_overlay.segmentStart(s)), bar.top(),
                          frameToX(m_overlay.segmentEnd(s) + 1) - frameToX(m_overlay.segmentStart(s)), bar.height()));
    }

    // Ground-truth cuts: hollow triangles under the bar.
    p.setPen(QPen(pal.color(QPalette::WindowText), 1.2));
    p.setBrush(Qt::NoBrush);
    for (int cut : m_overlay.groundTruthCuts) {
        const double x = frameToX(cut);
        QPainterPath tri;
        tri.moveTo(x, bar.bottom() + 1);
        tri.lineTo(x - 4, bar.bottom() + 7);
        tri.lineTo(x + 4, bar.bottom() + 7);
        tri.closeSubpath();
        p.drawPath(tri);
    }

    // Cuts: the plot's handles and colours (SegmentPalette), smaller.
    for (int i = 0; i < int(m_overlay.cuts.size()); ++i) {
        const double x = frameToX(m_overlay.cuts[size_t(i)]);
        const CutMatch match = m_overlay.matchOf(i);
        p.setPen(QPen(SegmentPalette::cutColour(match), m_cutDrag->isDragging() && i == m_cutDrag->cutIndex() ? 3.0 : 2.0));
        p.drawLine(QPointF(x, bar.top() - 3), QPointF(x, bar.bottom() + 1));
        SegmentPalette::drawCutHandle(p, QRectF(x - 4, bar.top() - 9, 8, 8), match, pal.color(QPalette::Window));
    }

    // Playhead.
    const double px = frameToX(m_playhead);
    p.setPen(QPen(QColor(250, 250, 250), 3.0));
    p.drawLine(QPointF(px, RulerHeight + 2), QPointF(px, bar.bottom() + 2));
    p.setPen(QPen(QColor(20, 20, 20), 1.5));
    p.drawLine(QPointF(px, RulerHeight + 2), QPointF(px, bar.bottom() + 2));
    if (hasFocus()) {
        p.setPen(QPen(pal.color(QPalette::Highlight), 1.0, Qt::DotLine));
        p.setBrush(Qt::NoBrush);
        p.drawRect(rect().adjusted(0, 0, -1, -1));
    }
}

void TimelineWidget::mousePressEvent(QMouseEvent* event)
{
    if (event->button() != Qt::LeftButton)
        return;
    const double x = event->position().x();
    const int cut = cutNear(x);
    if (cut >= 0) {
        m_cutDrag->press(cut, m_overlay.cuts[size_t(cut)], x);
    } else {
        m_seeking = true;
        emit seekRequested(xToFrame(x));
    }
    update();
}

void TimelineWidget::mouseMoveEvent(QMouseEvent* event)
{
    const double x = event->position().x();
    if (m_cutDrag->isArmed()) {
        if (m_cutDrag->moveTo(xToFrame(x), x))
            update();
    } else if (m_seeking) {
        emit seekRequested(xToFrame(x));
    } else {
        setCursor(cutNear(x) >= 0 ? Qt::SizeHorCursor : Qt::ArrowCursor);
    }
}

void TimelineWidget::mouseReleaseEvent(QMouseEvent* event)
{
    if (event->button() != Qt::LeftButton)
        return;
    m_cutDrag->release();
    m_seeking = false;
    update();
}

void TimelineWidget::keyPressEvent(QKeyEvent* event)
{
    switch (event->key()) {
    case Qt::Key_Home: emit seekRequested(m_overlay.firstFrame); break;
    case Qt::Key_End: emit seekRequested(m_overlay.lastFrame); break;
    case Qt::Key_Escape:
        if (!m_cutDrag->cancel()) {
            QWidget::keyPressEvent(event);
            return;
        }
        update();
        break;
    default: QWidget::keyPressEvent(event); return;
    }
}

} // namespace motioncuts
