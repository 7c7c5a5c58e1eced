// SPDX-License-Identifier: MIT
#pragma once

#include <QUndoCommand>

namespace motioncuts {

class CutDocument;

/// Moves one cut. Mergeable moves of the same cut in the same gesture merge into one step
/// (mergeWith): a mouse drag pushes one per frame it crosses and leaves one undo entry;
/// keyboard nudges use gesture 0. A merge that brings the cut back where it started makes
/// the command obsolete, so a drag that ends where it began leaves no entry at all.
class MoveCutCommand : public QUndoCommand {
public:
    static constexpr int Id = 0x4d43; // 'MC'

    /// Frames are source frame numbers. `gesture` tells one drag from the next.
    MoveCutCommand(CutDocument* document, int cutIndex, int oldFrame, int newFrame, bool mergeable = false,
                   int gesture = 0);

    void redo() override;
    void undo() override;
    int id() const override { return m_mergeable ? Id : -1; }
    bool mergeWith(const QUndoCommand* other) override;

    int cutIndex() const { return m_cutIndex; }
    int newFrame() const { return m_newFrame; }

private:
    void updateText();

    CutDocument* m_document;
    int m_cutIndex;
    int m_oldFrame;
    int m_newFrame;
    bool m_mergeable;
    int m_gesture;
    bool m_wasHandEdited = false;
};

} // namespace motioncuts
