// SPDX-License-Identifier: MIT
#pragma once

#include "ui/library/library_document.h"

#include <QAbstractTableModel>

#include <vector>

namespace motioncuts {

/// The behaviours of a library (LibraryDocument::behaviours()): name, segments, clips and
/// total duration. Editing a name renames the behaviour in every clip (undoable).
class BehaviourModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { NameColumn, SegmentsColumn, ClipsColumn, DurationColumn, ColumnCount };
    static constexpr int LabelRole = Qt::UserRole + 1;

    explicit BehaviourModel(LibraryDocument* library, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    LibraryDocument* m_library;
    std::vector<LibraryDocument::Behaviour> m_behaviours; ///< recounted once per library change, not per cell
};

} // namespace motioncuts
