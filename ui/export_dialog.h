// SPDX-License-Identifier: MIT
#pragma once

#include <QDialog>

class QCheckBox;
class QLineEdit;

namespace motioncuts {

/// Asks where and what to export: motion files (AMC + ASF, BVH) for every or the selected
/// segments, and the cut list as CSV, JSON and Audacity labels.
class ExportDialog : public QDialog {
    Q_OBJECT
public:
    /// `selectedCount` 0 disables "only selected segments".
    ExportDialog(const QString& folder, int segmentCount, int selectedCount, QWidget* parent = nullptr);

    QString folder() const;
    bool selectedOnly() const;
    bool amc() const;
    bool bvh() const;
    bool cutsCsv() const;
    bool cutsJson() const;
    bool audacity() const;

private:
    void updateOk();

    QLineEdit* m_folder;
    QCheckBox* m_selectedOnly;
    QCheckBox* m_amc;
    QCheckBox* m_bvh;
    QCheckBox* m_csv;
    QCheckBox* m_json;
    QCheckBox* m_audacity;
    class QPushButton* m_ok = nullptr;
};

} // namespace motioncuts
