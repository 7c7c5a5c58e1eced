// SPDX-License-Identifier: MIT
#include "ui/dialogs/user_dialogs.h"

#include "ui/dialogs/library_export_dialog.h"
#include "ui/dialogs/recovery_dialog.h"

#include <QFileDialog>
#include <QMessageBox>

namespace motioncuts {

void UserDialogs::showError(QWidget* parent, const QString& title, const QString& text, const QString& details)
{
    QMessageBox box(QMessageBox::Warning, title, text, QMessageBox::Ok, parent);
    if (!details.isEmpty())
        box.setDetailedText(details);
    box.exec();
}

void UserDialogs::showInformation(QWidget* parent, const QString& title, const QString& text)
{
    QMessageBox::information(parent, title, text);
}

bool UserDialogs::confirm(QWidget* parent, const QString& title, const QString& text)
{
    return QMessageBox::question(parent, title, text, QMessageBox::Yes | QMessageBox::No, QMessageBox::No) == QMessageBox::Yes;
}

UserDialogs::SaveChoice UserDialogs::askSaveChanges(QWidget* parent, const QString& text)
{
    const auto answer = QMessageBox::warning(parent, QObject::tr("Unsaved changes"), text,
                                             QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    return answer == QMessageBox::Save ? SaveChoice::Save : answer == QMessageBox::Discard ? SaveChoice::Discard : SaveChoice::Cancel;
}

QString UserDialogs::openFileName(QWidget* parent, const QString& title, const QString& directory, const QString& filter)
{
    return QFileDialog::getOpenFileName(parent, title, directory, filter);
}

QString UserDialogs::saveFileName(QWidget* parent, const QString& title, const QString& suggestion, const QString& filter)
{
    return QFileDialog::getSaveFileName(parent, title, suggestion, filter);
}

QString UserDialogs::existingFolder(QWidget* parent, const QString& title, const QString& directory)
{
    return QFileDialog::getExistingDirectory(parent, title, directory);
}

std::optional<LibraryExportOptions> UserDialogs::chooseLibraryExport(QWidget* parent, const QString& folder,
                                                                     const std::vector<BehaviourChoice>& behaviours)
{
    std::vector<LibraryExportDialog::Behaviour> offered;
    for (const BehaviourChoice& b : behaviours)
        offered.push_back({b.label, b.name, b.segments});
    LibraryExportDialog dialog(folder, offered, parent);
    if (dialog.exec() != QDialog::Accepted)
        return std::nullopt;
    return dialog.options();
}

UserDialogs::RecoveryChoice UserDialogs::chooseRecovery(QWidget* parent, const QList<RecoverableSession>& sessions)
{
    RecoveryDialog dialog(sessions, parent);
    dialog.exec();
    return {dialog.restoreIds(), dialog.discardIds()};
}

} // namespace motioncuts
