// SPDX-License-Identifier: MIT
#include "ui/library/library_model.h"

#include "ui/library/library_document.h"

#include <QList>

namespace motioncuts {

LibraryModel::LibraryModel(LibraryDocument* library, QObject* parent)
    : QAbstractTableModel(parent)
    , m_library(library)
{
    connect(m_library, &LibraryDocument::stateChanged, this, &LibraryModel::reset);
    connect(m_library, &LibraryDocument::updateStarted, this, [this] {
        m_progress.clear();
        if (rowCount() > 0)
            emit dataChanged(index(0, StatusColumn), index(rowCount() - 1, StatusColumn));
    });
    connect(m_library, &LibraryDocument::clipReported, this,
            [this](const QString& clip, const QString& outcome) { clipReported(clip, outcome); });
    connect(m_library, &LibraryDocument::updateFinished, this, [this] { m_progress.clear(); });
}

void LibraryModel::reset()
{
    beginResetModel();
    endResetModel();
}

void LibraryModel::clipReported(const QString& clip, const QString& outcome)
{
    m_progress[clip] = outcome;
    const auto& clips = m_library->state().clips;
    for (size_t i = 0; i < clips.size(); ++i)
        if (QString::fromStdString(clips[i].relativePath) == clip)
            emit dataChanged(index(int(i), StatusColumn), index(int(i), StatusColumn));
}

int LibraryModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : int(m_library->state().clips.size());
}

int LibraryModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant LibraryModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const LibraryClipState& clip = m_library->state().clips[size_t(index.row())];
    if (role == ClipIndexRole)
        return index.row();
    if (role == LabelsRole) {
        QList<int> labels(clip.labels.begin(), clip.labels.end());
        return QVariant::fromValue(labels);
    }
    const bool known = clip.frames > 0;
    const double seconds = known && clip.fps > 0 ? clip.frames / clip.fps : 0.0;
    auto statusText = [&]() -> QString {
        const QString relative = QString::fromStdString(clip.relativePath);
        if (m_library->isUpdating()) {
            const auto reported = m_progress.find(relative);
            if (reported == m_progress.end())
                return clip.status == LibraryClipStatus::HandEdited ? tr("hand-edited") : tr("segmenting…");
        }
        switch (clip.status) {
        case LibraryClipStatus::New: return tr("new");
        case LibraryClipStatus::Segmented: return tr("%n segment(s)", nullptr, clip.segmentCount());
        case LibraryClipStatus::HandEdited: return tr("hand-edited, %n segment(s)", nullptr, clip.segmentCount());
        case LibraryClipStatus::Error: return tr("error");
        }
        return {};
    };
    if (role == Qt::DisplayRole || role == Qt::EditRole) {
        const bool sortKey = role == Qt::EditRole; // numbers sort as numbers
        switch (index.column()) {
        case NameColumn: return QString::fromStdString(clip.relativePath);
        case FramesColumn: return known ? QVariant(clip.frames) : QVariant();
        case DurationColumn: return known ? (sortKey ? QVariant(seconds) : QVariant(QStringLiteral("%1 s").arg(seconds, 0, 'f', 1))) : QVariant();
        case RateColumn: return known ? (sortKey ? QVariant(clip.fps) : QVariant(QStringLiteral("%1 fps").arg(clip.fps, 0, 'f', 0))) : QVariant();
        case SkeletonColumn: return QString::fromStdString(clip.skeletonName);
        case StatusColumn: return statusText();
        default: return {};
        }
    }
    if (role == Qt::ToolTipRole) {
        if (clip.status == LibraryClipStatus::Error)
            return QString::fromStdString(clip.error);
        return m_library->absolutePath(index.row());
    }
    if (role == Qt::TextAlignmentRole && (index.column() == FramesColumn || index.column() == DurationColumn || index.column() == RateColumn))
        return int(Qt::AlignRight | Qt::AlignVCenter);
    return {};
}

QVariant LibraryModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case NameColumn: return tr("Clip");
    case FramesColumn: return tr("Frames");
    case DurationColumn: return tr("Duration");
    case RateColumn: return tr("Rate");
    case SkeletonColumn: return tr("Skeleton");
    case StatusColumn: return tr("Status");
    default: return {};
    }
}

} // namespace motioncuts
