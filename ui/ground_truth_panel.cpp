// SPDX-License-Identifier: MIT
#include "ui/ground_truth_panel.h"

#include "core/eval/cut_evaluation.h"
#include "core/io/ground_truth_reader.h"

#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace motioncuts {

namespace {

struct Scores {
    double precision = 0.0, recall = 0.0, f1 = 0.0;
    int matchedTrue = 0;
    std::vector<bool> matched;
};

// The one place the panel reaches into core/eval.
Scores scoreCuts(const std::vector<int>& cuts, const GroundTruth& truth, double toleranceSeconds, double fps)
{
    EvaluationOptions options;
    options.toleranceSeconds = toleranceSeconds;
    options.fps = fps;
    const CutEvaluation evaluation = evaluateCuts(cuts, truth, options);
    Scores s;
    s.precision = evaluation.precision;
    s.recall = evaluation.recall;
    s.f1 = evaluation.f1;
    s.matchedTrue = evaluation.correct;
    s.matched = evaluation.reportedMatched;
    return s;
}

QLabel* scoreLabel()
{
    auto* label = new QLabel(QStringLiteral("–"));
    QFont f = label->font();
    f.setPointSizeF(f.pointSizeF() * 1.5);
    f.setBold(true);
    label->setFont(f);
    label->setAlignment(Qt::AlignCenter);
    return label;
}

} // namespace

GroundTruthPanel::GroundTruthPanel(QWidget* parent)
    : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    m_source = new QLabel(tr("No ground truth loaded.\nFile ▸ Load Ground Truth…"));
    m_source->setWordWrap(true);
    layout->addWidget(m_source);
    // An offer, never applied by itself: animators often want another K than the annotator's.
    m_useK = new QPushButton;
    m_useK->setFlat(true);
    m_useK->setCursor(Qt::PointingHandCursor);
    m_useK->setStyleSheet(QStringLiteral("QPushButton { color: palette(link); text-align: left; padding: 2px 0; }"
                                         "QPushButton:hover { text-decoration: underline; }"));
    m_useK->setToolTip(tr("Re-run the segmentation with as many segments as the ground truth has behaviours (undoable)"));
    m_useK->hide();
    layout->addWidget(m_useK);
    connect(m_useK, &QPushButton::clicked, this, [this] {
        if (m_suggestedK > 0)
            emit useKRequested(m_suggestedK);
    });

    auto* form = new QFormLayout;
    m_tolerance = new QDoubleSpinBox;
    m_tolerance->setRange(0.0, 10.0);
    m_tolerance->setDecimals(2);
    m_tolerance->setSingleStep(0.25);
    m_tolerance->setValue(1.0);
    m_tolerance->setSuffix(tr(" s"));
    m_tolerance->setToolTip(tr("A reported cut counts as correct within this distance of a true cut's transition window"));
    form->addRow(tr("&Tolerance:"), m_tolerance);
    layout->addLayout(form);

    auto* grid = new QGridLayout;
    m_precisionLabel = scoreLabel();
    m_recallLabel = scoreLabel();
    m_f1Label = scoreLabel();
    int column = 0;
    for (auto [title, label] : {std::pair{tr("Precision"), m_precisionLabel}, std::pair{tr("Recall"), m_recallLabel},
                                std::pair{tr("F1"), m_f1Label}}) {
        auto* caption = new QLabel(title);
        caption->setAlignment(Qt::AlignCenter);
        caption->setForegroundRole(QPalette::PlaceholderText);
        grid->addWidget(label, 0, column);
        grid->addWidget(caption, 1, column);
        ++column;
    }
    layout->addLayout(grid);
    m_f1Bar = new QProgressBar;
    m_f1Bar->setRange(0, 100);
    m_f1Bar->setTextVisible(false);
    m_f1Bar->setMaximumHeight(6);
    layout->addWidget(m_f1Bar);
    m_detail = new QLabel;
    m_detail->setWordWrap(true);
    layout->addWidget(m_detail);
    layout->addStretch(1);

    connect(m_tolerance, &QDoubleSpinBox::valueChanged, this, [this](double seconds) {
        evaluate();
        emit toleranceChanged(seconds);
    });
    showScores();
}

void GroundTruthPanel::load(const QString& path, const QString& trial)
{
    // Throws ParseError before anything changes.
    GroundTruth truth = GroundTruthReader::read(path.toStdString(), trial.toStdString());
    setGroundTruth(std::move(truth), path);
}

void GroundTruthPanel::setGroundTruth(GroundTruth truth, const QString& path)
{
    m_truth = std::move(truth);
    m_path = path;
    m_source->setText(tr("<b>%1</b> · trial %2<br>%3 behaviours, %4 cuts")
                          .arg(QFileInfo(path).fileName().toHtmlEscaped(), QString::fromStdString(m_truth->trial).toHtmlEscaped())
                          .arg(m_truth->segments.size())
                          .arg(m_truth->cuts.size()));
    m_source->setToolTip(path);
    evaluate();
}

void GroundTruthPanel::clear()
{
    m_truth.reset();
    m_path.clear();
    m_source->setText(tr("No ground truth loaded.\nFile ▸ Load Ground Truth…"));
    evaluate();
}

double GroundTruthPanel::toleranceSeconds() const { return m_tolerance->value(); }

void GroundTruthPanel::setToleranceSeconds(double seconds) { m_tolerance->setValue(seconds); }

void GroundTruthPanel::setFps(double fps)
{
    m_fps = fps > 0 ? fps : 120.0;
    evaluate();
}

void GroundTruthPanel::setCuts(const std::vector<int>& cuts)
{
    m_cuts = cuts;
    evaluate();
}

int GroundTruthPanel::segmentCount() const
{
    if (!m_truth)
        return 0;
    // A plain cuts CSV has no segment rows; its cuts still bound cuts + 1 behaviours.
    return m_truth->segments.empty() ? int(m_truth->cuts.size()) + 1 : int(m_truth->segments.size());
}

void GroundTruthPanel::setSuggestedK(int k)
{
    m_suggestedK = std::max(0, k);
    m_useK->setText(tr("Use K = %1 from ground truth").arg(m_suggestedK));
    m_useK->setVisible(m_suggestedK > 0);
}

std::vector<int> GroundTruthPanel::groundTruthCuts() const
{
    std::vector<int> cuts;
    if (m_truth)
        for (const GroundTruthCut& cut : m_truth->cuts)
            cuts.push_back(cut.frame);
    return cuts;
}

void GroundTruthPanel::evaluate()
{
    if (!m_truth) {
        m_matched.clear();
        m_precision = m_recall = m_f1 = 0.0;
        m_matchedTrue = 0;
    } else {
        Scores s = scoreCuts(m_cuts, *m_truth, toleranceSeconds(), m_fps);
        m_matched = std::move(s.matched);
        m_precision = s.precision;
        m_recall = s.recall;
        m_f1 = s.f1;
        m_matchedTrue = s.matchedTrue;
    }
    showScores();
    emit evaluationChanged();
}

void GroundTruthPanel::showScores()
{
    const bool have = m_truth.has_value();
    auto percent = [have](double v) { return have ? QString::number(v, 'f', 1) + QStringLiteral("%") : QStringLiteral("–"); };
    m_precisionLabel->setText(percent(m_precision));
    m_recallLabel->setText(percent(m_recall));
    m_f1Label->setText(percent(m_f1));
    m_f1Bar->setValue(have ? int(std::lround(m_f1)) : 0);
    m_f1Bar->setVisible(have);
    if (!have) {
        m_detail->clear();
        return;
    }
    const int matched = int(std::count(m_matched.begin(), m_matched.end(), true));
    m_detail->setText(tr("%1 of %2 reported cuts match a true cut (green on the timeline); %3 of %4 true cuts found.")
                          .arg(matched)
                          .arg(m_cuts.size())
                          .arg(m_matchedTrue)
                          .arg(m_truth->cuts.size()));
}

} // namespace motioncuts
