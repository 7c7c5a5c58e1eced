// SPDX-License-Identifier: MIT
#include "ui/panels/ground_truth_panel.h"

#include "ui/session/editor_session.h"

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

GroundTruthPanel::GroundTruthPanel(EditorSession* session, QWidget* parent)
    : QWidget(parent)
    , m_session(session)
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
    connect(m_useK, &QPushButton::clicked, m_session, &EditorSession::useGroundTruthK);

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

    connect(m_tolerance, &QDoubleSpinBox::valueChanged, m_session, &EditorSession::setToleranceSeconds);
    connect(m_session, &EditorSession::toleranceChanged, this, [this](double seconds) {
        if (m_tolerance->value() != seconds)
            m_tolerance->setValue(seconds);
    });
    connect(m_session, &EditorSession::groundTruthChanged, this, &GroundTruthPanel::showSource);
    connect(m_session, &EditorSession::evaluationChanged, this, &GroundTruthPanel::showScores);
    connect(m_session, &EditorSession::suggestedKChanged, this, &GroundTruthPanel::showSuggestedK);
    m_tolerance->setValue(m_session->toleranceSeconds());
    showSource();
    showScores();
    showSuggestedK(m_session->suggestedK());
}

void GroundTruthPanel::showSource()
{
    const auto& truth = m_session->groundTruth();
    if (!truth) {
        m_source->setText(tr("No ground truth loaded.\nFile ▸ Load Ground Truth…"));
        m_source->setToolTip({});
        return;
    }
    const QString path = m_session->groundTruthPath();
    m_source->setText(tr("<b>%1</b> · trial %2<br>%3 behaviours, %4 cuts")
                          .arg(QFileInfo(path).fileName().toHtmlEscaped(), QString::fromStdString(truth->trial).toHtmlEscaped())
                          .arg(truth->segments.size())
                          .arg(truth->cuts.size()));
    m_source->setToolTip(path);
}

void GroundTruthPanel::showSuggestedK(int k)
{
    m_useK->setText(tr("Use K = %1 from ground truth").arg(k));
    m_useK->setVisible(k > 0);
}

void GroundTruthPanel::showScores()
{
    const auto& evaluation = m_session->evaluation();
    const bool have = evaluation.has_value();
    auto percent = [have](double v) { return have ? QString::number(v, 'f', 1) + QStringLiteral("%") : QStringLiteral("–"); };
    m_precisionLabel->setText(percent(have ? evaluation->precision : 0.0));
    m_recallLabel->setText(percent(have ? evaluation->recall : 0.0));
    m_f1Label->setText(percent(have ? evaluation->f1 : 0.0));
    m_f1Bar->setValue(have ? int(std::lround(evaluation->f1)) : 0);
    m_f1Bar->setVisible(have);
    if (!have) {
        m_detail->clear();
        return;
    }
    const int matched = int(std::count(evaluation->reportedMatched.begin(), evaluation->reportedMatched.end(), true));
    m_detail->setText(tr("%1 of %2 reported cuts match a true cut (filled handles; unmatched ones are hollow with a cross); %3 of %4 true cuts found.")
                          .arg(matched)
                          .arg(evaluation->reported)
                          .arg(evaluation->correct)
                          .arg(evaluation->truth));
}

} // namespace motioncuts
