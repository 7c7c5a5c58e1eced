// SPDX-License-Identifier: MIT
#pragma once

#include "ui/dialogs/user_dialogs.h"

#include <QStringList>

namespace motioncuts::test {

/// Answers every question without blocking and remembers what was asked.
class RecordingDialogs : public UserDialogs {
public:
    QStringList errors;
    QStringList questions;
    bool answer = true;
    QString nextFile;
    SaveChoice saveChoice = SaveChoice::Discard;
    bool restoreRecovery = true;              ///< restore every offered session (else decide later)
    QList<RecoverableSession> recoveryOffers; ///< what chooseRecovery() was shown

    void showError(QWidget*, const QString& title, const QString& text, const QString& details) override
    {
        errors << title + QLatin1Char('\n') + text + QLatin1Char('\n') + details;
    }
    void showInformation(QWidget*, const QString&, const QString&) override {}
    bool confirm(QWidget*, const QString& title, const QString&) override
    {
        questions << title;
        return answer;
    }
    SaveChoice askSaveChanges(QWidget*, const QString& text) override
    {
        questions << text;
        return saveChoice;
    }
    QString openFileName(QWidget*, const QString&, const QString&, const QString&) override { return nextFile; }
    QString saveFileName(QWidget*, const QString&, const QString&, const QString&) override { return nextFile; }
    QString existingFolder(QWidget*, const QString&, const QString&) override { return nextFile; }
    /// What chooseLibraryExport() answers (nothing: cancel), and what it was offered.
    std::optional<LibraryExportOptions> libraryExport;
    std::vector<BehaviourChoice> libraryExportOffers;
    std::optional<LibraryExportOptions> chooseLibraryExport(QWidget*, const QString&, const std::vector<BehaviourChoice>& behaviours) override
    {
        libraryExportOffers = behaviours;
        return libraryExport;
    }
    RecoveryChoice chooseRecovery(QWidget*, const QList<RecoverableSession>& sessions) override
    {
        recoveryOffers = sessions;
        RecoveryChoice choice;
        if (restoreRecovery)
            for (const RecoverableSession& session : sessions)
                choice.restore << session.id;
        return choice;
    }
};

} // namespace motioncuts::test
