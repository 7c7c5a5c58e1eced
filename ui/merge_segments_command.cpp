// SPDX-License-Identifier: MIT
#include "ui/merge_segments_command.h"

#include "ui/cut_document.h"

#include <QCoreApplication>

#include <stdexcept>

namespace motioncuts {

MergeSegmentsCommand::MergeSegmentsCommand(CutDocument* document, int firstSegment, int lastSegment)
    : CutStateCommand(document)
{
    if (firstSegment < 0 || lastSegment >= document->segmentCount() || lastSegment <= firstSegment)
        throw std::invalid_argument("MergeSegmentsCommand: need at least two existing segments");
    // Removing cuts firstSegment..lastSegment-1 joins the range into segment firstSegment.
    const int removed = lastSegment - firstSegment;
    m_after.cuts.erase(m_after.cuts.begin() + firstSegment, m_after.cuts.begin() + firstSegment + removed);
    m_after.labels.erase(m_after.labels.begin() + firstSegment + 1, m_after.labels.begin() + lastSegment + 1);
    for (int i = 0; i < removed; ++i)
        m_after.names.removeAt(firstSegment + 1);
    setText(QCoreApplication::translate("MergeSegmentsCommand", "Merge segments %1-%2").arg(firstSegment + 1).arg(lastSegment + 1));
}

} // namespace motioncuts
