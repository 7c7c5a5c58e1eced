// SPDX-License-Identifier: MIT
#pragma once

#include "core/library/library_exporter.h"

#include <QDialog>

#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QSpinBox;

namespace motioncuts {

/// Asks how to export a library: the folder (created on Export), the format, the file-name
/// template ({clip}_{index}_{label}), which behaviours (all by default), root re-centring,
/// handle frames and an optional new frame rate. A manifest (CSV and JSON) always comes
/// with the files. A template with an unknown placeholder greys out Export and says why.
class LibraryExportDialog : public QDialog {
    Q_OBJECT
public:
    struct Behaviour {
        int label;
        QString name;
        int segments;
    };
    LibraryExportDialog(const QString& folder, const std::vector<Behaviour>& behaviours, QWidget* parent = nullptr);

    /// The choices as exporter options (outFolder included).
    LibraryExportOptions options() const;

    QLineEdit* folderEdit() const { return m_folder; }
    QLineEdit* templateEdit() const { return m_template; }
    QListWidget* behaviourList() const { return m_behaviours; }
    QPushButton* exportButton() const { return m_ok; }

private:
    void validate();

    QLineEdit* m_folder = nullptr;
    QComboBox* m_format = nullptr;
    QLineEdit* m_template = nullptr;
    QLabel* m_templateNote = nullptr;
    QListWidget* m_behaviours = nullptr;
    QCheckBox* m_recentre = nullptr;
    QSpinBox* m_handles = nullptr;
    QCheckBox* m_resample = nullptr;
    QDoubleSpinBox* m_fps = nullptr;
    QPushButton* m_ok = nullptr;
};

} // namespace motioncuts
