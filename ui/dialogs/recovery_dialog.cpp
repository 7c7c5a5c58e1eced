// SPDX-License-Identifier: MIT
#include "ui/dialogs/recovery_dialog.h"

#include <QDialogButtonBox>
#include <QDir>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QPushButton>
#include <QVBoxLayout>

namespace motioncuts {

namespace {

constexpr int IdRole = Qt::UserRole;

QString rowText(const RecoverableSession& session, const QDateTime& now)
{
    QStringList lines { session.title };
    if (!session.clipPath.isEmpty())
        lines << RecoveryDialog::tr("Clip: %1").arg(QDir::toNativeSeparators(session.clipPath));
    lines << RecoveryDialog::tr("Last changed %1").arg(RecoveryDialog::describeAge(session.lastChanged, now));
    if (!session.readable())
        lines << RecoveryDialog::tr("Cannot be restored: %1").arg(session.error);
    return lines.join(QLatin1Char('\n'));
}

QString rowToolTip(const RecoverableSession& session)
{
    QStringList lines;
    if (!session.documentPath.isEmpty())
        lines << RecoveryDialog::tr("Project: %1").arg(QDir::toNativeSeparators(session.documentPath));
    else
        lines << RecoveryDialog::tr("Never saved as a project");
    lines << RecoveryDialog::tr("Recovery copy: %1").arg(QDir::toNativeSeparators(session.projectPath));
    if (!session.appVersion.isEmpty())
        lines << RecoveryDialog::tr("Written by MotionCuts %1").arg(session.appVersion);
    return lines.join(QLatin1Char('\n'));
}

} // namespace

RecoveryDialog::RecoveryDialog(const QList<RecoverableSession>& sessions, QWidget* parent, const QDateTime& now)
    : QDialog(parent)
    , m_list(new QListWidget)
{
    setWindowTitle(tr("Recover Unsaved Work"));
    auto* layout = new QVBoxLayout(this);
    auto* intro = new QLabel(tr("MotionCuts did not close properly. These sessions have changes that were not saved.\n"
                                "Checked sessions are restored; unchecked ones are discarded."));
    intro->setWordWrap(true);
    intro->setBuddy(m_list);
    layout->addWidget(intro);

    for (const RecoverableSession& session : sessions) {
        auto* item = new QListWidgetItem(rowText(session, now), m_list);
        item->setData(IdRole, session.id);
        item->setToolTip(rowToolTip(session));
        if (session.readable()) {
            item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
            item->setCheckState(Qt::Checked);
        } else {
            // Shown so the user knows it existed and can discard it; there is nothing to restore.
            item->setFlags(item->flags() & ~Qt::ItemIsUserCheckable);
            item->setData(Qt::CheckStateRole, QVariant());
            item->setForeground(palette().brush(QPalette::Disabled, QPalette::Text));
        }
    }
    m_list->setAlternatingRowColors(true);
    m_list->setCurrentRow(0);
    layout->addWidget(m_list, 1);

    auto* buttons = new QDialogButtonBox;
    m_restore = buttons->addButton(tr("&Restore"), QDialogButtonBox::AcceptRole);
    m_discardAll = buttons->addButton(tr("&Discard All"), QDialogButtonBox::DestructiveRole);
    m_later = buttons->addButton(tr("Decide &Later"), QDialogButtonBox::RejectRole);
    m_restore->setDefault(true);
    layout->addWidget(buttons);

    connect(m_restore, &QPushButton::clicked, this, [this] { finish(/*restoreChecked=*/true); });
    connect(m_discardAll, &QPushButton::clicked, this, [this] { finish(/*restoreChecked=*/false); });
    connect(m_later, &QPushButton::clicked, this, &QDialog::reject);
    connect(m_list, &QListWidget::itemChanged, this, &RecoveryDialog::updateRestoreButton);
    updateRestoreButton();
    m_list->setFocus();
    resize(560, sizeHint().height());
}

void RecoveryDialog::updateRestoreButton()
{
    int checked = 0;
    for (int row = 0; row < m_list->count(); ++row)
        checked += m_list->item(row)->checkState() == Qt::Checked ? 1 : 0;
    m_restore->setText(checked == 0 ? tr("&Restore") : tr("&Restore %n Session(s)", nullptr, checked));
    // With nothing checked, Restore would only discard: that is Discard All's job, asked for by name.
    m_restore->setEnabled(checked > 0);
}

void RecoveryDialog::finish(bool restoreChecked)
{
    m_restoreIds.clear();
    m_discardIds.clear();
    for (int row = 0; row < m_list->count(); ++row) {
        const QListWidgetItem* item = m_list->item(row);
        const QString id = item->data(IdRole).toString();
        if (restoreChecked && item->checkState() == Qt::Checked)
            m_restoreIds << id;
        else
            m_discardIds << id;
    }
    accept();
}

QString RecoveryDialog::describeAge(const QDateTime& then, const QDateTime& now)
{
    if (!then.isValid())
        return tr("at an unknown time");
    const qint64 seconds = then.secsTo(now);
    if (seconds >= 0 && seconds < 60)
        return tr("just now");
    if (seconds >= 0 && seconds < 3600)
        return tr("%n min ago", nullptr, int(seconds / 60));
    const QLocale locale;
    const QDate day = then.toLocalTime().date();
    const QString time = locale.toString(then.toLocalTime().time(), QLocale::ShortFormat);
    const QDate today = now.toLocalTime().date();
    if (day == today)
        return tr("today at %1").arg(time);
    if (day == today.addDays(-1))
        return tr("yesterday at %1").arg(time);
    return tr("on %1").arg(locale.toString(then.toLocalTime(), QLocale::ShortFormat));
}

} // namespace motioncuts
