// SPDX-License-Identifier: MIT
#include "ui/editor_actions.h"

#include <QAction>
#include <QKeySequence>
#include <QMainWindow>
#include <QMenuBar>
#include <QToolBar>
#include <QUndoGroup>

namespace motioncuts {

EditorActions::EditorActions(QMainWindow* window, QUndoGroup* undoStack)
    : QObject(window)
{
    auto make = [window](const QString& text, const QKeySequence& key, const QString& tip) {
        auto* action = new QAction(text, window);
        if (!key.isEmpty())
            action->setShortcut(key);
        action->setStatusTip(tip);
        action->setToolTip(key.isEmpty() ? tip : QStringLiteral("%1 (%2)").arg(tip, key.toString(QKeySequence::NativeText)));
        window->addAction(action); // shortcuts work even while the menu bar is hidden
        return action;
    };
    open = make(tr("&Open Clip…"), QKeySequence::Open, tr("Open an Acclaim AMC motion (its ASF is found beside it) or a BVH file"));
    openProject = make(tr("Open &Project…"), QKeySequence(tr("Ctrl+Shift+O")), tr("Open a saved MotionCuts project"));
    openLibrary = make(tr("Open &Library Folder…"), QKeySequence(tr("Ctrl+L")), tr("Open a folder of clips as a library: every clip segmented in the background"));
    save = make(tr("&Save Project"), QKeySequence::Save, tr("Save clip, parameters and edited cuts as a project"));
    saveAs = make(tr("Save Project &As…"), QKeySequence::SaveAs, tr("Save the project under a new name"));
    groundTruth = make(tr("Load &Ground Truth…"), QKeySequence(tr("Ctrl+G")), tr("Load a human segmentation to score the cuts against"));
    exportSegments = make(tr("&Export Segments…"), QKeySequence(tr("Ctrl+E")), tr("Write segments as AMC/BVH and the cut list as CSV/JSON/Audacity labels"));
    quit = make(tr("&Quit"), QKeySequence::Quit, tr("Quit MotionCuts"));

    undo = undoStack->createUndoAction(window, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    redo = undoStack->createRedoAction(window, tr("&Redo"));
    // The platform's Redo keys, plus Ctrl+Shift+Z and Ctrl+Y where it lacks them: each key
    // once (Linux's Redo already is Ctrl+Shift+Z; listing it twice makes the shortcut
    // ambiguous, and Qt then triggers nothing).
    QList<QKeySequence> redoKeys = QKeySequence::keyBindings(QKeySequence::Redo);
    for (const QKeySequence& key : {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)})
        if (!redoKeys.contains(key))
            redoKeys << key;
    redo->setShortcuts(redoKeys);
    window->addAction(undo);
    window->addAction(redo);
    addCut = make(tr("&Add Cut at Playhead"), QKeySequence(tr("C")), tr("Split the segment under the playhead"));
    deleteCut = make(tr("&Delete Cut"), QKeySequence::Delete, tr("Remove the cut that starts the current segment"));
    merge = make(tr("&Merge Segments"), QKeySequence(tr("M")), tr("Merge the selected segments (or the current one with the next)"));
    rename = make(tr("Re&name Segment"), QKeySequence(tr("F2")), tr("Edit the current segment's behaviour name"));
    nudgeBack = make(tr("Nudge Cut &Earlier"), QKeySequence(tr(",")), tr("Move the cut that starts the current segment one frame earlier"));
    nudgeForward = make(tr("Nudge Cut &Later"), QKeySequence(tr(".")), tr("Move the cut that starts the current segment one frame later"));
    nudgeBackSecond = make(tr("Nudge Cut Earlier by a Second"), QKeySequence(Qt::SHIFT | Qt::Key_Comma), tr("Move the cut that starts the current segment one second earlier"));
    nudgeForwardSecond = make(tr("Nudge Cut Later by a Second"), QKeySequence(Qt::SHIFT | Qt::Key_Period), tr("Move the cut that starts the current segment one second later"));
    snapToDips = make(tr("S&nap Cuts to Dips"), QKeySequence(tr("S")), tr("A dragged cut lands on the deepest dip of the similarity curve within half a second"));
    snapToDips->setCheckable(true);
    rerun = make(tr("Re-run &Segmentation"), QKeySequence(tr("F5")), tr("Segment again with the current parameters"));

    play = make(tr("&Play"), QKeySequence(tr("Space")), tr("Play or pause"));
    stepBack = make(tr("Step &Back"), QKeySequence(tr("Left")), tr("One frame back"));
    stepForward = make(tr("Step &Forward"), QKeySequence(tr("Right")), tr("One frame forward"));
    previousCut = make(tr("P&revious Cut"), QKeySequence(tr("[")), tr("Jump to the previous cut"));
    nextCut = make(tr("&Next Cut"), QKeySequence(tr("]")), tr("Jump to the next cut"));
    loop = make(tr("&Loop Segment"), QKeySequence(tr("L")), tr("Loop playback inside the current segment"));
    loop->setCheckable(true);
    faster = make(tr("Fas&ter"), QKeySequence(tr("Ctrl+Up")), tr("Double the playback speed (up to 4x)"));
    slower = make(tr("Slo&wer"), QKeySequence(tr("Ctrl+Down")), tr("Halve the playback speed (down to 0.25x)"));

    logScale = make(tr("&Logarithmic Heatmap"), {}, tr("Show the MSG weights on a log scale"));
    logScale->setCheckable(true);
    followRoot = make(tr("&Follow Root"), QKeySequence(tr("F")), tr("Keep the camera on the skeleton's root"));
    followRoot->setCheckable(true);
    followRoot->setChecked(true);
    resetLayout = make(tr("&Reset Layout"), {}, tr("Put every pane back where it starts"));
    shortcuts = make(tr("&Keyboard Shortcuts"), {}, tr("List every keyboard shortcut"));
    about = make(tr("&About MotionCuts"), {}, tr("Version and method"));

    open->setIconText(tr("Open"));
    groundTruth->setIconText(tr("Ground Truth"));
    save->setIconText(tr("Save"));
    exportSegments->setIconText(tr("Export"));
    addCut->setIconText(tr("Add Cut"));
    merge->setIconText(tr("Merge"));
    deleteCut->setIconText(tr("Delete Cut"));
    rerun->setIconText(tr("Re-run"));
    loop->setIconText(tr("Loop"));
}

void EditorActions::buildMenus(QMainWindow* window)
{
    QMenu* file = window->menuBar()->addMenu(tr("&File"));
    file->addAction(open);
    recentMenu = file->addMenu(tr("Open &Recent"));
    file->addAction(openProject);
    file->addAction(openLibrary);
    file->addSeparator();
    file->addActions({save, saveAs});
    file->addSeparator();
    file->addActions({groundTruth, exportSegments});
    file->addSeparator();
    file->addAction(quit);

    QMenu* edit = window->menuBar()->addMenu(tr("&Edit"));
    edit->addActions({undo, redo});
    edit->addSeparator();
    edit->addActions({addCut, deleteCut, merge, rename});
    edit->addSeparator();
    edit->addActions({nudgeBack, nudgeForward, nudgeBackSecond, nudgeForwardSecond, snapToDips});
    edit->addSeparator();
    edit->addAction(rerun);

    QMenu* playback = window->menuBar()->addMenu(tr("&Playback"));
    playback->addActions({play, stepBack, stepForward, previousCut, nextCut});
    playback->addSeparator();
    playback->addActions({loop, faster, slower});

    viewMenu = window->menuBar()->addMenu(tr("&View"));
    viewMenu->addActions({logScale, followRoot});
    viewMenu->addSeparator();
    viewMenu->addAction(resetLayout);
    viewMenu->addSeparator();

    QMenu* help = window->menuBar()->addMenu(tr("&Help"));
    help->addActions({shortcuts, about});

    QToolBar* tools = window->addToolBar(tr("Main"));
    tools->setObjectName(QStringLiteral("MainToolBar"));
    tools->setMovable(false);
    tools->setToolButtonStyle(Qt::ToolButtonTextOnly);
    tools->addActions({open, groundTruth, save, exportSegments});
    tools->addSeparator();
    tools->addActions({undo, redo});
    tools->addSeparator();
    tools->addActions({addCut, merge, deleteCut});
    tools->addSeparator();
    tools->addAction(rerun);
}

QString EditorActions::shortcutTable(const QList<QAction*>& actions)
{
    QStringList rows;
    for (QAction* action : actions)
        if (!action->shortcut().isEmpty())
            rows << QStringLiteral("<tr><td><b>%1</b></td><td>%2</td></tr>")
                        .arg(action->shortcut().toString(QKeySequence::NativeText).toHtmlEscaped(), action->statusTip().toHtmlEscaped());
    return QStringLiteral("<table cellspacing=4>%1</table>").arg(rows.join(QString()));
}

QList<QAction*> EditorActions::clipActions() const
{
    return {save, saveAs, exportSegments, addCut, play, stepBack, stepForward, previousCut, nextCut, loop, rerun, rename};
}

} // namespace motioncuts
