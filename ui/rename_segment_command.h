// SPDX-License-Identifier: MIT
#pragma once

#include "ui/cut_state.h"

#include <QUndoCommand>

namespace motioncuts {

class CutDocument;

/// Renames one segment's label.
class RenameSegmentCommand : public QUndoCommand {
public:
    RenameSegmentCommand(CutDocument* document, int segment, const QString& name);

    void redo() override;
    void undo() override;

private:
    CutDocument* m_document;
    CutState m_before;
    CutState m_after;
    bool m_wasHandEdited;
};

} // namespace motioncuts
