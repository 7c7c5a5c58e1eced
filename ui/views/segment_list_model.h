// SPDX-License-Identifier: MIT
#pragma once

#include <QAbstractTableModel>

#include <functional>

namespace motioncuts {

class CutDocument;

/// Table of the document's segments: start and end (source frames, inclusive), duration
/// (seconds at the capture rate) and the editable label. Edits do not change the document
/// directly: they go to the rename handler, which pushes an undoable command.
class SegmentListModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { IndexColumn, StartColumn, EndColumn, DurationColumn, LabelColumn, ColumnCount };
    /// Extra roles for views and tests.
    enum Role { FirstFrameRole = Qt::UserRole + 1, LastFrameRole, ClusterLabelRole };

    /// `document` is not owned and must outlive the model.
    explicit SegmentListModel(CutDocument* document, QObject* parent = nullptr);

    /// Capture rate in frames per second, for the duration column.
    void setFps(double fps);
    /// Called with (segment, new name) when a label is edited; without one, edits are refused.
    void setRenameHandler(std::function<void(int, const QString&)> handler) { m_rename = std::move(handler); }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

private:
    int documentRows() const;
    void documentChanged();

    CutDocument* m_document;
    double m_fps = 120.0;
    int m_rows = 0;
    bool m_resetting = false; ///< between the document's aboutToChange and changed
    std::function<void(int, const QString&)> m_rename;
};

} // namespace motioncuts
