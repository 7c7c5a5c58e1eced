// SPDX-License-Identifier: MIT
#include "ui/views/segment_list_model.h"

#include "ui/session/cut_document.h"
#include "ui/views/segment_palette.h"

namespace motioncuts {

SegmentListModel::SegmentListModel(CutDocument* document, QObject* parent)
    : QAbstractTableModel(parent)
    , m_document(document)
    , m_rows(documentRows())
{
    // The row count changes inside one reset that opens before the document changes, so
    // whoever hears CutDocument::changed first (and repaints) never sees stale rows.
    connect(document, &CutDocument::aboutToChange, this, [this](int segments) {
        if (!m_resetting && segments != m_rows) {
            beginResetModel();
            m_resetting = true;
        }
    });
    connect(document, &CutDocument::changed, this, &SegmentListModel::documentChanged);
}

void SegmentListModel::setFps(double fps)
{
    m_fps = fps > 0 ? fps : 120.0;
    if (m_rows > 0)
        emit dataChanged(index(0, DurationColumn), index(m_rows - 1, DurationColumn));
}

int SegmentListModel::documentRows() const
{
    // Without a clip the document's placeholder segment is not a segment of anything.
    return m_document->hasClip() ? m_document->segmentCount() : 0;
}

void SegmentListModel::documentChanged()
{
    const int rows = documentRows();
    if (m_resetting) {
        m_rows = rows;
        m_resetting = false;
        endResetModel();
        return;
    }
    if (rows == m_rows) {
        // Same rows (a moved cut or a rename): keep selection and editors alive.
        if (rows > 0)
            emit dataChanged(index(0, 0), index(rows - 1, ColumnCount - 1));
        return;
    }
    beginResetModel();
    m_rows = rows;
    endResetModel();
}

int SegmentListModel::rowCount(const QModelIndex& parent) const
{
    // Inside the reset the document already holds the new cuts: report those.
    return parent.isValid() ? 0 : m_resetting ? documentRows() : m_rows;
}

int SegmentListModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant SegmentListModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || !checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid))
        return {};
    const int s = index.row();
    // Whoever hears CutDocument::changed before this model may repaint the window (the F1
    // bar does), so a view can ask for rows the document no longer has: nothing to show.
    if (s >= documentRows())
        return {};
    const int first = m_document->segmentFirst(s);
    const int last = m_document->segmentLast(s);
    switch (role) {
    case Qt::DisplayRole:
    case Qt::EditRole:
        switch (index.column()) {
        case IndexColumn: return s + 1;
        case StartColumn: return first;
        case EndColumn: return last;
        case DurationColumn: return role == Qt::EditRole ? QVariant((last - first + 1) / m_fps)
                                                        : QVariant(QString::number((last - first + 1) / m_fps, 'f', 2) + tr(" s"));
        case LabelColumn: return m_document->segmentName(s);
        }
        break;
    case Qt::DecorationRole:
        if (index.column() == IndexColumn)
            return SegmentPalette::colour(m_document->segmentLabel(s));
        break;
    case Qt::TextAlignmentRole:
        if (index.column() != LabelColumn)
            return int(Qt::AlignRight | Qt::AlignVCenter);
        break;
    case Qt::ToolTipRole:
        return tr("Frames %1–%2 (%3 frames)").arg(first).arg(last).arg(last - first + 1);
    case FirstFrameRole: return first;
    case LastFrameRole: return last;
    case ClusterLabelRole: return m_document->segmentLabel(s);
    }
    return {};
}

QVariant SegmentListModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (role != Qt::DisplayRole)
        return QAbstractTableModel::headerData(section, orientation, role);
    if (orientation == Qt::Vertical)
        return section + 1;
    switch (section) {
    case IndexColumn: return tr("#");
    case StartColumn: return tr("Start");
    case EndColumn: return tr("End");
    case DurationColumn: return tr("Duration");
    case LabelColumn: return tr("Label");
    }
    return {};
}

Qt::ItemFlags SegmentListModel::flags(const QModelIndex& index) const
{
    if (!index.isValid() || !checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid))
        return Qt::NoItemFlags;
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemNeverHasChildren;
    if (index.column() == LabelColumn && m_rename)
        f |= Qt::ItemIsEditable;
    return f;
}

bool SegmentListModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    if (role != Qt::EditRole || !index.isValid() || index.column() != LabelColumn || !m_rename
        || !checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid))
        return false;
    const QString name = value.toString().trimmed();
    if (name == m_document->segmentName(index.row()))
        return true;
    m_rename(index.row(), name); // the document's changed() then emits dataChanged
    return true;
}

} // namespace motioncuts
