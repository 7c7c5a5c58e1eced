// SPDX-License-Identifier: MIT
#include "ui/rename_segment_command.h"

#include "ui/cut_document.h"

#include <QCoreApplication>

#include <stdexcept>

namespace motioncuts {

RenameSegmentCommand::RenameSegmentCommand(CutDocument* document, int segment, const QString& name)
    : CutStateCommand(document)
{
    if (segment < 0 || segment >= document->segmentCount())
        throw std::invalid_argument("RenameSegmentCommand: no such segment");
    m_after.names[segment] = name;
    setText(QCoreApplication::translate("RenameSegmentCommand", "Rename segment %1 to \"%2\"").arg(segment + 1).arg(name));
}

} // namespace motioncuts
