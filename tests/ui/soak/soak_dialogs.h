// SPDX-License-Identifier: MIT
#pragma once

#include "tests/ui/recording_dialogs.h"

#include <QDir>
#include <QString>

#include <functional>

namespace motioncuts::test {

/// RecordingDialogs for the soak: questions are answered by a seeded coin (`coin`, so a seed
/// replays the same answers), and "save as" always names a project inside the soak's
/// temporary folder, whatever nextFile holds (a Save chosen while opening a clip must never
/// write a project over the clip being opened or anything else outside that folder).
class SoakDialogs : public RecordingDialogs {
public:
    /// Draws an answer: returns an integer in [0, n).
    std::function<int(int n)> coin = [](int) { return 0; };
    QString saveFolder;      ///< where "save as" puts projects
    QString saveName = QStringLiteral("soak.mcproj");
    int confirmsAnswered = 0, confirmsYes = 0, saveQuestions = 0, savePickers = 0;

    bool confirm(QWidget* parent, const QString& title, const QString& text) override
    {
        answer = coin(2) == 1;
        ++confirmsAnswered;
        confirmsYes += answer ? 1 : 0;
        return RecordingDialogs::confirm(parent, title, text);
    }
    SaveChoice askSaveChanges(QWidget* parent, const QString& text) override
    {
        // Mostly discard, as a user trying things does; sometimes save, sometimes cancel.
        const int draw = coin(10);
        saveChoice = draw < 2 ? SaveChoice::Save : draw < 8 ? SaveChoice::Discard : SaveChoice::Cancel;
        ++saveQuestions;
        return RecordingDialogs::askSaveChanges(parent, text);
    }
    QString saveFileName(QWidget*, const QString&, const QString&, const QString&) override
    {
        ++savePickers;
        return QDir(saveFolder).filePath(saveName);
    }
};

} // namespace motioncuts::test
