// SPDX-License-Identifier: MIT
#pragma once

#include "core/library/library_exporter.h"

#include <QObject>
#include <QString>

class QWidget;

namespace motioncuts {

class LibraryDocument;
class UserDialogs;

/// The user-facing steps of working with a library, through UserDialogs: choosing a folder
/// and where its library file is kept (asking before writing into the folder; a folder
/// that cannot be written keeps it in the application's data folder), and exporting with
/// progress and cancel, asking before overwriting anything.
class LibraryWorkflow : public QObject {
    Q_OBJECT
public:
    /// None is owned; all must outlive the workflow.
    LibraryWorkflow(LibraryDocument* library, UserDialogs* dialogs, QWidget* parent);

    /// Asks for a folder, then open().
    bool openFolderDialog();
    /// Opens `folder` as the library: its file in the folder when one is there or the user
    /// agrees and the folder is writable, otherwise in the application's data folder.
    bool open(const QString& folder);
    /// Asks how to export, then exports with a progress dialog.
    bool exportDialog();

signals:
    void exportDone(const QStringList& files);

private:
    void startExport(const LibraryExportOptions& options);

    LibraryDocument* m_library;
    UserDialogs* m_dialogs;
    QWidget* m_parent;
    LibraryExportOptions m_lastExport; ///< asked again with overwrite when files exist
};

} // namespace motioncuts
