// SPDX-License-Identifier: MIT
#pragma once

#include <QObject>

namespace motioncuts {

class EditorSession;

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

    void begin(int cutIndex);
    /// Frames are source frame numbers; clamped between the cut's neighbours.
    void moveTo(int cutIndex, int frame);
    /// Ends the drag at `newFrame` (a view that only reports the end still gets one step).
    void finish(int cutIndex, int oldFrame, int newFrame);

private:
    EditorSession* m_session;
    int m_cut = -1;
    int m_gesture = 0;
};

} // namespace motioncuts
