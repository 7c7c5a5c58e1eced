// SPDX-License-Identifier: MIT
#pragma once

#include "ui/session/cut_state.h"

#include <QObject>

#include <memory>
#include <vector>

namespace motioncuts {

struct SegmentationOutput;

/// The cuts the editor shows: the single source of truth that the plot, heatmap, timeline,
/// skeleton view and segment list are refreshed from (on changed()).
///
/// Frames are source frame numbers in [firstFrame, lastFrame]. setState() keeps the
/// invariants (cuts strictly increasing, inside (firstFrame, lastFrame], one label and one
/// name per segment); edits are CutState transforms pushed as CutStateCommands by the
/// session, views never edit directly.
///
/// Beside the cuts it keeps the automatic run they were last replaced by (its parameters,
/// Ncut, timing, curve and graph), so that undoing a run brings back the run shown with the
/// cuts it restores. Until reset() there is no clip: hasClip() is false and there are no
/// segments to list.
class CutDocument : public QObject {
    Q_OBJECT
public:
    explicit CutDocument(QObject* parent = nullptr);

    /// Starts a new clip: one segment covering [firstFrame, lastFrame], not hand edited,
    /// no run.
    void reset(int firstFrame, int lastFrame);
    bool hasClip() const { return m_hasClip; }

    int firstFrame() const { return m_firstFrame; }
    int lastFrame() const { return m_lastFrame; }
    const CutState& state() const { return m_state; }
    const std::vector<int>& cuts() const { return m_state.cuts; }
    int segmentCount() const { return m_state.segmentCount(); }
    int segmentFirst(int segment) const;
    int segmentLast(int segment) const;
    /// Segment holding `frame` (clamped to the clip).
    int segmentAt(int frame) const;
    QString segmentName(int segment) const { return m_state.names.value(segment); }
    int segmentLabel(int segment) const;

    /// True once the user changed cuts or names since the last automatic result was applied.
    bool isHandEdited() const { return m_handEdited; }
    void setHandEdited(bool edited);

    /// Replaces everything (used by ReplaceCutsCommand and undo). Invalid cuts throw
    /// std::invalid_argument; labels/names are padded or trimmed to the segment count.
    void setState(CutState state);

    /// The automatic run behind the cuts (null before the first one); commands swap it.
    const std::shared_ptr<const SegmentationOutput>& run() const { return m_run; }
    void setRun(std::shared_ptr<const SegmentationOutput> run);
    /// The run without its W (null when there is no run), made once per run: what an undo
    /// step keeps of it (CutStateCommand), so that a drag's many steps share one copy.
    std::shared_ptr<const SegmentationOutput> runWithoutGraph() const;

    /// Where a cut may move to: strictly between its neighbours. Returns the clamped frame.
    int clampCut(int cutIndex, int frame) const;
    /// True when a cut may be added at `frame` (inside the clip, not on an existing cut).
    bool canInsertCut(int frame) const;

    /// Default name of a cluster label: "Motion A", "Motion B" ...
    static QString defaultName(int label);

signals:
    /// Before any change, with the segment count after it: item models that must announce a
    /// new row count before it is visible (Qt's begin/end protocol) start here.
    void aboutToChange(int segmentCount);
    /// Any change at all; views re-read the whole state (it is small).
    void changed();
    void handEditedChanged(bool edited);
    void runChanged();

private:
    void normalise(CutState& state) const;

    int m_firstFrame = 1;
    int m_lastFrame = 1;
    CutState m_state;
    bool m_handEdited = false;
    bool m_hasClip = false;
    std::shared_ptr<const SegmentationOutput> m_run;
    mutable std::shared_ptr<const SegmentationOutput> m_runWithoutGraph;
};

} // namespace motioncuts
