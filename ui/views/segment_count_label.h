// SPDX-License-Identifier: MIT
#pragma once

#include <QLabel>

namespace motioncuts {

class CutDocument;

/// The status bar's "N segment(s) in X ms": the segments on screen now (so it follows every
/// edit) and how long the run behind them took, "Segmenting…" while a run is on its way and
/// the failure of the last one until the next edit or run.
class SegmentCountLabel : public QLabel {
    Q_OBJECT
public:
    /// `document` is not owned and must outlive the label.
    explicit SegmentCountLabel(CutDocument* document, QWidget* parent = nullptr);

    /// A run for the current parameters is on its way (true) or has been answered (false).
    void setBusy(bool busy);
    void showFailed();

private:
    void refresh();

    enum class State { Idle, Busy, Failed };
    CutDocument* m_document;
    State m_state = State::Idle;
};

} // namespace motioncuts
