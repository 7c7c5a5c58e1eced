// SPDX-License-Identifier: MIT
#include "ui/export_dialog.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

namespace motioncuts {

ExportDialog::ExportDialog(const QString& folder, int segmentCount, int selectedCount, QWidget* parent)
    : QDialog(parent)
    , m_folder(new QLineEdit(folder))
    , m_selectedOnly(new QCheckBox(tr("Only the %n selected segment(s)", nullptr, selectedCount)))
    , m_amc(new QCheckBox(tr("AMC motion per segment (+ ASF skeleton)")))
    , m_bvh(new QCheckBox(tr("BVH motion per segment")))
    , m_csv(new QCheckBox(tr("Cut list as CSV")))
    , m_json(new QCheckBox(tr("Cut list as JSON, with the parameters used")))
    , m_audacity(new QCheckBox(tr("Audacity label track")))
{
    setWindowTitle(tr("Export Segments"));
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    auto* folderRow = new QHBoxLayout;
    folderRow->addWidget(m_folder, 1);
    auto* browse = new QPushButton(tr("Browse…"));
    folderRow->addWidget(browse);
    form->addRow(tr("&Folder:"), folderRow);
    layout->addLayout(form);

    auto* motion = new QGroupBox(tr("Motion (%n segment(s))", nullptr, segmentCount));
    auto* motionLayout = new QVBoxLayout(motion);
    motionLayout->addWidget(m_amc);
    motionLayout->addWidget(m_bvh);
    motionLayout->addWidget(m_selectedOnly);
    layout->addWidget(motion);
    auto* cuts = new QGroupBox(tr("Cut list"));
    auto* cutsLayout = new QVBoxLayout(cuts);
    cutsLayout->addWidget(m_csv);
    cutsLayout->addWidget(m_json);
    cutsLayout->addWidget(m_audacity);
    layout->addWidget(cuts);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    m_ok = buttons->button(QDialogButtonBox::Ok);
    m_ok->setText(tr("Export"));
    layout->addWidget(buttons);

    const QSettings settings;
    m_amc->setChecked(settings.value(QStringLiteral("export/amc"), true).toBool());
    m_bvh->setChecked(settings.value(QStringLiteral("export/bvh"), false).toBool());
    m_csv->setChecked(settings.value(QStringLiteral("export/csv"), true).toBool());
    m_json->setChecked(settings.value(QStringLiteral("export/json"), true).toBool());
    m_audacity->setChecked(settings.value(QStringLiteral("export/audacity"), false).toBool());
    m_selectedOnly->setEnabled(selectedCount > 0);
    m_selectedOnly->setChecked(selectedCount > 0 && selectedCount < segmentCount);

    connect(browse, &QPushButton::clicked, this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Export to"), m_folder->text());
        if (!dir.isEmpty())
            m_folder->setText(dir);
    });
    connect(buttons, &QDialogButtonBox::accepted, this, [this] {
        QSettings s;
        s.setValue(QStringLiteral("export/amc"), amc());
        s.setValue(QStringLiteral("export/bvh"), bvh());
        s.setValue(QStringLiteral("export/csv"), cutsCsv());
        s.setValue(QStringLiteral("export/json"), cutsJson());
        s.setValue(QStringLiteral("export/audacity"), audacity());
        accept();
    });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    for (QCheckBox* box : {m_amc, m_bvh, m_csv, m_json, m_audacity})
        connect(box, &QCheckBox::toggled, this, &ExportDialog::updateOk);
    connect(m_folder, &QLineEdit::textChanged, this, &ExportDialog::updateOk);
    updateOk();
}

QString ExportDialog::folder() const { return m_folder->text().trimmed(); }
bool ExportDialog::selectedOnly() const { return m_selectedOnly->isEnabled() && m_selectedOnly->isChecked(); }
bool ExportDialog::amc() const { return m_amc->isChecked(); }
bool ExportDialog::bvh() const { return m_bvh->isChecked(); }
bool ExportDialog::cutsCsv() const { return m_csv->isChecked(); }
bool ExportDialog::cutsJson() const { return m_json->isChecked(); }
bool ExportDialog::audacity() const { return m_audacity->isChecked(); }

void ExportDialog::updateOk()
{
    const bool any = amc() || bvh() || cutsCsv() || cutsJson() || audacity();
    m_ok->setEnabled(any && QFileInfo(folder()).isDir());
}

} // namespace motioncuts
