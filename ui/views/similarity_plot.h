// SPDX-License-Identifier: MIT
#pragma once

#include "ui/views/segment_overlay.h"

#include <QWidget>

#include <vector>

class QPainter;

namespace motioncuts {

class CutHandleDrag;

/// The neighbour-similarity curve w(i, i+1) over time (the paper's Fig. 8 A) with the
/// segmentation drawn on it: coloured bands per segment, reported cuts as solid lines with a
/// draggable handle (matched: dark, filled handle; unmatched: vermillion, hollow handle),
/// ground-truth cuts as dashed lines topped by a circle, and the playhead.
///
/// All frame numbers are source frame numbers. The view zooms in time with the wheel
/// (centred on the mouse), pans with a middle/right drag or shift+wheel, and resets with
/// Ctrl+0 or a double-click. The widget never changes the overlay it was given except
/// while a cut is being dragged (to draw it live); the owner applies the edit, live or on
/// release, and the overlays it sends back meanwhile keep the drag going.
class SimilarityPlot : public QWidget {
    Q_OBJECT
public:
    explicit SimilarityPlot(QWidget* parent = nullptr);

    /// values[k] = w(k, k+1) at working frame k, drawn at source frame frameNumbers[k]
    /// (ascending). Throws std::invalid_argument when the sizes differ.
    void setCurve(std::vector<float> values, std::vector<int> frameNumbers);
    void setOverlay(const SegmentOverlay& overlay);
    /// Source frame of the playhead; INT_MIN hides it.
    void setPlayhead(int frame);
    /// Frames per second of source frames, for the seconds on the time axis (default 120).
    void setFrameRate(double fps);
    /// Shows the whole clip again.
    void resetView();

    const SegmentOverlay& overlay() const { return m_overlay; }
    int playhead() const { return m_playhead; }
    double viewStart() const { return m_viewStart; } ///< first visible source frame (fractional)
    double viewEnd() const { return m_viewEnd; }     ///< last visible source frame (fractional)

    /// Widget x of source frame `frame` (its pixel centre) in the current view.
    double xForFrame(double frame) const;
    /// Nearest source frame under widget x, clamped to the clip range.
    int frameAtX(double x) const;
    /// Centre of cut `cutIndex`'s handle in widget coordinates.
    QPointF cutHandleCentre(int cutIndex) const;
    /// The plot area (inside the axes) in widget coordinates.
    QRectF plotRect() const;

    QSize sizeHint() const override { return {900, 240}; }
    QSize minimumSizeHint() const override { return {240, 140}; }

signals:
    void seekRequested(int frame);
    void cutClicked(int cutIndex);
    void cutDragStarted(int cutIndex);
    /// Live, each time the dragged cut lands on a new frame.
    void cutDragMoved(int cutIndex, int frame);
    /// Once per drag, on release (oldFrame may equal newFrame if dragged back).
    void cutDragFinished(int cutIndex, int oldFrame, int newFrame);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    enum class DragMode { None, Seek, Cut, Pan };

    int rangeFirst() const;
    int rangeLast() const;
    double frameAtXExact(double x) const;
    int cutAt(const QPointF& pos) const; // -1 when none
    QRectF handleRect(int cutIndex) const;
    void clampView();
    void zoomAround(double frame, double factor);
    void panByPixels(double dx);
    int clampedCutFrame(int cutIndex, int frame) const;

    void drawTimeAxis(QPainter& p, const QRectF& plot) const;
    void drawValueAxis(QPainter& p, const QRectF& plot, double lo, double hi) const;

    std::vector<float> m_values;
    std::vector<int> m_frames;
    SegmentOverlay m_overlay;
    bool m_hasOverlay = false;
    int m_playhead;
    double m_fps = 120.0;
    double m_viewStart = 0.5, m_viewEnd = 1.5;

    DragMode m_drag = DragMode::None;
    CutHandleDrag* m_cutDrag = nullptr;
    QPointF m_pressPos;
    double m_panLastX = 0.0;
    int m_lastSeek = 0;
};

} // namespace motioncuts
