// SPDX-License-Identifier: MIT
#pragma once

#include "ui/session/recoverable_session.h"

#include <QDateTime>
#include <QDialog>
#include <QList>
#include <QStringList>

class QListWidget;
class QPushButton;

namespace motioncuts {

/// Offers, at start-up after a crash, each unsaved session RecoveryStore::orphans() found:
/// its title, clip and when it last changed, with a check box per row (checked: restore;
/// unchecked: discard). Sessions whose recovery copy cannot be read show the reason and can
/// only be discarded.
///
/// "Restore" (the default button) restores the checked rows and discards the others;
/// "Discard All" discards every row; "Decide Later" (Esc) keeps all of them for the next
/// start and rejects the dialog. Space toggles the current row's check box.
/// The dialog only reports the choice; the caller claims, restores and discards.
class RecoveryDialog : public QDialog {
    Q_OBJECT
public:
    /// `now` is the time the ages are counted from (a parameter for tests).
    explicit RecoveryDialog(const QList<RecoverableSession>& sessions, QWidget* parent = nullptr,
        const QDateTime& now = QDateTime::currentDateTime());

    /// After the dialog closed: the sessions to restore, in the order listed.
    QStringList restoreIds() const { return m_restoreIds; }
    /// After the dialog closed: the sessions to delete. Both lists are empty after Decide Later.
    QStringList discardIds() const { return m_discardIds; }

    /// "just now", "5 min ago", "today at 14:03", "yesterday at 09:12", else the date and time.
    static QString describeAge(const QDateTime& then, const QDateTime& now);

private:
    void updateRestoreButton();
    void finish(bool restoreChecked);

    QListWidget* m_list;
    QPushButton* m_restore;
    QPushButton* m_discardAll;
    QPushButton* m_later;
    QStringList m_restoreIds;
    QStringList m_discardIds;
};

} // namespace motioncuts
