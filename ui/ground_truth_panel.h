// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/ground_truth.h"

#include <QString>
#include <QWidget>

#include <optional>
#include <vector>

class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;

namespace motioncuts {

/// Ground truth pane: the loaded human segmentation, the matching tolerance and live
/// precision / recall / F1 (the paper's measures, in percent) of the current cuts.
/// Frames are source frame numbers at the clip's capture rate.
class GroundTruthPanel : public QWidget {
    Q_OBJECT
public:
    explicit GroundTruthPanel(QWidget* parent = nullptr);

    /// Reads a ground-truth table (ACA .txt/.csv; `trial` picks e.g. "86_01") or a plain
    /// cuts CSV. Throws ParseError; on error the previous ground truth stays.
    void load(const QString& path, const QString& trial);
    void setGroundTruth(GroundTruth truth, const QString& path);
    void clear();
    bool hasGroundTruth() const { return m_truth.has_value(); }
    QString path() const { return m_path; }
    const std::optional<GroundTruth>& groundTruth() const { return m_truth; }

    /// Tolerance in seconds either side of a true cut (or its transition window).
    double toleranceSeconds() const;
    void setToleranceSeconds(double seconds);
    /// Capture rate of the clip in frames per second.
    void setFps(double fps);

    /// Re-evaluates against these reported cuts (source frames).
    void setCuts(const std::vector<int>& cuts);

    std::vector<int> groundTruthCuts() const;
    /// Behaviours in the loaded ground truth (its cuts + 1); 0 without one.
    int segmentCount() const;
    /// Offers "Use K = k from ground truth" (a link-style button); 0 hides the offer.
    void setSuggestedK(int k);
    int suggestedK() const { return m_suggestedK; }
    QPushButton* useKButton() const { return m_useK; }
    const std::vector<bool>& cutMatched() const { return m_matched; }
    double precision() const { return m_precision; }
    double recall() const { return m_recall; }
    double f1() const { return m_f1; }

signals:
    void evaluationChanged();
    void toleranceChanged(double seconds);
    /// The user accepted the offered K (the ground truth's segment count).
    void useKRequested(int k);

private:
    void evaluate();
    void showScores();

    std::optional<GroundTruth> m_truth;
    QString m_path;
    std::vector<int> m_cuts;
    std::vector<bool> m_matched;
    double m_fps = 120.0;
    double m_precision = 0.0;
    double m_recall = 0.0;
    double m_f1 = 0.0;
    int m_matchedTrue = 0;
    int m_suggestedK = 0;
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
