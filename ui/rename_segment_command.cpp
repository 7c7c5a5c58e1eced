// SPDX-License-Identifier: MIT
#include "ui/rename_segment_command.h"

#include "ui/cut_document.h"

#include <QCoreApplication>

#include <stdexcept>

namespace motioncuts {

RenameSegmentCommand::RenameSegmentCommand(CutDocument* document, int segment, const QString& name)
    : m_document(document)
    , m_before(document->state())
    , m_wasHandEdited(document->isHandEdited())
{
    if (segment < 0 || segment >= document->segmentCount())
        throw std::invalid_argument("RenameSegmentCommand: no such segment");
    m_after = m_before;
    m_after.names[segment] = name;
    setText(QCoreApplication::translate("RenameSegmentCommand", "Rename segment %1 to \"%2\"").arg(segment + 1).arg(name));
}

void RenameSegmentCommand::redo()
{
    m_document->setState(m_after);
    m_document->setHandEdited(true);
}

void RenameSegmentCommand::undo()
{
    m_document->setState(m_before);
    m_document->setHandEdited(m_wasHandEdited);
}

} // namespace motioncuts
