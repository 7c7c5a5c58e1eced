// SPDX-License-Identifier: MIT
#pragma once

#include <QAbstractTableModel>

#include <map>
#include <vector>

namespace motioncuts {

class LibraryDocument;

/// The clips of a library as a table (name, frames, duration, rate, skeleton, status), a
/// view of LibraryDocument: status says new / segmenting… / N segments / hand-edited /
/// error with the reason (in the tooltip). Sort and filter through a QSortFilterProxyModel.
class LibraryModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { NameColumn, FramesColumn, DurationColumn, RateColumn, SkeletonColumn, StatusColumn, ColumnCount };
    /// Data role holding the clip's index in LibraryState::clips.
    static constexpr int ClipIndexRole = Qt::UserRole + 1;
    /// Data role holding the behaviour labels of the clip's segments (QList<int>).
    static constexpr int LabelsRole = Qt::UserRole + 2;

    explicit LibraryModel(LibraryDocument* library, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    void reset();
    void clipReported(const QString& clip, const QString& outcome);

    LibraryDocument* m_library;
    std::map<QString, QString> m_progress; ///< clip -> outcome while an update runs
};

} // namespace motioncuts
