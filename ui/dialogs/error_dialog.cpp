// SPDX-License-Identifier: MIT
#include "ui/dialogs/error_dialog.h"

#include "core/io/parse_error.h"

#include <QDir>
#include <QFileInfo>
#include <QObject>

namespace motioncuts {

QString ErrorDialog::describe(const ParseError& error)
{
    QString where = QFileInfo(QString::fromStdString(error.path())).fileName();
    if (error.line() > 0)
        where += QObject::tr(", line %1").arg(error.line());
    if (error.column() > 0)
        where += QObject::tr(", column %1").arg(error.column());
    return QObject::tr("%1: %2").arg(where, QString::fromStdString(error.message()));
}

QString ErrorDialog::details(const ParseError& error)
{
    return QObject::tr("File: %1\nLine: %2\nColumn: %3\n\n%4")
        .arg(QDir::toNativeSeparators(QString::fromStdString(error.path())))
        .arg(error.line())
        .arg(error.column())
        .arg(QString::fromStdString(error.what()));
}

} // namespace motioncuts
