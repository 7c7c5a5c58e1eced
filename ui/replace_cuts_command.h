// SPDX-License-Identifier: MIT
#pragma once

#include "ui/cut_state.h"

#include <QUndoCommand>

namespace motioncuts {

class CutDocument;

/// Replaces all cuts with an automatic segmentation (or a loaded project). Undoing it brings
/// back the previous cuts, hand edits included. After redo the document counts as not hand
/// edited when `automatic` is true.
class ReplaceCutsCommand : public QUndoCommand {
public:
    ReplaceCutsCommand(CutDocument* document, CutState after, bool automatic, const QString& text);

    void redo() override;
    void undo() override;

private:
    CutDocument* m_document;
    CutState m_before;
    CutState m_after;
    bool m_wasHandEdited;
    bool m_automatic;
};

} // namespace motioncuts
