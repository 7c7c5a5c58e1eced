// SPDX-License-Identifier: MIT
#pragma once

#include <QList>
#include <QWidget>

#include <vector>

class QAction;
class QTableView;
class QToolBar;

namespace motioncuts {

class LabelDelegate;
class SegmentListModel;

/// The segment list pane: the table plus a small toolbar with the editing actions the main
/// window hands it. Selecting a row emits currentSegmentChanged (the window then seeks and
/// highlights it everywhere).
class SegmentListView : public QWidget {
    Q_OBJECT
public:
    /// `model` is not owned.
    explicit SegmentListView(SegmentListModel* model, QWidget* parent = nullptr);

    void addToolActions(const QList<QAction*>& actions);
    /// Selects row `segment` without emitting currentSegmentChanged (-1 clears).
    void setCurrentSegment(int segment);
    int currentSegment() const;
    /// Selected rows, ascending.
    std::vector<int> selectedSegments() const;
    QTableView* table() const { return m_table; }
    /// Names offered while a label is edited (names in use, the ground truth's labels).
    void setLabelChoices(const QStringList& choices);
    QStringList labelChoices() const;

signals:
    void currentSegmentChanged(int segment);
    void selectionChanged();

private:
    QTableView* m_table;
    QToolBar* m_toolBar;
    LabelDelegate* m_labels;
    bool m_updating = false;
};

} // namespace motioncuts
