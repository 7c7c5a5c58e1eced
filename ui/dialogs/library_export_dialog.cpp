// SPDX-License-Identifier: MIT
#include "ui/dialogs/library_export_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>

namespace motioncuts {

LibraryExportDialog::LibraryExportDialog(const QString& folder, const std::vector<Behaviour>& behaviours, QWidget* parent)
    : QDialog(parent)
{
    setWindowTitle(tr("Export Library"));
    auto* form = new QFormLayout;
    m_folder = new QLineEdit(folder);
    auto* browse = new QToolButton;
    browse->setText(tr("…"));
    browse->setToolTip(tr("Choose the folder"));
    auto* folderRow = new QHBoxLayout;
    folderRow->addWidget(m_folder, 1);
    folderRow->addWidget(browse);
    form->addRow(tr("Fol&der:"), folderRow);
    m_format = new QComboBox;
    m_format->addItem(tr("Each clip's own (AMC + ASF or BVH)"), int(LibraryExportOptions::Format::Source));
    m_format->addItem(tr("BVH"), int(LibraryExportOptions::Format::Bvh));
    m_format->addItem(tr("AMC + ASF"), int(LibraryExportOptions::Format::Amc));
    m_format->addItem(tr("AMC + ASF and BVH"), int(LibraryExportOptions::Format::Both));
    form->addRow(tr("&Format:"), m_format);
    m_template = new QLineEdit(QStringLiteral("{clip}_{index}_{label}"));
    m_template->setToolTip(tr("{clip}, {index}, {label}, {start} and {end} are replaced per segment"));
    form->addRow(tr("&Names:"), m_template);
    m_templateNote = new QLabel;
    m_templateNote->setWordWrap(true);
    form->addRow(QString(), m_templateNote);
    m_behaviours = new QListWidget;
    for (const Behaviour& b : behaviours) {
        auto* item = new QListWidgetItem(tr("%1 (%n segment(s))", nullptr, b.segments).arg(b.name), m_behaviours);
        item->setData(Qt::UserRole, b.label);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(Qt::Checked);
    }
    m_behaviours->setMaximumHeight(140);
    form->addRow(tr("&Behaviours:"), m_behaviours);
    m_recentre = new QCheckBox(tr("&Re-centre the root at each segment's first frame"));
    form->addRow(QString(), m_recentre);
    m_handles = new QSpinBox;
    m_handles->setRange(0, 10000);
    m_handles->setSuffix(tr(" frames"));
    m_handles->setToolTip(tr("Context written before and after each segment, within the clip"));
    form->addRow(tr("&Handles:"), m_handles);
    m_resample = new QCheckBox(tr("Resample &to"));
    m_fps = new QDoubleSpinBox;
    m_fps->setRange(1.0, 1000.0);
    m_fps->setValue(30.0);
    m_fps->setSuffix(tr(" fps"));
    m_fps->setEnabled(false);
    auto* fpsRow = new QHBoxLayout;
    fpsRow->addWidget(m_resample);
    fpsRow->addWidget(m_fps, 1);
    form->addRow(QString(), fpsRow);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Cancel);
    m_ok = buttons->addButton(tr("&Export"), QDialogButtonBox::AcceptRole);
    m_ok->setDefault(true);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(new QLabel(tr("A manifest (manifest.csv and manifest.json) lists every file written.")));
    layout->addWidget(buttons);

    connect(browse, &QToolButton::clicked, this, [this] {
        const QString chosen = QFileDialog::getExistingDirectory(this, tr("Export Library To"), m_folder->text());
        if (!chosen.isEmpty())
            m_folder->setText(chosen);
    });
    connect(m_resample, &QCheckBox::toggled, m_fps, &QWidget::setEnabled);
    connect(m_template, &QLineEdit::textChanged, this, &LibraryExportDialog::validate);
    connect(m_folder, &QLineEdit::textChanged, this, &LibraryExportDialog::validate);
    connect(m_behaviours, &QListWidget::itemChanged, this, &LibraryExportDialog::validate);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    validate();
}

void LibraryExportDialog::validate()
{
    QString problem;
    try {
        (void)LibraryExporter::fileStem(m_template->text().toStdString(), "clip", 1, 1, "label", 1, 2);
    } catch (const std::invalid_argument& error) {
        problem = QString::fromStdString(error.what());
    }
    bool anyBehaviour = m_behaviours->count() == 0;
    for (int i = 0; i < m_behaviours->count(); ++i)
        anyBehaviour = anyBehaviour || m_behaviours->item(i)->checkState() == Qt::Checked;
    if (problem.isEmpty() && !anyBehaviour)
        problem = tr("Choose at least one behaviour.");
    if (problem.isEmpty() && m_folder->text().trimmed().isEmpty())
        problem = tr("Choose a folder.");
    m_templateNote->setText(problem);
    m_templateNote->setVisible(!problem.isEmpty());
    m_ok->setEnabled(problem.isEmpty());
}

LibraryExportOptions LibraryExportDialog::options() const
{
    LibraryExportOptions options;
    options.outFolder = std::filesystem::path(m_folder->text().trimmed().toStdString());
    options.format = LibraryExportOptions::Format(m_format->currentData().toInt());
    options.nameTemplate = m_template->text().toStdString();
    std::set<int> chosen;
    bool all = true;
    for (int i = 0; i < m_behaviours->count(); ++i) {
        if (m_behaviours->item(i)->checkState() == Qt::Checked)
            chosen.insert(m_behaviours->item(i)->data(Qt::UserRole).toInt());
        else
            all = false;
    }
    if (!all)
        options.behaviours = chosen;
    options.recentre = m_recentre->isChecked();
    options.handleFrames = m_handles->value();
    if (m_resample->isChecked())
        options.fps = m_fps->value();
    return options;
}

} // namespace motioncuts
