// SPDX-License-Identifier: MIT
#pragma once

#include <QWidget>

class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTableView;

namespace motioncuts {

class BehaviourModel;
class LibraryDocument;
class LibraryFilterModel;
class LibraryModel;

/// The library pane, a view of LibraryDocument: the clips (sortable, filterable table with
/// status), the background update's progress with Cancel, and the behaviours list (rename
/// by editing a name; selecting one narrows the clips to those that have it). Double-click
/// a clip to open it in the editor; Play steps through the chosen behaviour's segments.
class LibraryPane : public QWidget {
    Q_OBJECT
public:
    explicit LibraryPane(LibraryDocument* library, QWidget* parent = nullptr);

    QTableView* clipTable() const { return m_clips; }
    QTableView* behaviourTable() const { return m_behaviours; }
    QLineEdit* filterEdit() const { return m_filter; }
    QPushButton* cancelButton() const { return m_cancel; }
    QPushButton* playButton() const { return m_play; }
    QPushButton* exportButton() const { return m_export; }
    /// The behaviour selected in the list, or -1.
    int selectedBehaviour() const;

signals:
    /// The user asked to open clip `clip` (index in the library state) in the editor.
    void clipActivated(int clip);
    /// Play the next segment of behaviour `label`.
    void playRequested(int label);
    void exportRequested();

private:
    void onBehaviourSelected();

    LibraryDocument* m_library;
    LibraryModel* m_model = nullptr;
    LibraryFilterModel* m_filterModel = nullptr;
    BehaviourModel* m_behaviourModel = nullptr;
    QLabel* m_folder = nullptr;
    QLineEdit* m_filter = nullptr;
    QTableView* m_clips = nullptr;
    QProgressBar* m_progress = nullptr;
    QPushButton* m_cancel = nullptr;
    QLabel* m_status = nullptr;
    QTableView* m_behaviours = nullptr;
    QPushButton* m_play = nullptr;
    QPushButton* m_export = nullptr;
};

} // namespace motioncuts
