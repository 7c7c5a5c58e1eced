// SPDX-License-Identifier: MIT
#include "ui/library/behaviour_model.h"

#include "ui/library/library_document.h"
#include "ui/views/segment_palette.h"

namespace motioncuts {

BehaviourModel::BehaviourModel(LibraryDocument* library, QObject* parent)
    : QAbstractTableModel(parent)
    , m_library(library)
{
    connect(m_library, &LibraryDocument::stateChanged, this, [this] {
        beginResetModel();
        m_behaviours = m_library->behaviours();
        endResetModel();
    });
}

int BehaviourModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : int(m_behaviours.size());
}

int BehaviourModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant BehaviourModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= int(m_behaviours.size()))
        return {};
    const LibraryDocument::Behaviour& b = m_behaviours[size_t(index.row())];
    if (role == LabelRole)
        return b.label;
    if (role == Qt::DecorationRole && index.column() == NameColumn)
        return SegmentPalette::colour(b.label);
    if (role == Qt::DisplayRole || role == Qt::EditRole) {
        switch (index.column()) {
        case NameColumn: return b.name;
        case SegmentsColumn: return b.segments;
        case ClipsColumn: return b.clips;
        case DurationColumn: return role == Qt::EditRole ? QVariant(b.seconds) : QVariant(QStringLiteral("%1 s").arg(b.seconds, 0, 'f', 1));
        default: return {};
        }
    }
    if (role == Qt::TextAlignmentRole && index.column() != NameColumn)
        return int(Qt::AlignRight | Qt::AlignVCenter);
    return {};
}

bool BehaviourModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    if (role != Qt::EditRole || index.column() != NameColumn)
        return false;
    return m_library->renameBehaviour(data(index, LabelRole).toInt(), value.toString());
}

Qt::ItemFlags BehaviourModel::flags(const QModelIndex& index) const
{
    Qt::ItemFlags f = QAbstractTableModel::flags(index);
    if (index.column() == NameColumn)
        f |= Qt::ItemIsEditable;
    return f;
}

QVariant BehaviourModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case NameColumn: return tr("Behaviour");
    case SegmentsColumn: return tr("Segments");
    case ClipsColumn: return tr("Clips");
    case DurationColumn: return tr("Total");
    default: return {};
    }
}

} // namespace motioncuts
