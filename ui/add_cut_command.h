// SPDX-License-Identifier: MIT
#pragma once

#include "ui/cut_state.h"

#include <QUndoCommand>

namespace motioncuts {

class CutDocument;

/// Adds a cut at a source frame; the new segment inherits the split segment's label and name.
class AddCutCommand : public QUndoCommand {
public:
    AddCutCommand(CutDocument* document, int frame);

    void redo() override;
    void undo() override;

private:
    CutDocument* m_document;
    CutState m_before;
    CutState m_after;
    bool m_wasHandEdited;
};

} // namespace motioncuts
