// SPDX-License-Identifier: MIT
#include "ui/views/segment_list_view.h"

#include "ui/views/label_delegate.h"
#include "ui/views/segment_list_model.h"

#include <QHeaderView>
#include <QItemSelectionModel>
#include <QTableView>
#include <QToolBar>
#include <QVBoxLayout>

#include <algorithm>

namespace motioncuts {

SegmentListView::SegmentListView(SegmentListModel* model, QWidget* parent)
    : QWidget(parent)
    , m_table(new QTableView)
    , m_toolBar(new QToolBar)
    , m_labels(new LabelDelegate(this))
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    m_toolBar->setIconSize(QSize(16, 16));
    m_toolBar->setToolButtonStyle(Qt::ToolButtonTextOnly);
    layout->addWidget(m_toolBar);
    layout->addWidget(m_table);

    m_table->setModel(model);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_table->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    m_table->setAlternatingRowColors(true);
    m_table->verticalHeader()->hide();
    m_table->verticalHeader()->setDefaultSectionSize(m_table->fontMetrics().height() + 6);
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setSectionResizeMode(SegmentListModel::LabelColumn, QHeaderView::Stretch);
    m_table->setAccessibleName(tr("Segments"));
    m_table->setItemDelegateForColumn(SegmentListModel::LabelColumn, m_labels);

    connect(m_table->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this](const QModelIndex& current) {
        if (!m_updating)
            emit currentSegmentChanged(current.isValid() ? current.row() : -1);
    });
    connect(m_table->selectionModel(), &QItemSelectionModel::selectionChanged, this, [this] { emit selectionChanged(); });
    // A model reset drops the selection model's state; re-seat nothing, just notify.
    connect(model, &QAbstractItemModel::modelReset, this, [this] { emit selectionChanged(); });
}

void SegmentListView::addToolActions(const QList<QAction*>& actions)
{
    m_toolBar->addActions(actions);
}

void SegmentListView::setCurrentSegment(int segment)
{
    m_updating = true;
    if (segment < 0) {
        m_table->clearSelection();
    } else if (segment != currentSegment()) {
        const QModelIndex index = m_table->model()->index(segment, 0);
        m_table->selectionModel()->setCurrentIndex(index, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
        m_table->scrollTo(index);
    }
    m_updating = false;
}

int SegmentListView::currentSegment() const
{
    const QModelIndex current = m_table->selectionModel()->currentIndex();
    return current.isValid() ? current.row() : -1;
}

std::vector<int> SegmentListView::selectedSegments() const
{
    std::vector<int> rows;
    for (const QModelIndex& index : m_table->selectionModel()->selectedRows())
        rows.push_back(index.row());
    std::sort(rows.begin(), rows.end());
    return rows;
}

void SegmentListView::setLabelChoices(const QStringList& choices)
{
    m_labels->setChoices(choices);
}

QStringList SegmentListView::labelChoices() const
{
    return m_labels->choices();
}

} // namespace motioncuts
