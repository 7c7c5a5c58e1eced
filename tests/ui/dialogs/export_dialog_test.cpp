// SPDX-License-Identifier: MIT
// The export dialog as a new user meets it (Ctrl+E, real clicks and typing): every segment in
// every format, a new "<clip>_segments" folder in the documents that Export creates, and
// afterwards the folder used last.
#include "tests/ui/editor_window_fixture.h"
#include "ui/session/cut_document.h"
#include "ui/dialogs/export_dialog.h"

#include <QApplication>
#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>

#include <functional>

using namespace motioncuts;
using motioncuts::test::EditorWindowFixture;

namespace {

class ExportDialogTest : public EditorWindowFixture {
protected:
    void SetUp() override
    {
        // A private home, so the documents folder the dialog proposes is a temporary one.
        ASSERT_TRUE(home.isValid());
        oldHome = qgetenv("HOME");
        oldConfig = qgetenv("XDG_CONFIG_HOME");
        qputenv("HOME", home.path().toUtf8());
        qputenv("XDG_CONFIG_HOME", home.filePath(QStringLiteral(".config")).toUtf8());
        QSettings().remove(QStringLiteral("export"));
        EditorWindowFixture::SetUp();
    }
    void TearDown() override
    {
        QSettings().remove(QStringLiteral("export"));
        qputenv("HOME", oldHome);
        if (oldConfig.isEmpty())
            qunsetenv("XDG_CONFIG_HOME");
        else
            qputenv("XDG_CONFIG_HOME", oldConfig);
    }

    /// Presses Ctrl+E and runs `use` on the dialog once it shows; rejects it if `use` left it open.
    void withExportDialog(const std::function<void(QDialog*)>& use)
    {
        window->activateWindow(); // Ctrl+E reaches the active window only
        ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
        bool seen = false;
        QTimer poll;
        poll.setInterval(50);
        QObject::connect(&poll, &QTimer::timeout, [&] {
            auto* dialog = qobject_cast<ExportDialog*>(QApplication::activeModalWidget());
            if (!dialog || seen)
                return;
            seen = true;
            use(dialog);
            if (dialog->isVisible())
                dialog->reject(); // whatever the test found, never hang on a modal dialog
        });
        poll.start();
        QTest::keyClick(window.get(), Qt::Key_E, Qt::ControlModifier);
        EXPECT_TRUE(seen) << "Ctrl+E showed no export dialog";
    }

    static QLineEdit* folderEdit(QDialog* dialog) { return dialog->findChild<QLineEdit*>(); }
    static QPushButton* exportButton(QDialog* dialog)
    {
        return dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
    }
    static void typeFolder(QDialog* dialog, const QString& path)
    {
        QLineEdit* edit = folderEdit(dialog);
        QTest::mouseClick(edit, Qt::LeftButton);
        QTest::keyClick(edit, Qt::Key_A, Qt::ControlModifier);
        QTest::keyClicks(edit, path);
    }

    QTemporaryDir home;
    QByteArray oldHome, oldConfig;
};

} // namespace

TEST_F(ExportDialogTest, ExportsEverySegmentInEveryFormatIntoANewDocumentsFolder)
{
    openDemo();
    const QString documents = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    ASSERT_TRUE(documents.startsWith(home.path())) << documents.toStdString();
    const QString expected = QDir(documents).absoluteFilePath(QStringLiteral("demo_segments"));
    ASSERT_FALSE(QFileInfo::exists(expected));

    QSignalSpy finished(window->session(), &EditorSession::exportFinished);
    withExportDialog([&](QDialog* dialog) {
        EXPECT_EQ(QDir::cleanPath(folderEdit(dialog)->text()).toStdString(), expected.toStdString());
        for (QCheckBox* box : dialog->findChildren<QCheckBox*>()) {
            SCOPED_TRACE(box->text().toStdString());
            if (box->text().startsWith(QStringLiteral("Only"))) {
                EXPECT_FALSE(box->isChecked()); // all segments
            } else {
                EXPECT_TRUE(box->isChecked() && box->isEnabled()); // every format
            }
        }
        // The folder label names its field (no literal '&' on screen).
        bool labelled = false;
        for (QLabel* label : dialog->findChildren<QLabel*>())
            if (label->text() == QStringLiteral("&Folder:"))
                labelled = label->buddy() == folderEdit(dialog);
        EXPECT_TRUE(labelled);
        // A missing folder is no reason to refuse: Export says it will create it.
        bool hinted = false;
        for (QLabel* label : dialog->findChildren<QLabel*>())
            hinted = hinted || (label->isVisible() && label->text().contains(QStringLiteral("creates")));
        EXPECT_TRUE(hinted);
        QPushButton* ok = exportButton(dialog);
        ASSERT_TRUE(ok->isEnabled());
        QTest::mouseClick(ok, Qt::LeftButton);
        EXPECT_FALSE(dialog->isVisible());
    });
    ASSERT_TRUE(finished.wait(120000));
    const auto report = finished.at(0).at(0).value<ExportReport>();
    EXPECT_TRUE(report.errors.isEmpty()) << report.errors.join(QLatin1Char('\n')).toStdString();
    const QDir written(expected);
    EXPECT_TRUE(written.exists(QStringLiteral("demo_cuts.csv")));
    EXPECT_TRUE(written.exists(QStringLiteral("demo_cuts.json")));
    EXPECT_EQ(written.entryList({QStringLiteral("*.bvh")}).size(), window->session()->cuts()->segmentCount());
    EXPECT_EQ(written.entryList({QStringLiteral("*.amc")}).size(), window->session()->cuts()->segmentCount());

    // Next time: the folder used last; a new, nested folder typed there is created as well.
    const QString nested = home.filePath(QStringLiteral("exports/demo/take 2"));
    finished.clear();
    withExportDialog([&](QDialog* dialog) {
        EXPECT_EQ(QDir::cleanPath(folderEdit(dialog)->text()).toStdString(), expected.toStdString());
        typeFolder(dialog, nested);
        QTest::mouseClick(exportButton(dialog), Qt::LeftButton);
    });
    ASSERT_TRUE(finished.wait(120000));
    EXPECT_TRUE(QDir(nested).exists(QStringLiteral("demo_cuts.csv")));
    withExportDialog([&](QDialog* dialog) {
        EXPECT_EQ(QDir::cleanPath(folderEdit(dialog)->text()).toStdString(), QDir::cleanPath(nested).toStdString());
        QTest::keyClick(dialog, Qt::Key_Escape);
    });
}
