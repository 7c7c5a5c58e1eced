// SPDX-License-Identifier: MIT
#pragma once

#include "ui/session/cut_state.h"

#include <QUndoCommand>

#include <memory>

namespace motioncuts {

class CutDocument;
struct SegmentationOutput;

/// The one undo step of cut editing: the document's state before and after an edit (a
/// CutState transform), the run shown with each, and the "hand edited" flag before it.
///
/// Hand edits keep the run on screen and mark the document hand edited; an automatic
/// result installs its run and clears the flag, so undo brings back the earlier cuts with
/// the run (and parameters) they came from, its graph recomputed if it was freed meanwhile
/// (steps do not keep graphs alive: each new sigma's W would pile up). Steps of one gesture (a mouse drag pushes one
/// per frame it crosses) merge into one; a gesture that ends where it began leaves none.
class CutStateCommand : public QUndoCommand {
public:
    static constexpr int GestureId = 0x4d43; // 'MC'

    struct Options {
        /// An automatic segmentation: installs `run`, clears the hand-edited flag.
        bool automatic = false;
        std::shared_ptr<const SegmentationOutput> run;
        /// Non-zero: merges with the next command of the same gesture.
        int gesture = 0;
    };

    /// Captures the document's current state as "before"; a hand edit of its own step.
    CutStateCommand(CutDocument* document, CutState after, const QString& text);
    CutStateCommand(CutDocument* document, CutState after, const QString& text, Options options);
    /// Its runs are released off the GUI thread (clearing the stack may free their graphs).
    ~CutStateCommand() override;

    void redo() override;
    void undo() override;
    int id() const override { return m_gesture != 0 ? GestureId : -1; }
    bool mergeWith(const QUndoCommand* other) override;

    const CutState& after() const { return m_after; }

private:
    /// A run as a step keeps it: everything but its W (0.6 GB at an hour of capture), which
    /// it only watches. Undo and redo bring back the run itself while something else still
    /// holds it, else the copy without W, whose graph the session then asks for again.
    struct KeptRun {
        std::weak_ptr<const SegmentationOutput> whole;
        std::shared_ptr<const SegmentationOutput> withoutGraph;
    };
    /// `copy`: run's copy without W if already made (CutDocument::runWithoutGraph).
    static KeptRun keep(const std::shared_ptr<const SegmentationOutput>& run,
                        std::shared_ptr<const SegmentationOutput> copy = nullptr);
    static std::shared_ptr<const SegmentationOutput> restore(const KeptRun& kept);

    CutDocument* m_document;
    CutState m_before;
    CutState m_after;
    KeptRun m_runBefore;
    KeptRun m_runAfter;
    bool m_wasHandEdited;
    bool m_handEditedAfter;
    int m_gesture;
};

} // namespace motioncuts
