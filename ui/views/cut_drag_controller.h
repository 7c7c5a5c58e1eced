// SPDX-License-Identifier: MIT
#pragma once

#include <QObject>

namespace motioncuts {

class EditorSession;
struct SegmentationOutput;

/// Turns the cut drags of any view (plot, timeline) into edits: every frame the dragged cut
/// crosses is a session move of this drag's gesture, so the cuts, the modified flag and the
/// "hand edited" protection follow the mouse live, and the whole drag stays one undo entry.
class CutDragController : public QObject {
    Q_OBJECT
public:
    /// `session` is not owned and must outlive the controller.
    explicit CutDragController(EditorSession* session, QObject* parent = nullptr);

    /// Connects a view's cutDragStarted/Moved/Finished signals.
    template <class View>
    void attach(View* view)
    {
        connect(view, &View::cutDragStarted, this, &CutDragController::begin);
        connect(view, &View::cutDragMoved, this, &CutDragController::moveTo);
        connect(view, &View::cutDragFinished, this, &CutDragController::finish);
    }

    /// While on, a dragged cut lands on the deepest dip of the run's neighbour-similarity
    /// curve within half a second of the mouse (where the motion changes most).
    void setSnapToDips(bool snap) { m_snap = snap; }
    bool snapsToDips() const { return m_snap; }
    /// The first source frame after the deepest dip of `run`'s curve within `radiusFrames`
    /// source frames of `frame`; `frame` itself when no curve point lies that close.
    static int nearestDip(const SegmentationOutput& run, int frame, int radiusFrames);

    void begin(int cutIndex);
    /// Frames are source frame numbers; clamped between the cut's neighbours.
    void moveTo(int cutIndex, int frame);
    /// Ends the drag at `newFrame` (a view that only reports the end still gets one step).
    void finish(int cutIndex, int oldFrame, int newFrame);

private:
    EditorSession* m_session;
    bool m_snap = false;
    int m_cut = -1;
    int m_gesture = 0;
};

} // namespace motioncuts
