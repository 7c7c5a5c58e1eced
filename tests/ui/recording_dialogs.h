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
};

} // namespace motioncuts::test
