// SPDX-License-Identifier: MIT
#pragma once

#include "ui/cut_state.h"

#include <QUndoCommand>

namespace motioncuts {

class CutDocument;

/// Merges segments firstSegment..lastSegment (inclusive) into one that keeps the first one's name.
class MergeSegmentsCommand : public QUndoCommand {
public:
    MergeSegmentsCommand(CutDocument* document, int firstSegment, int lastSegment);

    void redo() override;
    void undo() override;

private:
    CutDocument* m_document;
    CutState m_before;
    CutState m_after;
    bool m_wasHandEdited;
};

} // namespace motioncuts
