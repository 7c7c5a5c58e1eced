// SPDX-License-Identifier: MIT
#pragma once

#include "ui/views/segment_overlay.h"

#include <QWidget>

namespace motioncuts {

class CutHandleDrag;

/// The timeline: a slider over the clip showing segments in their label colours, cuts as
/// draggable handles (green when they match a ground-truth cut), ground-truth cuts as
/// triangles and the playhead. Click or drag on empty space seeks; drag a handle to move a
/// cut. Frames are source frame numbers. Keyboard: Left/Right step, Home/End.
class TimelineWidget : public QWidget {
    Q_OBJECT
public:
    explicit TimelineWidget(QWidget* parent = nullptr);

    void setOverlay(const SegmentOverlay& overlay);
    void setPlayhead(int frame);
    /// Capture rate, only used to label the ruler in seconds.
    void setFps(double fps);
    int playhead() const { return m_playhead; }

    /// x position (widget pixels) of a source frame, and back; public for tests.
    double frameToX(int frame) const;
    int xToFrame(double x) const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

signals:
    void seekRequested(int frame);
    void cutDragStarted(int cutIndex);
    void cutDragMoved(int cutIndex, int frame);
    void cutDragFinished(int cutIndex, int oldFrame, int newFrame);
    void cutClicked(int cutIndex);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    QRectF barRect() const;
    int cutNear(double x) const;

    SegmentOverlay m_overlay;
    int m_playhead = 1;
    double m_fps = 120.0;
    CutHandleDrag* m_cutDrag = nullptr;
    bool m_seeking = false;
};

} // namespace motioncuts
