// SPDX-License-Identifier: MIT
#include "ui/library/library_filter_model.h"

#include "ui/library/library_model.h"

namespace motioncuts {

LibraryFilterModel::LibraryFilterModel(QObject* parent)
    : QSortFilterProxyModel(parent)
{
    setFilterCaseSensitivity(Qt::CaseInsensitive);
    setFilterKeyColumn(LibraryModel::NameColumn);
    setSortRole(Qt::EditRole); // numbers sort as numbers
}

void LibraryFilterModel::setBehaviour(int label)
{
    if (label == m_label)
        return;
    m_label = label;
    invalidateFilter();
}

bool LibraryFilterModel::filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const
{
    if (!QSortFilterProxyModel::filterAcceptsRow(sourceRow, sourceParent))
        return false;
    if (m_label < 0)
        return true;
    const QModelIndex index = sourceModel()->index(sourceRow, 0, sourceParent);
    return sourceModel()->data(index, LibraryModel::LabelsRole).value<QList<int>>().contains(m_label);
}

} // namespace motioncuts
