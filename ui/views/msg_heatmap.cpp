// SPDX-License-Identifier: MIT
#include "ui/views/msg_heatmap.h"

#include "core/graph/banded_matrix.h"
#include "ui/views/segment_palette.h"
#include "ui/workers/background_pool.h"
#include "ui/workers/background_release.h"

#include <QApplication>
#include <QMouseEvent>
#include <QPainter>
#include <QPointer>
#include <QToolTip>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace motioncuts {

namespace {
constexpr double kLeft = 50.0, kTop = 20.0, kBottom = 34.0, kLegendWidth = 70.0, kRightPad = 6.0;
const QColor kGroundTruth(0xFF, 0xFF, 0xFF);

double niceStep(double raw)
{
    const double base = std::pow(10.0, std::floor(std::log10(std::max(raw, 1e-12))));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (base * m >= raw) return base * m;
    return base * 10.0;
}
} // namespace

MsgHeatmap::MsgHeatmap(QWidget* parent) : QWidget(parent)
{
    setMouseTracking(true);
    setAttribute(Qt::WA_OpaquePaintEvent);
    m_legendBar = QImage(1, 256, QImage::Format_RGB32);
    for (int k = 0; k < 256; ++k) m_legendBar.setPixel(0, 255 - k, ColourMap::viridis(k / 255.0));
}

void MsgHeatmap::setGraph(std::shared_ptr<const BandedMatrix> w, std::vector<int> frameNumbers)
{
    if (w && std::size_t(w->size()) != frameNumbers.size())
        throw std::invalid_argument("MsgHeatmap::setGraph: frameNumbers must have one entry per row of W");
    releaseInBackground(std::exchange(m_w, std::move(w)));
    m_frames = m_w ? std::move(frameNumbers) : std::vector<int>{};
    rebuild();
}

void MsgHeatmap::setOverlay(const SegmentOverlay& overlay)
{
    m_overlay = overlay;
    m_hasOverlay = true;
    update();
}

void MsgHeatmap::setLogScale(bool logScale)
{
    if (logScale == m_logScale) return;
    m_logScale = logScale;
    rebuild();
}

void MsgHeatmap::setPlayhead(int frame)
{
    if (frame == m_playhead) return;
    m_playhead = frame;
    update();
}

void MsgHeatmap::rebuild()
{
    const std::uint64_t job = m_build.start();
    if (!m_w || m_w->size() == 0) {
        install(job, HeatmapImage());
        return;
    }
    HeatmapImage::Options options;
    options.scale = m_logScale ? ColourMap::Scale::Log : ColourMap::Scale::Linear;
    options.reduction = HeatmapImage::Reduction::Max; // thin structures survive downsampling
    // The build reads every band entry: ~1 ms per million. A long clip's W (an hour at 30 fps,
    // sigma 5 s: 150 million) would hold the GUI thread for most of a second, so it is built
    // on the pool and shown when done (the previous image meanwhile); a newer graph wins.
    if (std::size_t(m_w->size()) * std::size_t(m_w->bandwidth() + 1) <= kSynchronousEntries) {
        install(job, HeatmapImage::build(*m_w, options));
        return;
    }
    m_heatmap = HeatmapImage(); // the old image's layout does not fit the new W
    m_scaled = QImage();
    m_lastHoverRow = m_lastHoverColumn = -1;
    update();
    QPointer<MsgHeatmap> self(this);
    (void)QtConcurrent::run(backgroundPool(), [self, job, w = m_w, options] {
        HeatmapImage image = HeatmapImage::build(*w, options);
        QMetaObject::invokeMethod(qApp, [self, job, image = std::move(image)]() mutable {
            if (self)
                self->install(job, std::move(image));
        }, Qt::QueuedConnection);
    });
}

void MsgHeatmap::install(std::uint64_t job, HeatmapImage image)
{
    if (!m_build.isCurrent(job))
        return;
    m_heatmap = std::move(image);
    m_scaled = QImage();
    m_lastHoverRow = m_lastHoverColumn = -1;
    update();
    emit heatmapReady();
}

QRectF MsgHeatmap::imageRect() const
{
    const double availW = width() - kLeft - kLegendWidth - kRightPad;
    const double availH = height() - kTop - kBottom;
    const double side = std::floor(std::max(1.0, std::min(availW, availH)));
    return QRectF(kLeft, kTop, side, side);
}

double MsgHeatmap::axisOffset(double index) const
{
    const int n = std::max(1, m_heatmap.frameCount());
    return index / n * imageRect().width();
}

QPointF MsgHeatmap::cellCentre(int row, int column) const
{
    const QRectF r = imageRect();
    return {r.left() + axisOffset(column + 0.5), r.top() + axisOffset(row + 0.5)};
}

double MsgHeatmap::edgeBefore(int frame) const
{
    return double(std::lower_bound(m_frames.begin(), m_frames.end(), frame) - m_frames.begin());
}

bool MsgHeatmap::cellAt(const QPointF& pos, int& row, int& column) const
{
    const QRectF r = imageRect();
    const int n = m_heatmap.frameCount();
    if (n == 0 || !r.contains(pos)) return false;
    column = std::clamp(int((pos.x() - r.left()) / r.width() * n), 0, n - 1);
    row = std::clamp(int((pos.y() - r.top()) / r.height() * n), 0, n - 1);
    return true;
}

void MsgHeatmap::mouseMoveEvent(QMouseEvent* event)
{
    int row = 0, column = 0;
    if (!cellAt(event->position(), row, column)) {
        if (m_lastHoverRow >= 0) {
            m_lastHoverRow = m_lastHoverColumn = -1;
            QToolTip::hideText();
            emit hoverEnded();
        }
        return;
    }
    if (row == m_lastHoverRow && column == m_lastHoverColumn) return;
    m_lastHoverRow = row;
    m_lastHoverColumn = column;
    const double value = (*m_w)(row, column);
    const int fi = m_frames[std::size_t(row)], fj = m_frames[std::size_t(column)];
    QToolTip::showText(event->globalPosition().toPoint(),
        tr("frame %1, frame %2, W = %3").arg(fi).arg(fj).arg(value, 0, 'g', 4), this);
    emit hovered(fi, fj, value);
}

void MsgHeatmap::mousePressEvent(QMouseEvent* event)
{
    int row = 0, column = 0;
    if (event->button() == Qt::LeftButton && cellAt(event->position(), row, column))
        emit seekRequested(m_frames[std::size_t(column)]);
}

void MsgHeatmap::leaveEvent(QEvent* event)
{
    if (m_lastHoverRow >= 0) {
        m_lastHoverRow = m_lastHoverColumn = -1;
        emit hoverEnded();
    }
    QWidget::leaveEvent(event);
}

void MsgHeatmap::resizeEvent(QResizeEvent* event)
{
    m_scaled = QImage();
    QWidget::resizeEvent(event);
}

void MsgHeatmap::drawAxes(QPainter& p, const QRectF& r) const
{
    const int n = m_heatmap.frameCount();
    if (n == 0 || m_frames.empty()) return;
    const QFontMetrics fm = p.fontMetrics();
    const double span = m_frames.back() - m_frames.front();
    const double step = niceStep(std::max(1.0, span) / std::max(1.0, r.width() / 70.0));
    p.setPen(QColor(0x40, 0x40, 0x40));
    for (double f = std::ceil(m_frames.front() / step) * step; f <= m_frames.back(); f += step) {
        const double offset = axisOffset(edgeBefore(int(f)) + 0.5);
        const QString text = QString::number(qint64(f));
        const double x = r.left() + offset, y = r.top() + offset;
        p.drawLine(QPointF(x, r.bottom()), QPointF(x, r.bottom() + 4));
        p.drawText(QPointF(x - fm.horizontalAdvance(text) / 2.0, r.bottom() + 5 + fm.ascent()), text);
        p.drawLine(QPointF(r.left() - 4, y), QPointF(r.left(), y));
        p.drawText(QPointF(r.left() - 6 - fm.horizontalAdvance(text), y + fm.ascent() / 2.0 - 1), text);
    }
    const QString caption = tr("frame j");
    p.drawText(QPointF(r.center().x() - fm.horizontalAdvance(caption) / 2.0, r.bottom() + 6 + fm.height() + fm.ascent() - 2), caption);
}

void MsgHeatmap::drawLegend(QPainter& p, const QRectF& area) const
{
    const QRectF bar(area.left() + 10, area.top() + 16, 14, std::max(20.0, area.height() - 24));
    p.drawImage(bar, m_legendBar);
    p.setPen(QColor(0x40, 0x40, 0x40));
    p.setBrush(Qt::NoBrush);
    p.drawRect(bar);
    const QFontMetrics fm = p.fontMetrics();
    p.drawText(QPointF(bar.left(), area.top() + fm.ascent()), m_logScale ? tr("W (log)") : tr("W"));
    const ColourMap& map = m_heatmap.colourMap();
    if (m_heatmap.isNull()) return;
    auto label = [&](double t) {
        const double y = bar.bottom() - t * bar.height();
        const double v = map.valueAt(t);
        p.drawLine(QPointF(bar.right(), y), QPointF(bar.right() + 3, y));
        const QString text = m_logScale ? QString::number(v, 'g', 2) : QString::number(v, 'f', 2);
        p.drawText(QPointF(bar.right() + 5, y + fm.ascent() / 2.0 - 1), text);
    };
    const int ticks = 4;
    for (int k = 0; k <= ticks; ++k) label(double(k) / ticks);
}

void MsgHeatmap::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), palette().color(QPalette::Window));
    const QRectF r = imageRect();
    const QRectF legendArea(r.right() + 6, r.top(), kLegendWidth, r.height());
    if (m_heatmap.isNull()) {
        p.setPen(palette().color(QPalette::WindowText));
        p.drawText(rect(), Qt::AlignCenter, m_w ? tr("Drawing the similarity graph…") : tr("No similarity graph yet"));
        return;
    }
    const QSize side = r.size().toSize();
    if (m_scaled.size() != side) {
        // Rescale once per size change: smooth when shrinking, crisp blocks when enlarging.
        const bool shrinking = side.width() < m_heatmap.pixels();
        m_scaled = m_heatmap.image().scaled(side, Qt::IgnoreAspectRatio,
            shrinking ? Qt::SmoothTransformation : Qt::FastTransformation);
    }
    p.drawImage(r.topLeft(), m_scaled);
    drawAxes(p, r);
    drawLegend(p, legendArea);

    if (m_hasOverlay) {
        p.save();
        p.setClipRect(r.adjusted(-1, -1, 1, 1));
        // Segment blocks on the diagonal, outlined in the segment's colour.
        for (int s = 0; s < m_overlay.segmentCount(); ++s) {
            const double a = axisOffset(edgeBefore(m_overlay.segmentStart(s)));
            const double b = axisOffset(edgeBefore(m_overlay.segmentEnd(s) + 1));
            if (b <= a) continue;
            const bool selected = s == m_overlay.selectedSegment;
            const QRectF block(r.left() + a, r.top() + a, b - a, b - a);
            if (selected) {
                p.setPen(QPen(Qt::white, 5.0));
                p.drawRect(block);
            }
            p.setPen(QPen(SegmentPalette::colour(m_overlay.labelOf(s)), selected ? 3.0 : 2.0));
            p.setBrush(Qt::NoBrush);
            p.drawRect(block);
        }
        // Ground-truth cuts: faint dashed lines across the matrix.
        QPen dashed(QColor(255, 255, 255, 110), 1.0, Qt::DashLine);
        p.setPen(dashed);
        for (int g : m_overlay.groundTruthCuts) {
            const double o = axisOffset(edgeBefore(g));
            p.drawLine(QPointF(r.left() + o, r.top()), QPointF(r.left() + o, r.bottom()));
            p.drawLine(QPointF(r.left(), r.top() + o), QPointF(r.right(), r.top() + o));
        }
        p.restore();

        // Markers on the top and right edges: circles = ground truth, squares = reported cuts.
        p.setRenderHint(QPainter::Antialiasing, true);
        for (int g : m_overlay.groundTruthCuts) {
            const double o = axisOffset(edgeBefore(g));
            p.setPen(QPen(QColor(0x20, 0x20, 0x20), 1.4));
            p.setBrush(Qt::white);
            p.drawEllipse(QPointF(r.left() + o, r.top() - 8), 4.0, 4.0);
            p.drawEllipse(QPointF(r.left() - 8, r.top() + o), 4.0, 4.0);
        }
        const bool knowMatches = !m_overlay.cutMatched.empty();
        for (int c = 0; c < int(m_overlay.cuts.size()); ++c) {
            const double o = axisOffset(edgeBefore(m_overlay.cuts[std::size_t(c)]));
            const bool matched = m_overlay.isMatched(c);
            const QColor colour = !knowMatches ? QColor(0x55, 0x55, 0x55)
                                               : (matched ? QColor(0x1A, 0x1A, 0x1A) : QColor(0xD5, 0x5E, 0x00));
            p.setPen(QPen(colour, 1.4));
            p.setBrush(!knowMatches || matched ? QBrush(colour) : QBrush(Qt::white));
            p.drawRect(QRectF(r.left() + o - 3.5, r.top() - 17.5, 7, 7));
            p.drawRect(QRectF(r.left() - 17.5, r.top() + o - 3.5, 7, 7));
        }
        p.setRenderHint(QPainter::Antialiasing, false);
    }

    if (m_playhead != INT_MIN && !m_frames.empty()) {
        // Cross through the playhead's working frame (nearest at or after the source frame).
        const double o = axisOffset(std::min(edgeBefore(m_playhead), double(m_frames.size() - 1)) + 0.5);
        p.setPen(QPen(QColor(255, 255, 255, 200), 1.0));
        p.drawLine(QPointF(r.left() + o, r.top()), QPointF(r.left() + o, r.bottom()));
        p.drawLine(QPointF(r.left(), r.top() + o), QPointF(r.right(), r.top() + o));
        p.setPen(QPen(QColor(0x7B, 0x2C, 0xBF), 2.0));
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(QPointF(r.left() + o, r.top() + o), 5.0, 5.0);
    }
}

} // namespace motioncuts
