// SPDX-License-Identifier: MIT
#include "ui/panels/parameter_panel.h"

#include "core/features/feature_set.h"
#include "core/segment/method.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace motioncuts {

namespace {

QString methodLabel(Method method)
{
    switch (method) {
    case Method::Spectral: return ParameterPanel::tr("Normalized cuts (spectral, paper)");
    case Method::Exact: return ParameterPanel::tr("Normalized cuts (exact, contiguous)");
    case Method::Pca: return ParameterPanel::tr("PCA (Barbič et al., online)");
    case Method::Ppca: return ParameterPanel::tr("Probabilistic PCA (online)");
    case Method::Gmm: return ParameterPanel::tr("GMM (Barbič et al., offline)");
    }
    return {};
}

QString featureLabel(FeatureSet set)
{
    switch (set) {
    case FeatureSet::RootDistances: return ParameterPanel::tr("Root-to-joint distances (paper)");
    case FeatureSet::JointAngles: return ParameterPanel::tr("Joint angles");
    case FeatureSet::Quaternions: return ParameterPanel::tr("Joint quaternions");
    case FeatureSet::Windowed: return ParameterPanel::tr("Windowed joint angles");
    }
    return {};
}

bool usesGraph(Method method) { return method == Method::Spectral || method == Method::Exact; }

} // namespace

ParameterPanel::ParameterPanel(QWidget* parent)
    : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    // A narrow pane puts fields under their labels; the check boxes span the whole row, so
    // they line up whether their neighbours wrap or not.
    form->setRowWrapPolicy(QFormLayout::WrapLongRows);
    layout->addLayout(form);

    m_method = new QComboBox;
    m_method->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon); // long names elide
    m_method->setMinimumContentsLength(12);
    for (Method m : {Method::Spectral, Method::Exact, Method::Pca, Method::Ppca, Method::Gmm})
        m_method->addItem(methodLabel(m), int(m));
    m_method->setToolTip(tr("Segmentation method; the baselines ignore sigma"));
    form->addRow(tr("&Method:"), m_method);

    m_featureSet = new QComboBox;
    m_featureSet->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_featureSet->setMinimumContentsLength(12);
    for (FeatureSet f : {FeatureSet::RootDistances, FeatureSet::JointAngles, FeatureSet::Quaternions, FeatureSet::Windowed})
        m_featureSet->addItem(featureLabel(f), int(f));
    form->addRow(tr("&Features:"), m_featureSet);
    m_refineCuts = new QCheckBox(tr("Refine cuts on a half window"));
    m_refineCuts->setToolTip(tr("Windowed features: re-place each cut, within one window, by the normalized cut "
                                "on the same features over half the window (the window blurs boundaries)"));
    form->addRow(m_refineCuts);

    m_workingFps = new QDoubleSpinBox;
    m_workingFps->setRange(5.0, 240.0);
    m_workingFps->setDecimals(0);
    m_workingFps->setSuffix(tr(" fps"));
    m_workingFps->setKeyboardTracking(false); // "120" typed is one change, not 1, 12, 120
    m_workingFps->setToolTip(tr("The clip is resampled to this rate before segmenting (the paper uses 30 fps)"));
    m_fpsNote = new QLabel;
    m_fpsNote->setForegroundRole(QPalette::PlaceholderText);
    auto* fpsRow = new QHBoxLayout;
    fpsRow->addWidget(m_workingFps, 1);
    fpsRow->addWidget(m_fpsNote);
    auto* fpsLabel = new QLabel(tr("&Working rate:"));
    fpsLabel->setBuddy(m_workingFps);
    form->addRow(fpsLabel, fpsRow);

    m_sigmaFrames = new QDoubleSpinBox;
    m_sigmaFrames->setRange(1.0, 100000.0);
    m_sigmaFrames->setDecimals(0);
    m_sigmaFrames->setSuffix(tr(" frames"));
    m_sigmaFrames->setKeyboardTracking(false);
    m_sigmaFrames->setToolTip(tr("Temporal proximity sigma: about the length of one behaviour, in working frames"));
    m_sigmaSeconds = new QDoubleSpinBox;
    m_sigmaSeconds->setRange(0.01, 10000.0);
    m_sigmaSeconds->setDecimals(2);
    m_sigmaSeconds->setSingleStep(0.5);
    m_sigmaSeconds->setSuffix(tr(" s"));
    m_sigmaSeconds->setKeyboardTracking(false);
    auto* sigmaRow = new QHBoxLayout;
    sigmaRow->addWidget(m_sigmaFrames, 1);
    sigmaRow->addWidget(m_sigmaSeconds, 1);
    auto* sigmaLabel = new QLabel(tr("&Sigma:"));
    sigmaLabel->setBuddy(m_sigmaFrames);
    form->addRow(sigmaLabel, sigmaRow);
    m_autoSigma = new QCheckBox(tr("Choose sigma automatically"));
    form->addRow(m_autoSigma);

    m_k = new QSpinBox;
    m_k->setRange(1, 100);
    m_k->setKeyboardTracking(false);
    m_k->setToolTip(tr("Number of segments K"));
    form->addRow(tr("Segments &K:"), m_k);
    m_autoK = new QCheckBox(tr("Choose K automatically"));
    form->addRow(m_autoK);

    m_minSegment = new QDoubleSpinBox;
    m_minSegment->setRange(0.0, 60.0);
    m_minSegment->setDecimals(1);
    m_minSegment->setSingleStep(0.5);
    m_minSegment->setSuffix(tr(" s"));
    m_minSegment->setKeyboardTracking(false);
    form->addRow(tr("Shortest segment:"), m_minSegment);

    m_summary = new QLabel;
    m_summary->setWordWrap(true);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_summary->setForegroundRole(QPalette::PlaceholderText);
    layout->addWidget(m_summary);
    layout->addStretch(1);

    writeWidgets();
    auto changed = [this] { readWidgets(); };
    connect(m_method, &QComboBox::currentIndexChanged, this, changed);
    connect(m_featureSet, &QComboBox::currentIndexChanged, this, changed);
    connect(m_refineCuts, &QCheckBox::toggled, this, changed);
    connect(m_workingFps, &QDoubleSpinBox::valueChanged, this, changed);
    connect(m_sigmaFrames, &QDoubleSpinBox::valueChanged, this, changed);
    connect(m_sigmaSeconds, &QDoubleSpinBox::valueChanged, this, [this](double seconds) {
        if (m_updating)
            return;
        // Seconds are a view of the frames value at the working rate.
        m_updating = true;
        m_sigmaFrames->setValue(std::round(seconds * m_workingFps->value()));
        m_updating = false;
        readWidgets();
    });
    connect(m_autoSigma, &QCheckBox::toggled, this, changed);
    connect(m_k, &QSpinBox::valueChanged, this, changed);
    connect(m_autoK, &QCheckBox::toggled, this, changed);
    connect(m_minSegment, &QDoubleSpinBox::valueChanged, this, changed);
}

void ParameterPanel::setParams(const SegmentationParams& params)
{
    m_params = params;
    writeWidgets();
}

void ParameterPanel::setSourceFps(double fps)
{
    m_sourceFps = fps;
    writeWidgets();
}

void ParameterPanel::showRunSummary(const SegmentationParams& used, double ncutValue, double seconds, const QString& status)
{
    QStringList parts;
    if (usesGraph(used.method)) {
        parts << tr("σ = %1 frames (%2 s)").arg(used.sigmaFrames, 0, 'f', 0).arg(used.sigmaSeconds(), 0, 'f', 2);
        if (std::isfinite(ncutValue))
            parts << tr("Ncut = %1").arg(ncutValue, 0, 'f', 3);
    }
    parts << tr("K = %1").arg(used.k);
    parts << tr("%1 ms").arg(seconds * 1000.0, 0, 'f', 0);
    QString text = parts.join(QStringLiteral(" · "));
    if (!status.isEmpty())
        text += QStringLiteral("\n") + status;
    m_summary->setText(text);
}

void ParameterPanel::clearRunSummary()
{
    m_summary->clear();
}

void ParameterPanel::readWidgets()
{
    if (m_updating)
        return;
    SegmentationParams p = m_params;
    p.method = Method(m_method->currentData().toInt());
    p.featureSet = FeatureSet(m_featureSet->currentData().toInt());
    p.refineCuts = m_refineCuts->isChecked();
    p.workingFps = m_workingFps->value();
    p.sigmaFrames = m_sigmaFrames->value();
    if (p.workingFps != m_params.workingFps) // keep sigma's seconds, not its frames
        p.sigmaFrames = std::max(1.0, std::round(m_params.sigmaSeconds() * p.workingFps));
    p.autoSigma = m_autoSigma->isChecked();
    p.k = m_k->value();
    p.autoK = m_autoK->isChecked();
    p.minSegmentSeconds = m_minSegment->value();
    const bool different = !(p == m_params);
    const bool kChanged = p.k != m_params.k || p.autoK != m_params.autoK;
    m_params = p;
    writeWidgets(); // refresh derived fields (seconds, enabled state)
    if (kChanged)
        emit kChangedByUser(m_params.k);
    if (different)
        emit paramsChanged(m_params);
}

void ParameterPanel::writeWidgets()
{
    // Setting an unchanged value would still rewrite the box's text and lose what the user
    // is typing there when a result arrives.
    auto set = [](auto* box, auto value) {
        if (box->value() != value)
            box->setValue(value);
    };
    m_updating = true;
    m_method->setCurrentIndex(m_method->findData(int(m_params.method)));
    m_featureSet->setCurrentIndex(m_featureSet->findData(int(m_params.featureSet)));
    m_refineCuts->setChecked(m_params.refineCuts);
    set(m_workingFps, m_params.workingFps);
    m_fpsNote->setText(tr("source %1 fps").arg(m_sourceFps, 0, 'f', 0));
    set(m_sigmaFrames, m_params.sigmaFrames);
    set(m_sigmaSeconds, m_params.sigmaSeconds());
    m_sigmaFrames->setToolTip(tr("Sigma in working frames at %1 fps").arg(m_params.workingFps, 0, 'f', 0));
    m_autoSigma->setChecked(m_params.autoSigma);
    set(m_k, m_params.k);
    m_autoK->setChecked(m_params.autoK);
    set(m_minSegment, m_params.minSegmentSeconds);
    m_updating = false;
    updateEnabled();
}

void ParameterPanel::updateEnabled()
{
    const bool graph = usesGraph(m_params.method);
    m_sigmaFrames->setEnabled(graph && !m_params.autoSigma);
    m_sigmaSeconds->setEnabled(graph && !m_params.autoSigma);
    m_autoSigma->setEnabled(graph);
    m_refineCuts->setEnabled(graph && m_params.featureSet == FeatureSet::Windowed);
    m_k->setEnabled(!m_params.autoK);
}

} // namespace motioncuts
