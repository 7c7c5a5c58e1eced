// SPDX-License-Identifier: MIT
#include "ui/library/library_pane.h"

#include "ui/library/behaviour_model.h"
#include "ui/library/library_document.h"
#include "ui/library/library_filter_model.h"
#include "ui/library/library_model.h"

#include <QDir>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>

namespace motioncuts {

namespace {

QTableView* makeTable(QAbstractItemModel* model)
{
    auto* table = new QTableView;
    table->setModel(model);
    table->setSelectionBehavior(QAbstractItemView::SelectRows);
    table->setSelectionMode(QAbstractItemView::SingleSelection);
    table->verticalHeader()->hide();
    table->verticalHeader()->setDefaultSectionSize(table->fontMetrics().height() + 6);
    table->horizontalHeader()->setStretchLastSection(true);
    table->setAlternatingRowColors(true);
    return table;
}

} // namespace

LibraryPane::LibraryPane(LibraryDocument* library, QWidget* parent)
    : QWidget(parent)
    , m_library(library)
{
    m_model = new LibraryModel(library, this);
    m_filterModel = new LibraryFilterModel(this);
    m_filterModel->setSourceModel(m_model);
    m_behaviourModel = new BehaviourModel(library, this);

    m_folder = new QLabel(tr("No library open. File ▸ Open Library Folder…"));
    m_folder->setWordWrap(true);
    m_filter = new QLineEdit;
    m_filter->setPlaceholderText(tr("Filter clips"));
    m_filter->setClearButtonEnabled(true);
    m_filter->setAccessibleName(tr("Filter clips"));
    m_clips = makeTable(m_filterModel);
    m_clips->setSortingEnabled(true);
    m_clips->sortByColumn(LibraryModel::NameColumn, Qt::AscendingOrder);
    m_clips->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_clips->setAccessibleName(tr("Library clips"));
    // The path takes the room; the numbers keep a fixed width (sizing columns to their
    // contents would ask every row of a large library on each change).
    m_clips->horizontalHeader()->setStretchLastSection(false);
    m_clips->horizontalHeader()->setSectionResizeMode(LibraryModel::NameColumn, QHeaderView::Stretch);
    for (int column : {LibraryModel::FramesColumn, LibraryModel::DurationColumn, LibraryModel::RateColumn})
        m_clips->setColumnWidth(column, 64);
    m_clips->setColumnWidth(LibraryModel::SkeletonColumn, 70);
    m_clips->setColumnWidth(LibraryModel::StatusColumn, 110);
    m_progress = new QProgressBar;
    m_progress->setTextVisible(true);
    m_progress->hide();
    m_cancel = new QPushButton(tr("Cancel"));
    m_cancel->setToolTip(tr("Stop segmenting; clips done so far are kept"));
    m_cancel->hide();
    m_status = new QLabel;
    m_status->setWordWrap(true);
    m_behaviours = makeTable(m_behaviourModel);
    m_behaviours->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    m_behaviours->setAccessibleName(tr("Behaviours"));
    m_behaviours->horizontalHeader()->setStretchLastSection(false);
    m_behaviours->horizontalHeader()->setSectionResizeMode(BehaviourModel::NameColumn, QHeaderView::Stretch);
    m_play = new QPushButton(tr("Play Next Segment"));
    m_play->setToolTip(tr("Open the next segment of the selected behaviour and loop it"));
    m_play->setEnabled(false);
    m_export = new QPushButton(tr("Export Library…"));
    m_export->setToolTip(tr("Write every segment (or those of chosen behaviours) of every clip, with a manifest"));
    m_export->setEnabled(false);

    auto* clipsBox = new QWidget;
    auto* clipsLayout = new QVBoxLayout(clipsBox);
    clipsLayout->setContentsMargins(0, 0, 0, 0);
    clipsLayout->addWidget(m_folder);
    clipsLayout->addWidget(m_filter);
    clipsLayout->addWidget(m_clips, 1);
    auto* progressRow = new QHBoxLayout;
    progressRow->addWidget(m_progress, 1);
    progressRow->addWidget(m_cancel);
    clipsLayout->addLayout(progressRow);
    clipsLayout->addWidget(m_status);

    auto* behavioursBox = new QWidget;
    auto* behavioursLayout = new QVBoxLayout(behavioursBox);
    behavioursLayout->setContentsMargins(0, 0, 0, 0);
    behavioursLayout->addWidget(new QLabel(tr("<b>Behaviours</b> (double-click a name to rename it everywhere)")));
    behavioursLayout->addWidget(m_behaviours, 1);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(m_play);
    buttons->addStretch(1);
    buttons->addWidget(m_export);
    behavioursLayout->addLayout(buttons);

    auto* splitter = new QSplitter(Qt::Vertical);
    splitter->addWidget(clipsBox);
    splitter->addWidget(behavioursBox);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 2);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(splitter);

    connect(m_filter, &QLineEdit::textChanged, m_filterModel, &QSortFilterProxyModel::setFilterFixedString);
    connect(m_clips, &QTableView::doubleClicked, this, [this](const QModelIndex& index) {
        emit clipActivated(m_filterModel->data(index, LibraryModel::ClipIndexRole).toInt());
    });
    connect(m_cancel, &QPushButton::clicked, m_library, &LibraryDocument::cancelUpdate);
    connect(m_play, &QPushButton::clicked, this, [this] {
        if (selectedBehaviour() >= 0)
            emit playRequested(selectedBehaviour());
    });
    connect(m_export, &QPushButton::clicked, this, &LibraryPane::exportRequested);
    connect(m_behaviours->selectionModel(), &QItemSelectionModel::selectionChanged, this, &LibraryPane::onBehaviourSelected);
    connect(m_behaviourModel, &QAbstractItemModel::modelReset, this, &LibraryPane::onBehaviourSelected);

    connect(m_library, &LibraryDocument::stateChanged, this, [this] {
        m_folder->setText(tr("<b>%1</b> · %n clip(s)", nullptr, int(m_library->state().clips.size()))
                              .arg(QDir::toNativeSeparators(m_library->folder()).toHtmlEscaped()));
        m_folder->setToolTip(tr("Library file: %1").arg(QDir::toNativeSeparators(m_library->libraryFile())));
        m_export->setEnabled(!m_library->state().clips.empty() && !m_library->isUpdating());
    });
    connect(m_library, &LibraryDocument::updateStarted, this, [this](int clips) {
        m_progress->setRange(0, std::max(1, clips));
        m_progress->setValue(0);
        m_progress->setFormat(tr("Segmenting %v of %m clips…"));
        m_progress->show();
        m_cancel->show();
        m_export->setEnabled(false);
        m_status->clear();
    });
    connect(m_library, &LibraryDocument::clipReported, this, [this](const QString&, const QString&, const QString&, int done, int) {
        m_progress->setValue(done);
    });
    connect(m_library, &LibraryDocument::updateFinished, this, [this](const QString& summary) {
        m_progress->hide();
        m_cancel->hide();
        m_status->setText(summary);
        m_export->setEnabled(!m_library->state().clips.empty());
    });
}

int LibraryPane::selectedBehaviour() const
{
    const QModelIndexList rows = m_behaviours->selectionModel()->selectedRows();
    return rows.isEmpty() ? -1 : m_behaviourModel->data(rows.first(), BehaviourModel::LabelRole).toInt();
}

void LibraryPane::onBehaviourSelected()
{
    const int label = selectedBehaviour();
    m_filterModel->setBehaviour(label);
    m_play->setEnabled(label >= 0);
}

} // namespace motioncuts
