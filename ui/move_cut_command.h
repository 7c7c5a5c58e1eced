// SPDX-License-Identifier: MIT
#pragma once

#include <QUndoCommand>

namespace motioncuts {

class CutDocument;

/// Moves one cut. A whole mouse drag is pushed as one command when the drag ends; small
/// keyboard nudges of the same cut merge into one step (mergeWith).
class MoveCutCommand : public QUndoCommand {
public:
    static constexpr int Id = 0x4d43; // 'MC'

    /// Frames are source frame numbers. The document may already show `newFrame` (a drag).
    MoveCutCommand(CutDocument* document, int cutIndex, int oldFrame, int newFrame, bool mergeable = false);

    void redo() override;
    void undo() override;
    int id() const override { return m_mergeable ? Id : -1; }
    bool mergeWith(const QUndoCommand* other) override;

    int cutIndex() const { return m_cutIndex; }
    int newFrame() const { return m_newFrame; }

private:
    CutDocument* m_document;
    int m_cutIndex;
    int m_oldFrame;
    int m_newFrame;
    bool m_mergeable;
    bool m_wasHandEdited = false;
};

} // namespace motioncuts
