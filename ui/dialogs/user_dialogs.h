// SPDX-License-Identifier: MIT
#pragma once

#include <QString>

class QWidget;

namespace motioncuts {

/// Every question and message box the main window puts to the user goes through this
/// interface, so GUI tests can answer them without modal dialogs blocking the test.
class UserDialogs {
public:
    enum class SaveChoice { Save, Discard, Cancel };

    virtual ~UserDialogs() = default;
    virtual void showError(QWidget* parent, const QString& title, const QString& text, const QString& details = {});
    virtual void showInformation(QWidget* parent, const QString& title, const QString& text);
    /// Yes/No question; true for yes.
    virtual bool confirm(QWidget* parent, const QString& title, const QString& text);
    virtual SaveChoice askSaveChanges(QWidget* parent, const QString& text);
    /// Empty when the user cancels.
    virtual QString openFileName(QWidget* parent, const QString& title, const QString& directory, const QString& filter);
    virtual QString saveFileName(QWidget* parent, const QString& title, const QString& suggestion, const QString& filter);
};

} // namespace motioncuts
