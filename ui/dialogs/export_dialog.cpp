// SPDX-License-Identifier: MIT
#include "ui/dialogs/export_dialog.h"

#include "core/skeleton/clip.h"
#include "ui/dialogs/export_folder.h"
#include "ui/session/cut_document.h"
#include "ui/session/editor_session.h"
#include "ui/workers/segment_exporter.h"

#include <QProgressDialog>

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

namespace motioncuts {

ExportDialog::ExportDialog(const QString& folder, int segmentCount, int selectedCount, QWidget* parent)
    : QDialog(parent)
    , m_folder(new QLineEdit(folder))
    , m_folderNote(new QLabel)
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
    // A label made by addRow() has no buddy for a row that is a layout, and shows its '&'.
    auto* folderLabel = new QLabel(tr("&Folder:"));
    folderLabel->setBuddy(m_folder);
    form->addRow(folderLabel, folderRow);
    m_folderNote->setWordWrap(true);
    m_folderNote->setForegroundRole(QPalette::PlaceholderText);
    form->addRow(QString(), m_folderNote);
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
    m_bvh->setChecked(settings.value(QStringLiteral("export/bvh"), true).toBool());
    m_csv->setChecked(settings.value(QStringLiteral("export/csv"), true).toBool());
    m_json->setChecked(settings.value(QStringLiteral("export/json"), true).toBool());
    m_audacity->setChecked(settings.value(QStringLiteral("export/audacity"), true).toBool());
    // The current segment is always selected in the list: that is no wish to export it alone.
    m_selectedOnly->setEnabled(selectedCount > 0);
    m_selectedOnly->setChecked(false);

    connect(browse, &QPushButton::clicked, this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Export to"), m_folder->text());
        if (!dir.isEmpty())
            m_folder->setText(dir);
    });
    connect(buttons, &QDialogButtonBox::accepted, this, &ExportDialog::exportPressed);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    for (QCheckBox* box : {m_amc, m_bvh, m_csv, m_json, m_audacity})
        connect(box, &QCheckBox::toggled, this, &ExportDialog::updateOk);
    connect(m_folder, &QLineEdit::textChanged, this, &ExportDialog::updateOk);
    updateOk();
}

void ExportDialog::setAmcUnavailable(const QString& reason)
{
    m_amc->setChecked(false);
    m_amc->setEnabled(false);
    m_amc->setToolTip(reason);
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
    const QFileInfo info(folder());
    const bool isFile = info.exists() && !info.isDir();
    m_ok->setEnabled(any && !folder().isEmpty() && !isFile);
    if (folder().isEmpty())
        m_folderNote->setText(tr("Choose a folder to export to."));
    else if (isFile)
        m_folderNote->setText(tr("%1 is a file, not a folder.").arg(info.fileName()));
    else if (!info.exists())
        m_folderNote->setText(tr("The folder does not exist yet; Export creates it."));
    else
        m_folderNote->clear();
}

void ExportDialog::exportPressed()
{
    if (!QDir().mkpath(folder())) {
        m_folderNote->setText(tr("Cannot create the folder %1.").arg(QDir::toNativeSeparators(folder())));
        return;
    }
    QSettings s;
    if (m_amc->isEnabled()) // a BVH clip's "no AMC" is no choice for the next clip
        s.setValue(QStringLiteral("export/amc"), amc());
    s.setValue(QStringLiteral("export/bvh"), bvh());
    s.setValue(QStringLiteral("export/csv"), cutsCsv());
    s.setValue(QStringLiteral("export/json"), cutsJson());
    s.setValue(QStringLiteral("export/audacity"), audacity());
    accept();
}

bool ExportDialog::exportSegments(EditorSession* session, const std::vector<int>& selected, QWidget* parent)
{
    if (!session->hasClip())
        return false;
    ExportDialog dialog(ExportFolder::suggestion(session->trialName()), session->cuts()->segmentCount(), int(selected.size()), parent);
    if (session->clip()->format == ClipFormat::Bvh)
        dialog.setAmcUnavailable(tr("A BVH skeleton cannot be written as an ASF: its joints' children may start anywhere."));
    if (dialog.exec() != QDialog::Accepted)
        return false;
    ExportFolder::remember(dialog.folder());
    ExportRequest request = session->exportRequest(dialog.folder(), dialog.selectedOnly() ? selected : std::vector<int>{});
    request.amc = dialog.amc();
    request.bvh = dialog.bvh();
    request.cutsCsv = dialog.cutsCsv();
    request.cutsJson = dialog.cutsJson();
    request.audacity = dialog.audacity();
    if (!session->startExport(request))
        return false;
    SegmentExporter* exporter = session->exporter();
    auto* progress = new QProgressDialog(tr("Exporting segments…"), tr("Cancel"), 0, 0, parent);
    progress->setWindowModality(Qt::WindowModal);
    progress->setMinimumDuration(300);
    progress->setAttribute(Qt::WA_DeleteOnClose);
    connect(exporter, &SegmentExporter::progress, progress, [progress](int done, int total) {
        progress->setMaximum(total);
        progress->setValue(done);
    });
    connect(progress, &QProgressDialog::canceled, exporter, &SegmentExporter::cancel);
    connect(exporter, &SegmentExporter::finished, progress, &QProgressDialog::close);
    return true;
}

} // namespace motioncuts
