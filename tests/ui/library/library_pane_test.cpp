// SPDX-License-Identifier: MIT
// The library as a person uses it, on the real CMU subject-86 trials: open the folder as a
// library, let it segment in the background, rename a behaviour found in both clips by
// typing into the Behaviours list (undoable with Ctrl+Z there), open a clip by
// double-clicking it, and export the whole library with a manifest whose files the core
// readers accept.
#include "core/io/clip_loader.h"
#include "core/io/csv_reader.h"
#include "core/library/library_file.h"
#include "tests/ui/editor_window_fixture.h"
#include "ui/editor_actions.h"
#include "ui/library/library_document.h"
#include "ui/library/library_pane.h"
#include "ui/session/cut_document.h"

#include <QDockWidget>
#include <QFile>
#include <QHeaderView>
#include <QLineEdit>
#include <QPushButton>
#include <QTableView>
#include <QUndoStack>

#include <gtest/gtest.h>

using namespace motioncuts;

namespace {

QPoint cellCentre(QTableView* table, const QModelIndex& index)
{
    return table->visualRect(index).center();
}

class LibraryPaneTest : public test::EditorWindowFixture {
protected:
    void SetUp() override
    {
        EditorWindowFixture::SetUp();
        folder = QString::fromStdString(test::sharedFile("cmu/86").string());
        // The shared data is never written: the library file goes to the data folder.
        dialogs.answer = false;
        QFile::remove(LibraryDocument::libraryFileFor(folder, false));
    }
    void TearDown() override { QFile::remove(LibraryDocument::libraryFileFor(folder, false)); }

    QString folder;
};

} // namespace

TEST_F(LibraryPaneTest, SegmentsAFolderRenamesABehaviourAcrossClipsAndExportsIt)
{
    {
        const std::filesystem::path path = test::sharedFile("cmu/86/86_09.amc");
        MOTIONCUTS_REQUIRE_SHARED(path);
    }
    LibraryDocument* library = window->library();
    LibraryPane* pane = window->libraryPane();
    // The ground truth of 86_01 and 86_09 names seven behaviours (walk, jump, punch, leg_kick,
    // look_around, clap, stand_and_clap); told so, the grouping joins the walks of both. Left
    // to choose, it keeps each trial's walks apart (README: the method's open problems).
    library->setBehaviourCount(7);
    QSignalSpy finished(library, &LibraryDocument::updateFinished);
    window->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
    ASSERT_TRUE(window->openLibrary(folder));
    EXPECT_TRUE(window->libraryDock()->isVisible());
    EXPECT_FALSE(QFile::exists(folder + QStringLiteral("/library.mclib")));
    ASSERT_TRUE(finished.wait(300000));
    ASSERT_EQ(library->state().clips.size(), 2u);
    for (const LibraryClipState& clip : library->state().clips)
        ASSERT_EQ(clip.status, LibraryClipStatus::Segmented) << clip.relativePath << ": " << clip.error;
    QTableView* clips = pane->clipTable();
    EXPECT_EQ(clips->model()->rowCount(), 2);
    EXPECT_TRUE(clips->model()->index(0, 5).data().toString().contains(QStringLiteral("segment")));

    // A behaviour both trials share (both walk, for one).
    int shared = -1;
    for (const LibraryDocument::Behaviour& b : library->behaviours())
        if (b.clips == 2) {
            shared = b.label;
            break;
        }
    ASSERT_GE(shared, 0) << "no behaviour was found in both 86_01 and 86_09";
    QTableView* behaviours = pane->behaviourTable();
    int row = -1;
    for (int r = 0; r < behaviours->model()->rowCount(); ++r)
        if (behaviours->model()->index(r, 0).data(Qt::UserRole + 1).toInt() == shared)
            row = r;
    ASSERT_GE(row, 0);
    const QModelIndex name = behaviours->model()->index(row, 0);
    QTest::mouseClick(behaviours->viewport(), Qt::LeftButton, Qt::NoModifier, cellCentre(behaviours, name));
    EXPECT_EQ(pane->selectedBehaviour(), shared);
    EXPECT_EQ(clips->model()->rowCount(), 2); // both clips have it
    QTest::mouseDClick(behaviours->viewport(), Qt::LeftButton, Qt::NoModifier, cellCentre(behaviours, name));
    QWidget* editor = QApplication::focusWidget();
    ASSERT_TRUE(qobject_cast<QLineEdit*>(editor)) << "focus: " << (editor ? editor->metaObject()->className() : "none")
                                                  << ", cell " << behaviours->visualRect(name).width() << "x"
                                                  << behaviours->visualRect(name).height() << ", table visible " << behaviours->isVisible();
    QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(editor, QStringLiteral("walk"));
    QTest::keyClick(editor, Qt::Key_Return);
    QTest::qWait(50);
    int renamed = 0;
    for (const LibraryClipState& clip : library->state().clips)
        for (int s = 0; s < clip.segmentCount(); ++s) {
            if (clip.labels[size_t(s)] == shared) {
                EXPECT_EQ(clip.names[size_t(s)], "walk");
                ++renamed;
            }
        }
    EXPECT_GE(renamed, 2);
    EXPECT_EQ(LibraryFile::read(library->libraryFile().toStdString()).behaviours.at(shared), "walk");

    // Ctrl+Z with the focus in the library undoes the rename, not an edit of the clip.
    behaviours->setFocus();
    QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier);
    EXPECT_NE(library->behaviourName(shared), QStringLiteral("walk"));
    QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    EXPECT_EQ(library->behaviourName(shared), QStringLiteral("walk"));

    // Double-click a clip: it opens with the library's cuts and names.
    QTest::mouseClick(behaviours->viewport(), Qt::LeftButton, Qt::ControlModifier, cellCentre(behaviours, name)); // deselect
    const QModelIndex first = clips->model()->index(0, 0);
    QSignalSpy applied(window->session(), &EditorSession::segmentationApplied);
    QTest::mouseClick(clips->viewport(), Qt::LeftButton, Qt::NoModifier, cellCentre(clips, first));
    QTest::mouseDClick(clips->viewport(), Qt::LeftButton, Qt::NoModifier, cellCentre(clips, first));
    ASSERT_TRUE(applied.wait(120000));
    const int opened = library->clipIndexOf(window->session()->clipPath());
    ASSERT_GE(opened, 0);
    EXPECT_EQ(window->session()->cuts()->cuts(), library->state().clips[size_t(opened)].cuts);
    EXPECT_TRUE(window->session()->cuts()->state().names.contains(QStringLiteral("walk")));
    EXPECT_FALSE(window->session()->isModified());

    // Export every segment of both clips, with the manifest; each file reads back.
    QTemporaryDir out;
    LibraryExportOptions options;
    options.outFolder = out.path().toStdString();
    options.handleFrames = 12;
    dialogs.libraryExport = options;
    QSignalSpy exported(library, &LibraryDocument::exportFinished);
    QTest::mouseClick(pane->exportButton(), Qt::LeftButton);
    ASSERT_TRUE(exported.wait(300000));
    EXPECT_TRUE(exported.first().at(1).toString().isEmpty()) << exported.first().at(1).toString().toStdString();
    ASSERT_TRUE(QFile::exists(out.filePath(QStringLiteral("manifest.csv"))));
    ASSERT_TRUE(QFile::exists(out.filePath(QStringLiteral("manifest.json"))));
    int segments = 0;
    for (const LibraryClipState& clip : library->state().clips)
        segments += clip.segmentCount();
    const QStringList files = exported.first().at(0).toStringList();
    int motions = 0;
    for (const QString& file : files) {
        if (!file.endsWith(QStringLiteral(".amc")))
            continue;
        ++motions;
        const Clip clip = loadClip(file.toStdString());
        EXPECT_GT(clip.motion.frameCount(), 12) << file.toStdString();
    }
    EXPECT_EQ(motions, segments);
    EXPECT_TRUE(dialogs.errors.isEmpty()) << dialogs.errors.join('\n').toStdString();
}
