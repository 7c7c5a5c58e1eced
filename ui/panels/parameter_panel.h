// SPDX-License-Identifier: MIT
#pragma once

#include "core/engine/segmentation_params.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;

namespace motioncuts {

/// The segmentation parameters (the paper's Fig. 8 D, grown up): method, feature set, working
/// frame rate, sigma in working frames and in seconds (linked), K, automatic sigma/K, and
/// the shortest segment. Every user change emits paramsChanged() once. Sigma is a duration:
/// a new working rate keeps its seconds and changes its frames.
class ParameterPanel : public QWidget {
    Q_OBJECT
public:
    explicit ParameterPanel(QWidget* parent = nullptr);

    SegmentationParams params() const { return m_params; }
    /// Shows `params` without emitting paramsChanged().
    void setParams(const SegmentationParams& params);
    /// Capture rate of the open clip, shown next to the working rate (frames per second).
    void setSourceFps(double fps);
    /// What the last run actually used (automatic sigma and K filled in), and its outcome.
    void showRunSummary(const SegmentationParams& used, double ncutValue, double seconds, const QString& status);
    void clearRunSummary();

    // Exposed for tests and keyboard focus.
    QDoubleSpinBox* sigmaFramesBox() const { return m_sigmaFrames; }
    QSpinBox* kBox() const { return m_k; }

signals:
    void paramsChanged(const motioncuts::SegmentationParams& params);
    /// The user changed K or automatic K in the panel (emitted before paramsChanged); a
    /// setParams() call never emits it.
    void kChangedByUser(int k);

private:
    void readWidgets();
    void writeWidgets();
    void updateEnabled();

    SegmentationParams m_params;
    double m_sourceFps = 120.0;
    bool m_updating = false;
    QComboBox* m_method = nullptr;
    QComboBox* m_featureSet = nullptr;
    QDoubleSpinBox* m_workingFps = nullptr;
    QLabel* m_fpsNote = nullptr;
    QDoubleSpinBox* m_sigmaFrames = nullptr;
    QDoubleSpinBox* m_sigmaSeconds = nullptr;
    QCheckBox* m_autoSigma = nullptr;
    QSpinBox* m_k = nullptr;
    QCheckBox* m_autoK = nullptr;
    QCheckBox* m_refineCuts = nullptr;
    QDoubleSpinBox* m_minSegment = nullptr;
    QLabel* m_summary = nullptr;
};

} // namespace motioncuts
