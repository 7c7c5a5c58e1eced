// SPDX-License-Identifier: MIT
#include "ui/views/similarity_plot.h"

#include "ui/views/cut_handle_drag.h"
#include "ui/views/segment_palette.h"

#include <QApplication>
#include <QImage>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <algorithm>
#include <climits>
#include <cmath>
#include <stdexcept>

namespace motioncuts {

namespace {
constexpr double kLeftMargin = 64.0;  // value labels ("0.995") plus the rotated axis title
constexpr double kRightMargin = 12.0;
constexpr double kTopMargin = 32.0;    // marker strip: ground-truth circles, then cut handles
constexpr double kBottomMargin = 40.0; // two-line time axis labels
constexpr double kGroundTruthRowY = 8.0;
constexpr double kHandleTop = 14.0;
constexpr double kHandleHeight = 15.0;
constexpr double kHandleHalfWidth = 5.5;
constexpr double kMinVisibleFrames = 10.0;

const QColor kPlayhead(0x7B, 0x2C, 0xBF);

/// 1, 2, 5 x 10^k step so that ticks are at least `minPixels` apart.
double niceStep(double unitsPerPixel, double minPixels)
{
    const double raw = unitsPerPixel * minPixels;
    const double base = std::pow(10.0, std::floor(std::log10(std::max(raw, 1e-12))));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (base * m >= raw) return base * m;
    return base * 10.0;
}

/// The area under a dense curve as an image of `area` (widget coordinates): column x filled
/// from the envelope point at x down to `bottom`, premultiplied, in the colour of the segment
/// columnSegment[x - area.left()] (-1: none); the top pixel's alpha is its coverage.
QImage denseAreaImage(const QRect& area, double bottom, const QPolygonF& envelope, const std::vector<int>& columnSegment,
                      const std::vector<QRgb>& segmentColour)
{
    QImage image(area.size(), QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    const int rows = area.height();
    const auto stride = std::size_t(image.bytesPerLine() / 4);
    QRgb* bits = reinterpret_cast<QRgb*>(image.bits());
    for (const QPointF& point : envelope) {
        const int c = int(point.x()) - area.left();
        if (c < 0 || c >= area.width() || columnSegment[std::size_t(c)] < 0)
            continue;
        const QRgb colour = segmentColour[std::size_t(columnSegment[std::size_t(c)])];
        const double yTop = point.y() - area.top(), yBottom = bottom - area.top();
        for (int r = std::max(0, int(std::floor(yTop))); r < rows && r < yBottom; ++r) {
            const double coverage = std::clamp(std::min(r + 1.0, yBottom) - std::max(double(r), yTop), 0.0, 1.0);
            const int alpha = int(std::lround(qAlpha(colour) * coverage));
            const QRgb pixel = qRgba(qRed(colour), qGreen(colour), qBlue(colour), alpha);
            bits[std::size_t(r) * stride + std::size_t(c)] = qPremultiply(pixel);
        }
    }
    return image;
}

} // namespace

SimilarityPlot::SimilarityPlot(QWidget* parent) : QWidget(parent), m_playhead(INT_MIN)
{
    setMouseTracking(true);
    setFocusPolicy(Qt::WheelFocus);
    setAttribute(Qt::WA_OpaquePaintEvent);
    m_cutDrag = new CutHandleDrag(this);
    connect(m_cutDrag, &CutHandleDrag::cutDragStarted, this, &SimilarityPlot::cutDragStarted);
    connect(m_cutDrag, &CutHandleDrag::cutDragMoved, this, &SimilarityPlot::cutDragMoved);
    connect(m_cutDrag, &CutHandleDrag::cutDragFinished, this, &SimilarityPlot::cutDragFinished);
    connect(m_cutDrag, &CutHandleDrag::cutClicked, this, &SimilarityPlot::cutClicked);
    resetView();
}

void SimilarityPlot::setCurve(std::vector<float> values, std::vector<int> frameNumbers)
{
    if (values.size() != frameNumbers.size())
        throw std::invalid_argument("SimilarityPlot::setCurve: values and frameNumbers differ in size");
    const bool rangeChanged = !m_hasOverlay
        && (m_frames.empty() != frameNumbers.empty()
            || (!m_frames.empty() && (m_frames.front() != frameNumbers.front() || m_frames.back() != frameNumbers.back())));
    m_values = std::move(values);
    m_frames = std::move(frameNumbers);
    if (rangeChanged) resetView();
    update();
}

void SimilarityPlot::setOverlay(const SegmentOverlay& overlay)
{
    const bool rangeChanged = !m_hasOverlay || overlay.firstFrame != m_overlay.firstFrame
        || overlay.lastFrame != m_overlay.lastFrame;
    // The drag's own edits come back as overlays with the same cuts; only another set of
    // cuts (e.g. a worker result replacing them) ends the drag.
    if (m_drag == DragMode::Cut && overlay.cuts.size() != m_overlay.cuts.size()) {
        m_drag = DragMode::None;
        m_cutDrag->abandon();
    }
    m_overlay = overlay;
    m_hasOverlay = true;
    if (rangeChanged) resetView();
    update();
}

void SimilarityPlot::setPlayhead(int frame)
{
    if (frame == m_playhead) return;
    m_playhead = frame;
    update();
}

void SimilarityPlot::setFrameRate(double fps)
{
    if (!(fps > 0.0)) throw std::invalid_argument("SimilarityPlot::setFrameRate: fps must be > 0");
    m_fps = fps;
    update();
}

int SimilarityPlot::rangeFirst() const
{
    if (m_hasOverlay) return m_overlay.firstFrame;
    return m_frames.empty() ? 1 : m_frames.front();
}

int SimilarityPlot::rangeLast() const
{
    if (m_hasOverlay) return std::max(m_overlay.lastFrame, m_overlay.firstFrame);
    return m_frames.empty() ? 1 : std::max(m_frames.back(), m_frames.front());
}

void SimilarityPlot::resetView()
{
    // Frame f covers [f - 0.5, f + 0.5], so the whole clip spans first - 0.5 .. last + 0.5.
    m_viewStart = rangeFirst() - 0.5;
    m_viewEnd = rangeLast() + 0.5;
    update();
}

void SimilarityPlot::clampView()
{
    const double lo = rangeFirst() - 0.5, hi = rangeLast() + 0.5;
    double span = std::clamp(m_viewEnd - m_viewStart, std::min(kMinVisibleFrames, hi - lo), hi - lo);
    double start = std::clamp(m_viewStart, lo, hi - span);
    m_viewStart = start;
    m_viewEnd = start + span;
}

QRectF SimilarityPlot::plotRect() const
{
    return QRectF(kLeftMargin, kTopMargin, std::max(1.0, width() - kLeftMargin - kRightMargin),
        std::max(1.0, height() - kTopMargin - kBottomMargin));
}

double SimilarityPlot::xForFrame(double frame) const
{
    const QRectF r = plotRect();
    return r.left() + (frame - m_viewStart) / (m_viewEnd - m_viewStart) * r.width();
}

double SimilarityPlot::frameAtXExact(double x) const
{
    const QRectF r = plotRect();
    return m_viewStart + (x - r.left()) / r.width() * (m_viewEnd - m_viewStart);
}

int SimilarityPlot::frameAtX(double x) const
{
    return std::clamp(int(std::lround(frameAtXExact(x))), rangeFirst(), rangeLast());
}

QRectF SimilarityPlot::handleRect(int cutIndex) const
{
    // The cut is the boundary before its first frame.
    const double x = xForFrame(m_overlay.cuts[std::size_t(cutIndex)] - 0.5);
    return QRectF(x - kHandleHalfWidth, kHandleTop, 2 * kHandleHalfWidth, kHandleHeight);
}

QPointF SimilarityPlot::cutHandleCentre(int cutIndex) const
{
    if (cutIndex < 0 || cutIndex >= int(m_overlay.cuts.size()))
        throw std::invalid_argument("SimilarityPlot::cutHandleCentre: no such cut");
    return handleRect(cutIndex).center();
}

int SimilarityPlot::cutAt(const QPointF& pos) const
{
    const QRectF plot = plotRect();
    int best = -1;
    double bestDistance = 1e9;
    for (int c = 0; c < int(m_overlay.cuts.size()); ++c) {
        const QRectF handle = handleRect(c).adjusted(-2, -2, 2, 2);
        const double dx = std::abs(pos.x() - handle.center().x());
        const bool onHandle = handle.contains(pos);
        const bool onLine = dx <= 3.0 && pos.y() >= plot.top() && pos.y() <= plot.bottom();
        if ((onHandle || onLine) && dx < bestDistance) {
            best = c;
            bestDistance = dx;
        }
    }
    return best;
}

int SimilarityPlot::clampedCutFrame(int cutIndex, int frame) const
{
    const auto& cuts = m_overlay.cuts;
    // A cut is the first frame of a segment: it stays at least one frame after the previous
    // cut (or the clip start) and one frame before the next cut; the last may reach lastFrame.
    const int lo = cutIndex > 0 ? cuts[std::size_t(cutIndex - 1)] + 1 : rangeFirst() + 1;
    const int hi = cutIndex + 1 < int(cuts.size()) ? cuts[std::size_t(cutIndex + 1)] - 1 : rangeLast();
    return lo > hi ? cuts[std::size_t(cutIndex)] : std::clamp(frame, lo, hi);
}

void SimilarityPlot::zoomAround(double frame, double factor)
{
    m_viewStart = frame - (frame - m_viewStart) * factor;
    m_viewEnd = frame + (m_viewEnd - frame) * factor;
    clampView();
    update();
}

void SimilarityPlot::panByPixels(double dx)
{
    const double framesPerPixel = (m_viewEnd - m_viewStart) / plotRect().width();
    m_viewStart -= dx * framesPerPixel;
    m_viewEnd -= dx * framesPerPixel;
    clampView();
    update();
}

void SimilarityPlot::mousePressEvent(QMouseEvent* event)
{
    const QPointF pos = event->position();
    m_pressPos = pos;
    if (event->button() == Qt::MiddleButton || event->button() == Qt::RightButton) {
        m_drag = DragMode::Pan;
        m_panLastX = pos.x();
        setCursor(Qt::ClosedHandCursor);
        return;
    }
    if (event->button() != Qt::LeftButton) return;
    const int cut = cutAt(pos);
    if (cut >= 0) {
        m_drag = DragMode::Cut;
        m_cutDrag->press(cut, m_overlay.cuts[std::size_t(cut)], pos.x());
        return;
    }
    if (pos.x() >= plotRect().left() && pos.x() <= plotRect().right()) {
        m_drag = DragMode::Seek;
        m_lastSeek = frameAtX(pos.x());
        emit seekRequested(m_lastSeek);
    }
}

void SimilarityPlot::mouseMoveEvent(QMouseEvent* event)
{
    const QPointF pos = event->position();
    switch (m_drag) {
    case DragMode::Pan:
        panByPixels(pos.x() - m_panLastX);
        m_panLastX = pos.x();
        return;
    case DragMode::Seek: {
        const int frame = frameAtX(pos.x());
        if (frame != m_lastSeek) {
            m_lastSeek = frame;
            emit seekRequested(frame);
        }
        return;
    }
    case DragMode::Cut: {
        // Frame under the cursor is the new first frame of the segment right of the line.
        const int cut = m_cutDrag->cutIndex();
        const int frame = clampedCutFrame(cut, int(std::lround(frameAtXExact(pos.x()) + 0.5)));
        if (m_cutDrag->moveTo(frame, pos.x())) {
            m_overlay.cuts[std::size_t(cut)] = frame;
            update();
        }
        return;
    }
    case DragMode::None:
        setCursor(cutAt(pos) >= 0 ? Qt::SizeHorCursor : Qt::ArrowCursor);
        return;
    }
}

void SimilarityPlot::mouseReleaseEvent(QMouseEvent* event)
{
    const DragMode mode = m_drag;
    m_drag = DragMode::None;
    if (mode == DragMode::Pan) {
        setCursor(cutAt(event->position()) >= 0 ? Qt::SizeHorCursor : Qt::ArrowCursor);
        return;
    }
    if (mode == DragMode::Cut) m_cutDrag->release();
}

void SimilarityPlot::mouseDoubleClickEvent(QMouseEvent* event)
{
    if (event->button() == Qt::LeftButton && cutAt(event->position()) < 0) resetView();
}

void SimilarityPlot::wheelEvent(QWheelEvent* event)
{
    const QPoint delta = event->angleDelta();
    const bool horizontal = std::abs(delta.x()) > std::abs(delta.y());
    if ((event->modifiers() & Qt::ShiftModifier) || horizontal) {
        const int d = horizontal ? delta.x() : delta.y();
        panByPixels(d / 120.0 * plotRect().width() * 0.1);
    } else if (delta.y() != 0) {
        // One notch (120) zooms by 1.25, centred on the frame under the mouse.
        zoomAround(frameAtXExact(event->position().x()), std::pow(1.25, -delta.y() / 120.0));
    }
    event->accept();
}

void SimilarityPlot::keyPressEvent(QKeyEvent* event)
{
    if (event->key() == Qt::Key_0 && (event->modifiers() & Qt::ControlModifier)) {
        resetView();
        return;
    }
    if (event->key() == Qt::Key_Escape && m_drag == DragMode::Cut) {
        // Cancel: put the cut back and close the drag as a no-op.
        m_overlay.cuts[std::size_t(m_cutDrag->cutIndex())] = m_cutDrag->originFrame();
        m_drag = DragMode::None;
        m_cutDrag->cancel();
        update();
        return;
    }
    QWidget::keyPressEvent(event);
}

void SimilarityPlot::leaveEvent(QEvent* event)
{
    if (m_drag == DragMode::None) unsetCursor();
    QWidget::leaveEvent(event);
}

void SimilarityPlot::drawTimeAxis(QPainter& p, const QRectF& plot) const
{
    const double framesPerPixel = (m_viewEnd - m_viewStart) / plot.width();
    const double step = std::max(1.0, niceStep(framesPerPixel, 80.0));
    const double first = std::ceil(m_viewStart / step) * step;
    const QFontMetrics fm = p.fontMetrics();
    p.setPen(QColor(0x40, 0x40, 0x40));
    p.drawLine(plot.bottomLeft(), plot.bottomRight());
    for (double f = first; f <= m_viewEnd; f += step) {
        const double x = xForFrame(f);
        if (x < plot.left() - 0.5 || x > plot.right() + 0.5) continue;
        p.setPen(QColor(0xE4, 0xE4, 0xE4));
        p.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
        p.setPen(QColor(0x40, 0x40, 0x40));
        p.drawLine(QPointF(x, plot.bottom()), QPointF(x, plot.bottom() + 4));
        const QString frameText = QString::number(qint64(std::llround(f)));
        const double seconds = (f - rangeFirst()) / m_fps;
        const int decimals = step / m_fps >= 1.0 ? 0 : (step / m_fps >= 0.1 ? 1 : 2);
        const QString timeText = QString::number(seconds, 'f', decimals) + QStringLiteral(" s");
        p.drawText(QPointF(x - fm.horizontalAdvance(frameText) / 2.0, plot.bottom() + 5 + fm.ascent()), frameText);
        p.setPen(QColor(0x80, 0x80, 0x80));
        p.drawText(QPointF(x - fm.horizontalAdvance(timeText) / 2.0, plot.bottom() + 5 + fm.height() + fm.ascent()), timeText);
    }
}

void SimilarityPlot::drawValueAxis(QPainter& p, const QRectF& plot, double lo, double hi) const
{
    const double step = niceStep((hi - lo) / plot.height(), 28.0);
    const QFontMetrics fm = p.fontMetrics();
    const int decimals = std::max(0, int(-std::floor(std::log10(step))));
    for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9; v += step) {
        const double y = plot.bottom() - (v - lo) / (hi - lo) * plot.height();
        p.setPen(QColor(0xE4, 0xE4, 0xE4));
        p.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
        p.setPen(QColor(0x40, 0x40, 0x40));
        const QString text = QString::number(v, 'f', decimals);
        p.drawText(QPointF(plot.left() - 6 - fm.horizontalAdvance(text), y + fm.ascent() / 2.0 - 1), text);
    }
    p.drawLine(plot.topLeft(), plot.bottomLeft());
    p.save();
    // Rotated, the glyphs reach `ascent` to the left of the baseline: keep them clear of the
    // widget edge and of the value labels.
    p.translate(fm.ascent() + 2, plot.center().y());
    p.rotate(-90);
    const QString label = QStringLiteral("w(i, i+1)");
    p.drawText(QPointF(-fm.horizontalAdvance(label) / 2.0, 0), label);
    p.restore();
}

void SimilarityPlot::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), palette().color(QPalette::Base));
    const QRectF plot = plotRect();
    const double top = plot.top(), bottom = plot.bottom();

    // Value range from the data, padded; the curve sits near 1 with dips at transitions.
    double lo = 0.0, hi = 1.0;
    if (!m_values.empty()) {
        const auto [mn, mx] = std::minmax_element(m_values.begin(), m_values.end());
        lo = *mn;
        hi = *mx;
        const double pad = std::max(1e-6, (hi - lo) * 0.08);
        lo = lo - pad < 0.0 && lo >= 0.0 ? 0.0 : lo - pad;
        hi += pad;
    }
    auto yFor = [&](double v) { return bottom - (v - lo) / (hi - lo) * plot.height(); };

    // Segment bands, full height and light; the selected one stronger.
    p.setRenderHint(QPainter::Antialiasing, false);
    auto segmentX = [&](int s, double& x0, double& x1) {
        x0 = std::clamp(xForFrame(m_overlay.segmentStart(s) - 0.5), plot.left(), plot.right());
        x1 = std::clamp(xForFrame(m_overlay.segmentEnd(s) + 0.5), plot.left(), plot.right());
    };
    if (m_hasOverlay) {
        for (int s = 0; s < m_overlay.segmentCount(); ++s) {
            double x0, x1;
            segmentX(s, x0, x1);
            if (x1 <= x0) continue;
            QColor c = SegmentPalette::colour(m_overlay.labelOf(s));
            c.setAlpha(s == m_overlay.selectedSegment ? 90 : 38);
            p.fillRect(QRectF(x0, top, x1 - x0, plot.height()), c);
        }
    }
    drawValueAxis(p, plot, lo, hi);
    drawTimeAxis(p, plot);

    // The curve. With more points than pixel columns it is reduced to each column's min and
    // max: the outline becomes one vertical span per column and the filled area the upper
    // envelope, so painting costs O(columns) whatever the zoom (a zig-zag polygon through
    // every min and max costs the antialiasing rasteriser seconds on an hour of capture).
    QPolygonF line;              // sparse: every point; dense: the upper envelope
    std::vector<QLineF> spans;   // dense only: min..max per column, joined to the previous
    if (!m_frames.empty()) {
        const auto begin = std::lower_bound(m_frames.begin(), m_frames.end(), int(std::floor(m_viewStart)));
        const auto end = std::upper_bound(m_frames.begin(), m_frames.end(), int(std::ceil(m_viewEnd)));
        std::size_t k0 = std::size_t(begin - m_frames.begin());
        std::size_t k1 = std::size_t(end - m_frames.begin());
        if (k0 > 0) --k0; // one point past each edge so the line reaches the border
        if (k1 < m_frames.size()) ++k1;
        const bool dense = double(k1 - k0) > plot.width();
        line.reserve(int(std::min<std::size_t>(k1 - k0, std::size_t(plot.width() + 4))));
        int column = INT_MIN;
        // joinTo: the last value of the column before the current one, so that each span
        // reaches it and a steep stretch of curve stays connected.
        double colMin = 0, colMax = 0, last = 0, joinTo = 0;
        bool hasPrevious = false;
        auto flush = [&]() {
            if (column == INT_MIN) return;
            line << QPointF(column, yFor(colMax));
            const double a = hasPrevious ? std::max(colMax, joinTo) : colMax;
            const double b = hasPrevious ? std::min(colMin, joinTo) : colMin;
            spans.emplace_back(QPointF(column + 0.5, yFor(a)), QPointF(column + 0.5, yFor(b)));
        };
        if (dense)
            spans.reserve(std::size_t(plot.width() + 4));
        for (std::size_t k = k0; k < k1; ++k) {
            const double x = xForFrame(m_frames[k]);
            const double v = m_values[k];
            if (!dense) {
                line << QPointF(x, yFor(v));
                continue;
            }
            const int c = int(std::floor(x));
            if (c != column) {
                flush();
                hasPrevious = column != INT_MIN;
                joinTo = last;
                column = c;
                colMin = colMax = v;
            } else {
                colMin = std::min(colMin, v);
                colMax = std::max(colMax, v);
            }
            last = v;
        }
        if (dense) flush();
    }

    p.save();
    p.setClipRect(plot);
    p.setRenderHint(QPainter::Antialiasing, true);
    if (line.size() >= 2) {
        // The area under the curve: one polygon per segment, made of the points over it only.
        auto areaBetween = [&](double x0, double x1) {
            const auto first = std::lower_bound(line.begin(), line.end(), x0,
                                                [](const QPointF& q, double x) { return q.x() < x; });
            const auto last = std::upper_bound(line.begin(), line.end(), x1,
                                               [](double x, const QPointF& q) { return x < q.x(); });
            // One point past each end, so that the clipped polygon reaches the segment's edges.
            QPolygonF area(first == line.begin() ? first : first - 1, last == line.end() ? last : last + 1);
            if (area.size() >= 2)
                area << QPointF(area.back().x(), bottom) << QPointF(area.front().x(), bottom);
            return area;
        };
        p.setPen(Qt::NoPen);
        if (!spans.empty()) {
            // Dense: the area is one column of pixels per envelope point, written into an image
            // and drawn in one blit. Filled as polygons it took ~30 ms at whole-hour zoom: the
            // antialiasing rasteriser crosses the jagged envelope on every scan line, and Qt
            // hands each big fill to its thread pool (a futex wake-up per part).
            const QRect area = plot.toAlignedRect();
            // Without an overlay every column is "segment" 0, in the plain fill colour.
            std::vector<int> columnSegment(std::size_t(std::max(area.width(), 0)), m_hasOverlay ? -1 : 0);
            std::vector<QRgb> segmentColour;
            if (!m_hasOverlay)
                segmentColour.push_back(QColor(0xB0, 0xC4, 0xDE, 140).rgba());
            for (int s = 0; m_hasOverlay && s < m_overlay.segmentCount(); ++s) {
                QColor colour = SegmentPalette::colour(m_overlay.labelOf(s));
                colour.setAlpha(s == m_overlay.selectedSegment ? 230 : 170);
                segmentColour.push_back(colour.rgba());
                double x0, x1;
                segmentX(s, x0, x1);
                // A column belongs to the segment its centre is in.
                const int first = std::max(0, int(std::ceil(x0 - 0.5)) - area.left());
                for (int c = first; c < area.width() && area.left() + c + 0.5 < x1; ++c)
                    columnSegment[std::size_t(c)] = s;
            }
            p.drawImage(area.topLeft(), denseAreaImage(area, bottom, line, columnSegment, segmentColour));
        } else if (m_hasOverlay) {
            for (int s = 0; s < m_overlay.segmentCount(); ++s) {
                double x0, x1;
                segmentX(s, x0, x1);
                if (x1 <= x0) continue;
                p.save();
                p.setClipRect(QRectF(x0, top, x1 - x0, plot.height()), Qt::IntersectClip);
                QColor c = SegmentPalette::colour(m_overlay.labelOf(s));
                c.setAlpha(s == m_overlay.selectedSegment ? 230 : 170);
                p.setBrush(c);
                p.drawPolygon(areaBetween(x0, x1));
                p.restore();
            }
        } else {
            p.setBrush(QColor(0xB0, 0xC4, 0xDE, 140));
            p.drawPolygon(areaBetween(plot.left() - 1, plot.right() + 1));
        }
        p.setBrush(Qt::NoBrush);
        if (spans.empty()) {
            p.setPen(QPen(QColor(0x20, 0x20, 0x20), 1.4));
            p.drawPolyline(line);
        } else {
            p.setRenderHint(QPainter::Antialiasing, false); // pixel-aligned columns
            p.setPen(QPen(QColor(0x20, 0x20, 0x20), 1.0));
            p.drawLines(spans.data(), int(spans.size()));
            p.setRenderHint(QPainter::Antialiasing, true);
        }
    }
    // Each segment's behaviour name at the foot of its band, on the filled curve, where it fits.
    if (m_hasOverlay && !m_frames.empty()) {
        for (int s = 0; s < m_overlay.segmentCount(); ++s) {
            double x0, x1;
            segmentX(s, x0, x1);
            const QString name = m_overlay.nameOf(s);
            if (name.isEmpty() || p.fontMetrics().horizontalAdvance(name) + 8 > x1 - x0)
                continue;
            p.setPen(SegmentPalette::contrastingText(m_overlay.labelOf(s)));
            p.drawText(QRectF(x0, top, x1 - x0, plot.height() - 3), Qt::AlignHCenter | Qt::AlignBottom, name);
        }
    }
    if (m_hasOverlay && m_overlay.selectedSegment >= 0 && m_overlay.selectedSegment < m_overlay.segmentCount()) {
        double x0, x1;
        segmentX(m_overlay.selectedSegment, x0, x1);
        p.setPen(QPen(SegmentPalette::colour(m_overlay.labelOf(m_overlay.selectedSegment)).darker(150), 2.0));
        p.setBrush(Qt::NoBrush);
        p.drawRect(QRectF(x0 + 1, top + 1, x1 - x0 - 2, plot.height() - 2));
    }
    p.restore();

    if (m_values.empty()) {
        p.setPen(QColor(0x80, 0x80, 0x80));
        p.drawText(plot, Qt::AlignCenter, tr("No similarity curve yet"));
    }
    if (!m_hasOverlay) return;

    p.setRenderHint(QPainter::Antialiasing, true);
    // Ground truth: dashed line, hollow circle in the top strip (the paper's Fig. 5 circles).
    for (int g : m_overlay.groundTruthCuts) {
        const double x = xForFrame(g - 0.5);
        if (x < plot.left() - 6 || x > plot.right() + 6) continue;
        QPen dashed(QColor(0x30, 0x30, 0x30), 1.2, Qt::DashLine);
        p.setPen(dashed);
        p.drawLine(QPointF(x, kGroundTruthRowY + 5), QPointF(x, bottom));
        p.setPen(QPen(QColor(0x30, 0x30, 0x30), 1.5));
        p.setBrush(palette().color(QPalette::Base));
        p.drawEllipse(QPointF(x, kGroundTruthRowY), 4.5, 4.5);
    }
    // Reported cuts: solid line + handle; shape and colour both tell matched from unmatched.
    for (int c = 0; c < int(m_overlay.cuts.size()); ++c) {
        const QRectF handle = handleRect(c);
        const double x = handle.center().x();
        if (x < plot.left() - 8 || x > plot.right() + 8) continue;
        const CutMatch match = m_overlay.matchOf(c);
        const bool dragged = m_cutDrag->isDragging() && c == m_cutDrag->cutIndex();
        p.setPen(QPen(SegmentPalette::cutColour(match), dragged ? 3.0 : 2.0));
        p.drawLine(QPointF(x, handle.bottom()), QPointF(x, bottom));
        SegmentPalette::drawCutHandle(p, handle, match, palette().color(QPalette::Base));
    }
    // Playhead with a triangle on the time axis.
    if (m_playhead != INT_MIN) {
        const double x = xForFrame(m_playhead);
        if (x >= plot.left() - 0.5 && x <= plot.right() + 0.5) {
            p.setPen(QPen(kPlayhead, 1.6));
            p.drawLine(QPointF(x, top), QPointF(x, bottom));
            p.setBrush(kPlayhead);
            p.setPen(Qt::NoPen);
            p.drawPolygon(QPolygonF({QPointF(x - 5, bottom + 7), QPointF(x + 5, bottom + 7), QPointF(x, bottom)}));
        }
    }
}

} // namespace motioncuts
