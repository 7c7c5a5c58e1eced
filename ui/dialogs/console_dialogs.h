// SPDX-License-Identifier: MIT
#pragma once

#include "ui/dialogs/user_dialogs.h"

namespace motioncuts {

/// UserDialogs for unattended runs (screenshot and benchmark modes): messages go to stderr,
/// questions get their safe answer (no overwrite, keep hand edits, discard on close), and
/// nothing blocks.
class ConsoleDialogs : public UserDialogs {
public:
    void showError(QWidget* parent, const QString& title, const QString& text, const QString& details = {}) override;
    void showInformation(QWidget* parent, const QString& title, const QString& text) override;
    bool confirm(QWidget* parent, const QString& title, const QString& text) override;
    SaveChoice askSaveChanges(QWidget* parent, const QString& text) override;
    QString openFileName(QWidget* parent, const QString& title, const QString& directory, const QString& filter) override;
    QString saveFileName(QWidget* parent, const QString& title, const QString& suggestion, const QString& filter) override;
    /// Unattended: no folder, no export (say so on stderr).
    QString existingFolder(QWidget* parent, const QString& title, const QString& directory) override;
    std::optional<LibraryExportOptions> chooseLibraryExport(QWidget* parent, const QString& folder,
                                                           const std::vector<BehaviourChoice>& behaviours) override;
    /// Unattended: every session is kept for the next interactive start.
    RecoveryChoice chooseRecovery(QWidget* parent, const QList<RecoverableSession>& sessions) override;
};

} // namespace motioncuts
