// SPDX-License-Identifier: MIT
#pragma once

#include <QSortFilterProxyModel>

namespace motioncuts {

/// The library table as the user narrows it: clips whose path contains the typed text (any
/// case) and, when a behaviour is chosen, only the clips that have a segment of it.
class LibraryFilterModel : public QSortFilterProxyModel {
    Q_OBJECT
public:
    explicit LibraryFilterModel(QObject* parent = nullptr);
    /// -1: every behaviour.
    void setBehaviour(int label);
    int behaviour() const { return m_label; }

protected:
    bool filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const override;

private:
    int m_label = -1;
};

} // namespace motioncuts
