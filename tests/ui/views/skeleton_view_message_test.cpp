// SPDX-License-Identifier: MIT
// The no-OpenGL path of SkeletonView (runs offscreen, no GL needed).
#include "ui/views/skeleton_view.h"

#include "synthetic_clip.h"

#include <QLabel>

#include <gtest/gtest.h>

using motioncuts::SkeletonView;

TEST(SkeletonViewWithoutOpenGl, ShowsAReadableMessageInsteadOfCrashing)
{
    SkeletonView::forceOpenGlUnavailable(QStringLiteral("forced by the test"));
    SkeletonView view;
    SkeletonView::forceOpenGlUnavailable(QString());
    EXPECT_FALSE(view.openGlAvailable());
    EXPECT_EQ(view.unavailableMessage(), QStringLiteral("OpenGL 3.3 is not available: forced by the test"));
    const QLabel* label = view.findChild<QLabel*>();
    ASSERT_NE(label, nullptr);
    EXPECT_TRUE(label->text().contains(QStringLiteral("OpenGL 3.3 is not available: forced by the test")));
    // Every setter still works.
    view.setClip(motioncuts::test::syntheticClip());
    view.setFrame(10);
    view.setOverlay({});
    view.setFollowRoot(true);
    EXPECT_TRUE(view.grabFramebuffer().isNull());
    view.resize(400, 300);
    EXPECT_FALSE(view.grab().isNull());
}

TEST(SkeletonViewWithoutOpenGl, EnvironmentVariableDisablesOpenGl)
{
    qputenv("MOTIONCUTS_DISABLE_OPENGL", "1");
    SkeletonView view;
    qunsetenv("MOTIONCUTS_DISABLE_OPENGL");
    EXPECT_FALSE(view.openGlAvailable());
    EXPECT_TRUE(view.unavailableMessage().startsWith(QStringLiteral("OpenGL 3.3 is not available: ")));
    EXPECT_TRUE(view.unavailableMessage().contains(QStringLiteral("MOTIONCUTS_DISABLE_OPENGL")));
}
