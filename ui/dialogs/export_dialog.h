// SPDX-License-Identifier: MIT
#pragma once

#include <QDialog>

#include <vector>

class QCheckBox;
class QLabel;
class QLineEdit;

namespace motioncuts {

class EditorSession;

/// Asks where and what to export: motion files (AMC + ASF, BVH) for every or the selected
/// segments, and the cut list as CSV, JSON and Audacity labels. By default every segment in
/// every format. A folder that does not exist yet is created when Export is pressed.
class ExportDialog : public QDialog {
    Q_OBJECT
public:
    /// Asks how to export the session's clip (`selected`: the segments the list has
    /// selected), then starts the export with a progress dialog. False when nothing started.
    static bool exportSegments(EditorSession* session, const std::vector<int>& selected, QWidget* parent);

    /// `selectedCount` 0 disables "only selected segments".
    ExportDialog(const QString& folder, int segmentCount, int selectedCount, QWidget* parent = nullptr);

    /// Unchecks and disables AMC + ASF (a BVH clip's skeleton has no ASF form), saying why.
    void setAmcUnavailable(const QString& reason);

    QString folder() const;
    bool selectedOnly() const;
    bool amc() const;
    bool bvh() const;
    bool cutsCsv() const;
    bool cutsJson() const;
    bool audacity() const;

private:
    void updateOk();
    void exportPressed();

    QLineEdit* m_folder;
    QLabel* m_folderNote;
    QCheckBox* m_selectedOnly;
    QCheckBox* m_amc;
    QCheckBox* m_bvh;
    QCheckBox* m_csv;
    QCheckBox* m_json;
    QCheckBox* m_audacity;
    class QPushButton* m_ok = nullptr;
};

} // namespace motioncuts
