// SPDX-License-Identifier: MIT
#include "ui/dialogs/console_dialogs.h"

#include <QTextStream>

namespace motioncuts {

void ConsoleDialogs::showError(QWidget*, const QString& title, const QString& text, const QString& details)
{
    QTextStream err(stderr);
    err << "motioncuts: " << title << ": " << text << '\n';
    if (!details.isEmpty())
        err << details << '\n';
}

void ConsoleDialogs::showInformation(QWidget*, const QString& title, const QString& text)
{
    QTextStream(stderr) << "motioncuts: " << title << ": " << text << '\n';
}

bool ConsoleDialogs::confirm(QWidget*, const QString& title, const QString&)
{
    QTextStream(stderr) << "motioncuts: " << title << " -> no\n";
    return false;
}

UserDialogs::SaveChoice ConsoleDialogs::askSaveChanges(QWidget*, const QString&)
{
    return SaveChoice::Discard;
}

QString ConsoleDialogs::openFileName(QWidget*, const QString& title, const QString&, const QString&)
{
    QTextStream(stderr) << "motioncuts: " << title << ": no file chosen (unattended run)\n";
    return {};
}

QString ConsoleDialogs::saveFileName(QWidget*, const QString&, const QString&, const QString&)
{
    return {};
}

QString ConsoleDialogs::existingFolder(QWidget*, const QString& title, const QString&)
{
    QTextStream(stderr) << "motioncuts: " << title << " -> cancelled (unattended)\n";
    return {};
}

std::optional<LibraryExportOptions> ConsoleDialogs::chooseLibraryExport(QWidget*, const QString&, const std::vector<BehaviourChoice>&)
{
    QTextStream(stderr) << "motioncuts: library export -> cancelled (unattended)\n";
    return std::nullopt;
}

UserDialogs::RecoveryChoice ConsoleDialogs::chooseRecovery(QWidget*, const QList<RecoverableSession>&)
{
    return {};
}

} // namespace motioncuts
