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
    const int label = document->segmentLabel(segment);
    int renamed = 0;
    for (int s = 0; s < document->segmentCount(); ++s)
        if (document->segmentLabel(s) == label) {
            m_after.names[s] = name;
            ++renamed;
        }
    setText(renamed > 1 ? QCoreApplication::translate("RenameSegmentCommand", "Rename %1 segments of one behaviour to \"%2\"")
                              .arg(renamed)
                              .arg(name)
                        : QCoreApplication::translate("RenameSegmentCommand", "Rename segment %1 to \"%2\"").arg(segment + 1).arg(name));
}

} // namespace motioncuts
