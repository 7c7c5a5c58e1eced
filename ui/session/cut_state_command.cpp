// SPDX-License-Identifier: MIT
#include "ui/session/cut_state_command.h"

#include "ui/session/cut_document.h"
#include "ui/workers/background_release.h"
#include "ui/workers/segmentation_output.h"

#include <utility>

namespace motioncuts {

CutStateCommand::CutStateCommand(CutDocument* document, CutState after, const QString& text)
    : CutStateCommand(document, std::move(after), text, Options{})
{
}

CutStateCommand::CutStateCommand(CutDocument* document, CutState after, const QString& text, Options options)
    : m_document(document)
    , m_before(document->state())
    , m_after(std::move(after))
    , m_runBefore(keep(document->run(), document->runWithoutGraph()))
    , m_runAfter(options.automatic ? keep(options.run) : m_runBefore)
    , m_wasHandEdited(document->isHandEdited())
    , m_handEditedAfter(!options.automatic)
    , m_gesture(options.gesture)
{
    setText(text);
}

CutStateCommand::~CutStateCommand()
{
    releaseInBackground(std::move(m_runBefore.withoutGraph));
    releaseInBackground(std::move(m_runAfter.withoutGraph));
}

CutStateCommand::KeptRun CutStateCommand::keep(const std::shared_ptr<const SegmentationOutput>& run,
                                               std::shared_ptr<const SegmentationOutput> copy)
{
    return {run, copy ? std::move(copy) : withoutGraph(run)};
}

std::shared_ptr<const SegmentationOutput> CutStateCommand::restore(const KeptRun& kept)
{
    if (auto whole = kept.whole.lock())
        return whole;
    return kept.withoutGraph;
}

void CutStateCommand::redo()
{
    m_document->setState(m_after);
    m_document->setRun(restore(m_runAfter));
    m_document->setHandEdited(m_handEditedAfter);
}

void CutStateCommand::undo()
{
    m_document->setState(m_before);
    m_document->setRun(restore(m_runBefore));
    m_document->setHandEdited(m_wasHandEdited);
}

bool CutStateCommand::mergeWith(const QUndoCommand* other)
{
    const auto* next = static_cast<const CutStateCommand*>(other); // same id(): same type
    if (next->m_gesture != m_gesture)
        return false;
    m_after = next->m_after;
    setText(next->text());
    if (m_after == m_before) {
        // Back where it started: the stack drops this command without calling undo(), so
        // the flag the gesture set must be put back here.
        setObsolete(true);
        m_document->setHandEdited(m_wasHandEdited);
    }
    return true;
}

} // namespace motioncuts
