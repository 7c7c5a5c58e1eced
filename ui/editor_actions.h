// SPDX-License-Identifier: MIT
#pragma once

#include <QObject>

class QAction;
class QMainWindow;
class QMenu;
class QUndoGroup;

namespace motioncuts {

/// Every command of the editor window as a QAction with its text, shortcut and tip (one
/// place, so the shortcut list, the menus and the tool bar cannot disagree), and the menus
/// and tool bar built from them. The actions belong to the window; each is added to it so
/// that its shortcut works while the menu bar is hidden.
class EditorActions : public QObject {
    Q_OBJECT
public:
    /// Undo and Redo act on the group's active stack (the session's, or the library's).
    EditorActions(QMainWindow* window, QUndoGroup* undo);

    /// Fills the window's menu bar and main tool bar.
    void buildMenus(QMainWindow* window);

    QAction* open = nullptr;
    QAction* openProject = nullptr;
    QAction* openLibrary = nullptr;
    QAction* save = nullptr;
    QAction* saveAs = nullptr;
    QAction* groundTruth = nullptr;
    QAction* exportSegments = nullptr;
    QAction* quit = nullptr;
    QAction* undo = nullptr;
    QAction* redo = nullptr;
    QAction* addCut = nullptr;
    QAction* deleteCut = nullptr;
    QAction* merge = nullptr;
    QAction* rename = nullptr;
    QAction* nudgeBack = nullptr;
    QAction* nudgeForward = nullptr;
    QAction* nudgeBackSecond = nullptr;
    QAction* nudgeForwardSecond = nullptr;
    QAction* snapToDips = nullptr;
    QAction* rerun = nullptr;
    QAction* play = nullptr;
    QAction* stepBack = nullptr;
    QAction* stepForward = nullptr;
    QAction* previousCut = nullptr;
    QAction* nextCut = nullptr;
    QAction* loop = nullptr;
    QAction* faster = nullptr;
    QAction* slower = nullptr;
    QAction* logScale = nullptr;
    QAction* followRoot = nullptr;
    QAction* resetLayout = nullptr;
    QAction* shortcuts = nullptr;
    QAction* about = nullptr;

    QMenu* recentMenu = nullptr; ///< File ▸ Open Recent (after buildMenus)
    QMenu* viewMenu = nullptr;   ///< View: the panes' toggles are appended by the window

    /// Every action of `actions` that has a shortcut, as an HTML table (Help ▸ Keyboard Shortcuts).
    static QString shortcutTable(const QList<QAction*>& actions);

    /// Actions whose command needs an open clip.
    QList<QAction*> clipActions() const;
};

} // namespace motioncuts
