// SPDX-License-Identifier: MIT
// The recovery dialog as a user meets it after a crash: each unsaved session with its title,
// clip and age; Space and clicks on the check boxes choose what to restore, Enter restores,
// Escape decides later, Discard All discards. The last test runs the whole round with real
// orphans in a recovery folder.
#include "tests/ui/session/sample_recovery_project.h"
#include "ui/dialogs/recovery_dialog.h"
#include "ui/session/project_file.h"
#include "ui/session/recovery_store.h"

#include <QApplication>
#include <QDialogButtonBox>
#include <QDir>
#include <QListWidget>
#include <QPushButton>
#include <QStyle>
#include <QStyleOptionViewItem>
#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

using namespace motioncuts;

namespace {

const QDateTime Now(QDate(2024, 3, 14), QTime(15, 30));

RecoverableSession session(
    const QString& id, const QString& title, const QString& clip, const QDateTime& changed, const QString& error = {})
{
    RecoverableSession s;
    s.id = id;
    s.title = title;
    s.clipPath = clip;
    s.lastChanged = changed;
    s.projectPath = QStringLiteral("/recovery/") + id + QStringLiteral(".mcproj");
    s.error = error;
    return s;
}

QList<RecoverableSession> threeSessions()
{
    return { session(QStringLiteral("a"), QStringLiteral("walk.mcproj"), QStringLiteral("/clips/86_01.amc"),
                 Now.addSecs(-5 * 60)),
        session(QStringLiteral("b"), QStringLiteral("Untitled"), QStringLiteral("/clips/86_02.bvh"),
            QDateTime(Now.date().addDays(-1), QTime(9, 12))),
        session(QStringLiteral("c"), QStringLiteral("broken"), QStringLiteral("/clips/86_03.amc"), Now.addSecs(-30),
            QStringLiteral("/recovery/c.mcproj:4:1: unterminated object")) };
}

QPushButton* button(QDialog& dialog, const QString& textStart)
{
    for (QPushButton* b : dialog.findChildren<QPushButton*>())
        if (b->text().remove(QLatin1Char('&')).startsWith(textStart))
            return b;
    return nullptr;
}

/// Where the item delegate draws (and hit-tests) the check box of `row`.
QPoint checkBoxCentre(QListWidget& list, int row)
{
    QStyleOptionViewItem option;
    option.initFrom(list.viewport());
    option.rect = list.visualItemRect(list.item(row));
    option.features = QStyleOptionViewItem::HasCheckIndicator | QStyleOptionViewItem::HasDisplay;
    option.text = list.item(row)->text();
    option.font = list.font();
    return list.style()->subElementRect(QStyle::SE_ItemViewItemCheckIndicator, &option, &list).center();
}

/// Shows the dialog and puts the keyboard in its list, as when it opens at start-up.
void showAndFocus(RecoveryDialog& dialog, QListWidget*& list)
{
    dialog.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&dialog));
    dialog.activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(&dialog));
    list = dialog.findChild<QListWidget*>();
    ASSERT_NE(list, nullptr);
    ASSERT_EQ(QApplication::focusWidget(), list) << "the list has the keyboard when the dialog opens";
}

TEST(RecoveryDialog, ListsEachSessionWithItsTitleClipAndAge)
{
    RecoveryDialog dialog(threeSessions(), nullptr, Now);
    auto* list = dialog.findChild<QListWidget*>();
    ASSERT_NE(list, nullptr);
    ASSERT_EQ(list->count(), 3);
    const QString first = list->item(0)->text();
    EXPECT_TRUE(first.contains(QStringLiteral("walk.mcproj"))) << first.toStdString();
    EXPECT_TRUE(first.contains(QDir::toNativeSeparators(QStringLiteral("/clips/86_01.amc")))) << first.toStdString();
    EXPECT_TRUE(first.contains(QStringLiteral("Last changed 5 min ago"))) << first.toStdString();
    EXPECT_TRUE(list->item(1)->text().contains(QStringLiteral("Last changed yesterday at")))
        << list->item(1)->text().toStdString();
    const QString broken = list->item(2)->text();
    EXPECT_TRUE(broken.contains(QStringLiteral("Cannot be restored: /recovery/c.mcproj:4:1: unterminated object")))
        << broken.toStdString();
    EXPECT_EQ(list->item(0)->checkState(), Qt::Checked) << "restoring is what a user usually wants";
    EXPECT_EQ(list->item(1)->checkState(), Qt::Checked);
    EXPECT_FALSE(list->item(2)->flags() & Qt::ItemIsUserCheckable) << "nothing to restore";
    EXPECT_TRUE(list->item(0)->toolTip().contains(QStringLiteral("/recovery/a.mcproj")));
}

TEST(RecoveryDialog, SpaceUnchecksARowAndEnterRestoresTheCheckedOnesAndDiscardsTheRest)
{
    RecoveryDialog dialog(threeSessions(), nullptr, Now);
    QListWidget* list = nullptr;
    ASSERT_NO_FATAL_FAILURE(showAndFocus(dialog, list));
    QPushButton* restore = button(dialog, QStringLiteral("Restore"));
    ASSERT_NE(restore, nullptr);
    EXPECT_EQ(restore->text().remove(QLatin1Char('&')), QStringLiteral("Restore 2 Session(s)"));

    QTest::keyClick(list, Qt::Key_Space); // row 0 is current: do not restore it
    EXPECT_EQ(list->item(0)->checkState(), Qt::Unchecked);
    EXPECT_EQ(restore->text().remove(QLatin1Char('&')), QStringLiteral("Restore 1 Session(s)"));
    QTest::keyClick(list, Qt::Key_Down);
    EXPECT_EQ(list->currentRow(), 1);
    QTest::keyClick(list, Qt::Key_Return);

    EXPECT_FALSE(dialog.isVisible());
    EXPECT_EQ(dialog.result(), QDialog::Accepted);
    EXPECT_EQ(dialog.restoreIds(), QStringList { QStringLiteral("b") });
    EXPECT_EQ(dialog.discardIds(), QStringList({ QStringLiteral("a"), QStringLiteral("c") }));
}

TEST(RecoveryDialog, EscapeDecidesLaterAndChoosesNothing)
{
    RecoveryDialog dialog(threeSessions(), nullptr, Now);
    QListWidget* list = nullptr;
    ASSERT_NO_FATAL_FAILURE(showAndFocus(dialog, list));
    QTest::keyClick(list, Qt::Key_Space);
    QTest::keyClick(list, Qt::Key_Escape);
    EXPECT_FALSE(dialog.isVisible());
    EXPECT_EQ(dialog.result(), QDialog::Rejected);
    EXPECT_TRUE(dialog.restoreIds().isEmpty());
    EXPECT_TRUE(dialog.discardIds().isEmpty());
}

TEST(RecoveryDialog, AltLDecidesLater)
{
    RecoveryDialog dialog(threeSessions(), nullptr, Now);
    QListWidget* list = nullptr;
    ASSERT_NO_FATAL_FAILURE(showAndFocus(dialog, list));
    QTest::keyClick(list, Qt::Key_L, Qt::AltModifier); // the mnemonic of "Decide &Later"
    // A mnemonic presses its button with animateClick(), which clicks a moment later.
    EXPECT_TRUE(QTest::qWaitFor([&] { return !dialog.isVisible(); }, 2000));
    EXPECT_EQ(dialog.result(), QDialog::Rejected);
    EXPECT_TRUE(dialog.discardIds().isEmpty());
}

TEST(RecoveryDialog, ClickingOffEveryCheckBoxLeavesOnlyDiscardAll)
{
    RecoveryDialog dialog(threeSessions(), nullptr, Now);
    QListWidget* list = nullptr;
    ASSERT_NO_FATAL_FAILURE(showAndFocus(dialog, list));
    QPushButton* restore = button(dialog, QStringLiteral("Restore"));
    ASSERT_NE(restore, nullptr);
    for (int row : { 0, 1 }) {
        QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, checkBoxCentre(*list, row));
        EXPECT_EQ(list->item(row)->checkState(), Qt::Unchecked) << "row " << row;
    }
    EXPECT_FALSE(restore->isEnabled()) << "Restore with nothing checked would only discard";
    QTest::keyClick(list, Qt::Key_Return); // the disabled default does nothing
    EXPECT_TRUE(dialog.isVisible());

    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, checkBoxCentre(*list, 1));
    EXPECT_EQ(list->item(1)->checkState(), Qt::Checked);
    EXPECT_TRUE(restore->isEnabled());

    QPushButton* discardAll = button(dialog, QStringLiteral("Discard All"));
    ASSERT_NE(discardAll, nullptr);
    QTest::mouseClick(discardAll, Qt::LeftButton);
    EXPECT_EQ(dialog.result(), QDialog::Accepted);
    EXPECT_TRUE(dialog.restoreIds().isEmpty()) << "Discard All discards the checked rows too";
    EXPECT_EQ(dialog.discardIds(), QStringList({ QStringLiteral("a"), QStringLiteral("b"), QStringLiteral("c") }));
}

TEST(RecoveryDialog, DescribesAgesAsAUserSaysThem)
{
    EXPECT_EQ(RecoveryDialog::describeAge(Now.addSecs(-20), Now), QStringLiteral("just now"));
    EXPECT_EQ(RecoveryDialog::describeAge(Now.addSecs(-5 * 60 - 10), Now), QStringLiteral("5 min ago"));
    EXPECT_TRUE(RecoveryDialog::describeAge(Now.addSecs(-3 * 3600), Now).startsWith(QStringLiteral("today at ")));
    EXPECT_TRUE(RecoveryDialog::describeAge(Now.addDays(-1), Now).startsWith(QStringLiteral("yesterday at ")));
    EXPECT_TRUE(RecoveryDialog::describeAge(Now.addDays(-9), Now).startsWith(QStringLiteral("on ")));
    EXPECT_EQ(RecoveryDialog::describeAge(QDateTime(), Now), QStringLiteral("at an unknown time"));
}

TEST(RecoveryDialog, TheChoiceAppliedToRealOrphansRestoresOneAndDeletesTheOther)
{
    QTemporaryDir dir;
    QString keptId, droppedId;
    {
        RecoveryStore kept(dir.path());
        kept.save(
            test::sampleRecoveryProject(5), QStringLiteral("kept"), {}, QDateTime::currentDateTime().addSecs(-60));
        keptId = kept.id();
        RecoveryStore dropped(dir.path());
        dropped.save(
            test::sampleRecoveryProject(6), QStringLiteral("dropped"), {}, QDateTime::currentDateTime().addSecs(-600));
        droppedId = dropped.id();
    } // both editors gone without a clean quit
    const QList<RecoverableSession> orphans = RecoveryStore::orphans(dir.path());
    ASSERT_EQ(orphans.size(), 2);

    RecoveryDialog dialog(orphans);
    QListWidget* list = nullptr;
    ASSERT_NO_FATAL_FAILURE(showAndFocus(dialog, list));
    ASSERT_TRUE(list->item(0)->text().startsWith(QStringLiteral("kept\n"))) << "newest first";
    QTest::keyClick(list, Qt::Key_Down);
    QTest::keyClick(list, Qt::Key_Space);
    QTest::keyClick(list, Qt::Key_Enter);
    ASSERT_EQ(dialog.restoreIds(), QStringList { keptId });
    ASSERT_EQ(dialog.discardIds(), QStringList { droppedId });

    // What the editor does with the choice.
    RecoveryStore restored(dir.path());
    ASSERT_TRUE(restored.claim(dialog.restoreIds().front()));
    EXPECT_EQ(ProjectFile::load(restored.projectPath()).params.k, 5);
    EXPECT_TRUE(RecoveryStore::discardOrphan(dir.path(), dialog.discardIds().front()));
    EXPECT_EQ(QDir(dir.path()).entryList({ droppedId + QStringLiteral(".*") }, QDir::Files), QStringList());
    EXPECT_TRUE(RecoveryStore::orphans(dir.path()).isEmpty());
}

} // namespace
