// SPDX-License-Identifier: MIT
#pragma once

#include "core/library/library_exporter.h"
#include "ui/session/recoverable_session.h"

#include <QList>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

class QWidget;

namespace motioncuts {

/// Every question and message box the main window puts to the user goes through this
/// interface, so GUI tests can answer them without modal dialogs blocking the test.
class UserDialogs {
public:
    enum class SaveChoice { Save, Discard, Cancel };
    /// Which unsaved sessions of a crashed editor to restore and which to delete; the rest
    /// are offered again next time.
    struct RecoveryChoice {
        QStringList restore;
        QStringList discard;
    };

    virtual ~UserDialogs() = default;
    virtual void showError(QWidget* parent, const QString& title, const QString& text, const QString& details = {});
    virtual void showInformation(QWidget* parent, const QString& title, const QString& text);
    /// Yes/No question; true for yes.
    virtual bool confirm(QWidget* parent, const QString& title, const QString& text);
    virtual SaveChoice askSaveChanges(QWidget* parent, const QString& text);
    /// Empty when the user cancels.
    virtual QString openFileName(QWidget* parent, const QString& title, const QString& directory, const QString& filter);
    virtual QString saveFileName(QWidget* parent, const QString& title, const QString& suggestion, const QString& filter);
    /// A folder to open or write into; empty when the user cancels.
    virtual QString existingFolder(QWidget* parent, const QString& title, const QString& directory);
    /// One behaviour offered by chooseLibraryExport().
    struct BehaviourChoice {
        int label;
        QString name;
        int segments;
    };
    /// How to export a library (LibraryExportDialog); nothing when the user cancels.
    virtual std::optional<LibraryExportOptions> chooseLibraryExport(QWidget* parent, const QString& folder,
                                                                   const std::vector<BehaviourChoice>& behaviours);
    /// At start-up: the sessions a crashed editor left (RecoveryDialog).
    virtual RecoveryChoice chooseRecovery(QWidget* parent, const QList<RecoverableSession>& sessions);
};

} // namespace motioncuts
