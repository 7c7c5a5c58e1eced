// SPDX-License-Identifier: MIT
#include "ui/dialogs/export_folder.h"

#include <QDir>
#include <QSettings>
#include <QStandardPaths>

namespace motioncuts {

namespace {
// Not the old "export/folder": that mostly holds the clip folder the old dialog proposed.
const QString FolderKey = QStringLiteral("export/lastFolder");
}

QString ExportFolder::suggestion(const QString& clipName)
{
    const QString last = QSettings().value(FolderKey).toString();
    if (!last.isEmpty())
        return last;
    QString documents = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    if (documents.isEmpty())
        documents = QDir::homePath();
    return QDir(documents).absoluteFilePath(clipName + QStringLiteral("_segments"));
}

void ExportFolder::remember(const QString& folder)
{
    QSettings().setValue(FolderKey, QDir(folder).absolutePath());
}

} // namespace motioncuts
