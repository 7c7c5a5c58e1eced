// SPDX-License-Identifier: MIT
#include "ui/library/library_workflow.h"

#include "ui/dialogs/user_dialogs.h"
#include "ui/library/library_document.h"

#include <QDir>
#include <QFileInfo>
#include <QProgressDialog>
#include <QSettings>
#include <QStandardPaths>

#include <cmath>

namespace motioncuts {

LibraryWorkflow::LibraryWorkflow(LibraryDocument* library, UserDialogs* dialogs, QWidget* parent)
    : QObject(parent)
    , m_library(library)
    , m_dialogs(dialogs)
    , m_parent(parent)
{
    connect(m_library, &LibraryDocument::exportFinished, this,
            [this](const QStringList& files, const QString& error, bool cancelled, bool exists) {
                if (exists && m_dialogs->confirm(m_parent, tr("Overwrite files?"),
                                                 tr("%1\n\nOverwrite the existing files?").arg(error))) {
                    LibraryExportOptions again = m_lastExport;
                    again.overwrite = true;
                    startExport(again);
                    return;
                }
                if (!error.isEmpty() && !exists)
                    m_dialogs->showError(m_parent, tr("Library export failed"), tr("Nothing was exported: %1").arg(error), {});
                if (error.isEmpty() && !cancelled)
                    emit exportDone(files);
            });
}

bool LibraryWorkflow::openFolderDialog()
{
    const QString last = QSettings().value(QStringLiteral("library/lastFolder")).toString();
    const QString folder = m_dialogs->existingFolder(m_parent, tr("Open Library Folder"), last);
    return !folder.isEmpty() && open(folder);
}

bool LibraryWorkflow::open(const QString& folder)
{
    const QString inFolder = LibraryDocument::libraryFileFor(folder, true);
    const QString inData = LibraryDocument::libraryFileFor(folder, false);
    QString file;
    if (QFileInfo::exists(inFolder))
        file = inFolder;
    else if (QFileInfo::exists(inData))
        file = inData;
    else if (QFileInfo(folder).isWritable()
             && m_dialogs->confirm(m_parent, tr("Keep the library in the folder?"),
                                   tr("MotionCuts keeps what it finds (cuts, behaviours, your edits) in a library file. "
                                      "Write it into %1 (library.mclib), so it travels with the clips? "
                                      "Otherwise it is kept in your MotionCuts data folder.")
                                       .arg(QDir::toNativeSeparators(folder))))
        file = inFolder;
    else
        file = inData;
    QSettings().setValue(QStringLiteral("library/lastFolder"), QFileInfo(folder).absoluteFilePath());
    return m_library->open(folder, file);
}

bool LibraryWorkflow::exportDialog()
{
    if (!m_library->isOpen() || m_library->isUpdating() || m_library->isExporting())
        return false;
    std::vector<UserDialogs::BehaviourChoice> behaviours;
    for (const LibraryDocument::Behaviour& b : m_library->behaviours())
        behaviours.push_back({b.label, b.name, b.segments});
    const QString documents = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    const QString suggestion = QDir(documents).filePath(QFileInfo(m_library->folder()).fileName() + QStringLiteral("_library"));
    const QString folder = QSettings().value(QStringLiteral("library/lastExport"), suggestion).toString();
    std::optional<LibraryExportOptions> options = m_dialogs->chooseLibraryExport(m_parent, folder, behaviours);
    if (!options)
        return false;
    options->overwrite = false; // asked when files exist
    QSettings().setValue(QStringLiteral("library/lastExport"), QString::fromStdString(options->outFolder.string()));
    startExport(*options);
    return true;
}

void LibraryWorkflow::startExport(const LibraryExportOptions& options)
{
    m_lastExport = options;
    if (!m_library->startExport(options))
        return;
    auto* progress = new QProgressDialog(tr("Exporting the library…"), tr("Cancel"), 0, 1000, m_parent);
    progress->setWindowModality(Qt::WindowModal);
    progress->setMinimumDuration(300);
    progress->setAttribute(Qt::WA_DeleteOnClose);
    connect(m_library, &LibraryDocument::exportProgress, progress, [progress](double fraction) {
        progress->setValue(int(std::lround(fraction * 1000)));
    });
    connect(progress, &QProgressDialog::canceled, m_library, &LibraryDocument::cancelExport);
    connect(m_library, &LibraryDocument::exportFinished, progress, &QProgressDialog::close);
}

} // namespace motioncuts
