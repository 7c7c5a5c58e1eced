// SPDX-License-Identifier: MIT
#pragma once

#include "ui/cut_state.h"

#include <QUndoCommand>

#include <memory>

namespace motioncuts {

class CutDocument;
struct SegmentationOutput;

/// An edit stored as the document's state before and after it: redo installs the after
/// state (and run), undo the before state, run and the previous "hand edited" flag.
/// Subclasses only say what the after state is (in their constructors, into m_after and,
/// for a new automatic result, m_runAfter) and name the step.
class CutStateCommand : public QUndoCommand {
public:
    void redo() final;
    void undo() final;

protected:
    /// Captures the document's current state as "before". After redo the document counts as
    /// hand edited when `handEditedAfter` is true (false for automatic results).
    CutStateCommand(CutDocument* document, bool handEditedAfter = true);

    CutDocument* m_document;
    CutState m_before;
    CutState m_after;
    std::shared_ptr<const SegmentationOutput> m_runBefore;
    std::shared_ptr<const SegmentationOutput> m_runAfter; ///< hand edits keep the run

private:
    bool m_wasHandEdited;
    bool m_handEditedAfter;
};

} // namespace motioncuts
