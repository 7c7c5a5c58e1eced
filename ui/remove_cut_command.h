// SPDX-License-Identifier: MIT
#pragma once

#include "ui/cut_state.h"

#include <QUndoCommand>

namespace motioncuts {

class CutDocument;

/// Deletes one cut, joining the segments on either side (the earlier one's name is kept).
class RemoveCutCommand : public QUndoCommand {
public:
    RemoveCutCommand(CutDocument* document, int cutIndex);

    void redo() override;
    void undo() override;

private:
    CutDocument* m_document;
    CutState m_before;
    CutState m_after;
    bool m_wasHandEdited;
};

} // namespace motioncuts
