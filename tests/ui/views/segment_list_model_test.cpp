// SPDX-License-Identifier: MIT
#include "ui/views/segment_list_model.h"

#include "ui/session/cut_document.h"

#include <QAbstractItemModelTester>
#include <QSignalSpy>

#include <gtest/gtest.h>

using namespace motioncuts;

namespace {

CutState threeSegments()
{
    return CutState{{101, 251}, {0, 1, 0}, {QStringLiteral("walk"), QStringLiteral("jump"), QStringLiteral("walk")}};
}

} // namespace

TEST(SegmentListModel, PassesTheModelTesterThroughEveryKindOfEdit)
{
    CutDocument document;
    document.reset(1, 400);
    SegmentListModel model(&document);
    model.setRenameHandler([&](int segment, const QString& name) { document.setState(document.state().renamed(segment, name)); });
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::Fatal);

    document.setState(threeSegments());
    document.setState(document.state().withCutMoved(0, 120));
    document.setState(document.state().withCut(300));
    document.setState(document.state().withoutCut(1));
    EXPECT_TRUE(model.setData(model.index(0, SegmentListModel::LabelColumn), QStringLiteral("stand")));
    document.reset(1, 50);
    EXPECT_EQ(model.rowCount(), 1);
}

TEST(SegmentListModel, HasNoRowsBeforeAClipIsOpen)
{
    CutDocument document; // no clip: its placeholder segment is no segment to list
    SegmentListModel model(&document);
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::Fatal);
    EXPECT_EQ(model.rowCount(), 0);
    document.reset(1, 400);
    EXPECT_EQ(model.rowCount(), 1);
}

TEST(SegmentListModel, ShowsStartEndDurationAndLabelOfEachSegment)
{
    CutDocument document;
    document.reset(1, 400);
    document.setState(threeSegments());
    SegmentListModel model(&document);
    model.setFps(100.0);

    ASSERT_EQ(model.rowCount(), 3);
    EXPECT_EQ(model.data(model.index(1, SegmentListModel::StartColumn)).toInt(), 101);
    EXPECT_EQ(model.data(model.index(1, SegmentListModel::EndColumn)).toInt(), 250);
    EXPECT_DOUBLE_EQ(model.data(model.index(1, SegmentListModel::DurationColumn), Qt::EditRole).toDouble(), 1.5);
    EXPECT_EQ(model.data(model.index(2, SegmentListModel::EndColumn)).toInt(), 400);
    EXPECT_EQ(model.data(model.index(1, SegmentListModel::LabelColumn)).toString(), QStringLiteral("jump"));
}

TEST(SegmentListModel, LabelEditsGoThroughTheRenameHandler)
{
    CutDocument document;
    document.reset(1, 400);
    document.setState(threeSegments());
    SegmentListModel model(&document);
    EXPECT_FALSE(model.flags(model.index(0, SegmentListModel::LabelColumn)) & Qt::ItemIsEditable);

    int renamedSegment = -1;
    QString renamedTo;
    model.setRenameHandler([&](int segment, const QString& name) {
        renamedSegment = segment;
        renamedTo = name;
        document.setState(document.state().renamed(segment, name));
    });
    ASSERT_TRUE(model.flags(model.index(2, SegmentListModel::LabelColumn)) & Qt::ItemIsEditable);
    EXPECT_FALSE(model.flags(model.index(2, SegmentListModel::StartColumn)) & Qt::ItemIsEditable);
    QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);
    EXPECT_TRUE(model.setData(model.index(2, SegmentListModel::LabelColumn), QStringLiteral("  run ")));
    EXPECT_EQ(renamedSegment, 2);
    EXPECT_EQ(renamedTo, QStringLiteral("run"));
    EXPECT_GE(changed.count(), 1);
    EXPECT_EQ(model.data(model.index(2, SegmentListModel::LabelColumn)).toString(), QStringLiteral("run"));
}
