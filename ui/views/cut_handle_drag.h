// SPDX-License-Identifier: MIT
#pragma once

#include <QObject>

namespace motioncuts {

/// The one cut-handle interaction of the views that show cuts (similarity plot, timeline):
/// press on a handle arms it; the drag starts once the mouse has travelled the platform's
/// drag distance; every new frame it crosses is reported live; release ends it (a press
/// without travel is a click); Escape puts the cut back. Each view maps pixels to frames
/// and forwards these signals as its own, so CutDragController treats them alike.
class CutHandleDrag : public QObject {
    Q_OBJECT
public:
    explicit CutHandleDrag(QObject* parent = nullptr);

    /// Arms cut `cutIndex`, now at `frame`, pressed at pixel `x`.
    void press(int cutIndex, int frame, double x);
    /// The mouse at pixel `x` is over `frame` (already clamped by the view). Returns true
    /// when the dragged cut moved to a new frame.
    bool moveTo(int frame, double x);
    /// Mouse released: cutDragFinished, or cutClicked without travel.
    void release();
    /// Escape: the cut goes back where it was and the drag ends as a no-op. Returns false
    /// when no drag was armed.
    bool cancel();
    /// The cuts were replaced under the drag (another result): forget it without a signal.
    void abandon();

    bool isArmed() const { return m_cut >= 0; }
    bool isDragging() const { return m_cut >= 0 && m_moved; }
    int cutIndex() const { return m_cut; }
    int frame() const { return m_frame; }
    int originFrame() const { return m_origin; }

signals:
    void cutDragStarted(int cutIndex);
    /// Live, each time the dragged cut lands on a new frame (source frame numbers).
    void cutDragMoved(int cutIndex, int frame);
    /// Once per drag (oldFrame may equal newFrame if dragged back).
    void cutDragFinished(int cutIndex, int oldFrame, int newFrame);
    void cutClicked(int cutIndex);

private:
    int m_cut = -1;
    int m_origin = 0;
    int m_frame = 0;
    double m_pressX = 0.0;
    bool m_moved = false;
};

} // namespace motioncuts
