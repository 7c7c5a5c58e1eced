// SPDX-License-Identifier: MIT
#pragma once

#include <QWidget>

class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;

namespace motioncuts {

class EditorSession;

/// Ground truth pane, a view of the session's ground truth: which table is loaded, the
/// matching tolerance (typed here, kept by the session) and live precision / recall / F1
/// (the paper's measures, in percent) of the current cuts, plus the offer of the ground
/// truth's K.
class GroundTruthPanel : public QWidget {
    Q_OBJECT
public:
    /// `session` is not owned and must outlive the panel.
    explicit GroundTruthPanel(EditorSession* session, QWidget* parent = nullptr);

    // Exposed for tests and keyboard focus.
    QPushButton* useKButton() const { return m_useK; }
    QDoubleSpinBox* toleranceBox() const { return m_tolerance; }

private:
    void showSource();
    void showScores();
    void showSuggestedK(int k);

    EditorSession* m_session;
    QPushButton* m_useK = nullptr;
    QLabel* m_source = nullptr;
    QDoubleSpinBox* m_tolerance = nullptr;
    QLabel* m_precisionLabel = nullptr;
    QLabel* m_recallLabel = nullptr;
    QLabel* m_f1Label = nullptr;
    QProgressBar* m_f1Bar = nullptr;
    QLabel* m_detail = nullptr;
};

} // namespace motioncuts
