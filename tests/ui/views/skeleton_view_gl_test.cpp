// SPDX-License-Identifier: MIT
// SkeletonView with real OpenGL 3.3 core: run under xvfb-run (Mesa llvmpipe).
#include "ui/views/skeleton_view.h"

#include "synthetic_clip.h"
#include "tests/support/shared_data.h"
#include "ui/views/orbit_camera.h"
#include "ui/views/segment_palette.h"
#include "ui/views/skeleton_gl_widget.h"
#include "ui/views/skeleton_renderer.h"

#include <QApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QTest>
#include <QThread>
#include <QWheelEvent>
#include <QWindow>

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/vec4.hpp>
#include <gtest/gtest.h>

using motioncuts::SkeletonView;

namespace {
void requireOpenGl()
{
    const QString reason = SkeletonView::probeOpenGl();
    if (reason.isEmpty()) return;
    if (motioncuts::test::runningInCi()) FAIL() << "CI=true but OpenGL 3.3 is unavailable: " << reason.toStdString();
    GTEST_SKIP() << "OpenGL 3.3 unavailable: " << reason.toStdString();
}

/// Pixel of world point `p` in a w x h framebuffer.
QPoint project(const motioncuts::OrbitCamera& camera, glm::vec3 p, int w, int h)
{
    const glm::vec4 clip = camera.projectionMatrix(float(w) / float(h)) * camera.viewMatrix() * glm::vec4(p, 1.0f);
    const float x = (clip.x / clip.w * 0.5f + 0.5f) * float(w);
    const float y = (1.0f - (clip.y / clip.w * 0.5f + 0.5f)) * float(h);
    return {int(x), int(y)};
}

bool isBackgroundOrGrid(QColor c)
{
    // Clear colour (0.16, 0.17, 0.20) and the grey grid lines: low saturation, dark.
    return c.saturation() < 60 && c.value() < 140;
}
} // namespace

TEST(SkeletonViewGl, RendersTheSkeletonInItsSegmentColour)
{
    requireOpenGl();
    SkeletonView view;
    ASSERT_TRUE(view.openGlAvailable()) << view.unavailableMessage().toStdString();
    view.resize(400, 400);
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    auto clip = motioncuts::test::syntheticClip(60, 1);
    view.setClip(clip);
    motioncuts::SegmentOverlay overlay;
    overlay.firstFrame = 1;
    overlay.lastFrame = 60;
    overlay.cuts = {30};
    overlay.labels = {2, 4};
    view.setOverlay(overlay);
    view.setFrame(10);
    const QImage image = view.grabFramebuffer();
    ASSERT_FALSE(image.isNull());
    ASSERT_NE(view.camera(), nullptr);
    // The head end at frame 10: root (0.09, 1, 0) + spine 0.5 + head 0.25 straight up.
    const QPoint head = project(*view.camera(), {0.09f, 1.75f, 0.0f}, image.width(), image.height());
    ASSERT_TRUE(image.rect().contains(head));
    int drawn = 0;
    for (int dy = -3; dy <= 3; ++dy)
        for (int dx = -3; dx <= 3; ++dx)
            if (image.rect().contains(head + QPoint(dx, dy)) && !isBackgroundOrGrid(image.pixelColor(head + QPoint(dx, dy)))) ++drawn;
    EXPECT_GT(drawn, 5) << "nothing drawn at the head joint " << head.x() << "," << head.y();
    // Bones of segment 0 use label 2's colour (bluish green), possibly shaded.
    auto countNear = [&](const QImage& img, QColor target) {
        int n = 0;
        for (int y = 0; y < img.height(); ++y)
            for (int x = 0; x < img.width(); ++x) {
                const QColor c = img.pixelColor(x, y);
                if (std::abs(c.hue() - target.hue()) < 8 && c.saturation() > 150) ++n;
            }
        return n;
    };
    const QColor green = motioncuts::SegmentPalette::colour(2);
    EXPECT_GT(countNear(image, green), 50);
    // In the second segment the colour switches to label 4 (blue) and the green is gone.
    view.setFrame(40);
    const QImage second = view.grabFramebuffer();
    EXPECT_EQ(countNear(second, green), 0);
    EXPECT_GT(countNear(second, motioncuts::SegmentPalette::colour(4)), 50);
}

// The view is drawn like any widget: the window around it stays a raster surface (a
// QOpenGLWidget made Qt compose the whole window through OpenGL on every repaint, which under
// a software renderer stalled the GUI thread ~50 ms per sigma change), and a real drag and a
// wheel turn move the camera and change what is on screen.
TEST(SkeletonViewGl, DragAndWheelMoveTheCameraInARasterWindow)
{
    requireOpenGl();
    QWidget window;
    auto* view = new SkeletonView(&window);
    view->setGeometry(0, 0, 400, 400);
    window.resize(400, 400);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    ASSERT_TRUE(view->openGlAvailable()) << view->unavailableMessage().toStdString();
    view->setClip(motioncuts::test::syntheticClip(60, 1));
    view->setFrame(10);
    const QImage before = view->grabFramebuffer();
    ASSERT_FALSE(before.isNull());
    EXPECT_EQ(window.windowHandle()->surfaceType(), QSurface::RasterSurface);

    QWidget* canvas = view->childAt(200, 200);
    ASSERT_NE(canvas, nullptr);
    const float yaw = view->camera()->yawDegrees(), pitch = view->camera()->pitchDegrees();
    QTest::mousePress(canvas, Qt::LeftButton, {}, QPoint(200, 200));
    for (int x = 210; x <= 260; x += 10)
        QTest::mouseMove(canvas, QPoint(x, 190));
    QTest::mouseRelease(canvas, Qt::LeftButton, {}, QPoint(260, 190));
    // Half a degree per pixel: 60 px left to right turns the view by 30 degrees, 10 px up raises it 5.
    EXPECT_NEAR(std::remainder(view->camera()->yawDegrees() - yaw + 30.0f, 360.0f), 0.0f, 1e-3f);
    EXPECT_NEAR(view->camera()->pitchDegrees() - pitch, -5.0f, 1e-3f);
    const QImage turned = view->grabFramebuffer();
    EXPECT_NE(turned, before);

    const float distance = view->camera()->distance();
    const QPoint centre(200, 200);
    QWheelEvent wheel(centre, canvas->mapToGlobal(centre), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(canvas, &wheel);
    EXPECT_NEAR(view->camera()->distance(), distance * 0.85f, 1e-4f * distance);
    EXPECT_NE(view->grabFramebuffer(), turned);
    EXPECT_EQ(window.windowHandle()->surfaceType(), QSurface::RasterSurface);
}

// GL work happens on the renderer's thread: a drag changes what the widget paints once the
// new image arrives, without anyone waiting for it (the GUI thread only hands scenes over).
TEST(SkeletonViewGl, ImagesArriveFromTheRendererThread)
{
    requireOpenGl();
    if (!QOpenGLContext::supportsThreadedOpenGL()) {
        // CI's xvfb-run (Mesa, GLX) supports it: there the thread is required.
        ASSERT_FALSE(motioncuts::test::runningInCi()) << "this platform cannot render on a thread";
        GTEST_SKIP() << "this platform's GL contexts cannot move between threads";
    }
    SkeletonView view;
    view.resize(300, 300);
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    view.setClip(motioncuts::test::syntheticClip(60, 1));
    auto* gl = view.findChild<motioncuts::SkeletonGlWidget*>();
    ASSERT_NE(gl, nullptr);
    // GL is set up by itself, on a thread other than this one.
    QTRY_VERIFY_WITH_TIMEOUT(gl->samples() >= 0, 10000);
    EXPECT_NE(gl->renderThread(), QThread::currentThread());
    gl->finishRendering(); // nothing in flight: what is painted stays until something changes
    const QImage before = gl->grab().toImage();
    QTest::qWait(50);
    ASSERT_EQ(gl->grab().toImage(), before);

    QTest::mousePress(gl, Qt::LeftButton, {}, QPoint(150, 150));
    QTest::mouseMove(gl, QPoint(200, 150));
    QTest::mouseRelease(gl, Qt::LeftButton, {}, QPoint(200, 150));
    EXPECT_EQ(gl->grab().toImage(), before) << "the GUI thread drew the new view itself";
    QTRY_VERIFY_WITH_TIMEOUT(gl->grab().toImage() != before, 10000);
}

// Mesa's llvmpipe (xvfb-run's renderer) spends most of a frame on multisampling: a playing
// clip there is drawn without it, and still drawn.
TEST(SkeletonViewGl, ASoftwareRendererDrawsWithoutMultisampling)
{
    requireOpenGl();
    QOpenGLContext context;
    QOffscreenSurface surface;
    ASSERT_TRUE(context.create());
    surface.setFormat(context.format());
    surface.create();
    ASSERT_TRUE(context.makeCurrent(&surface));
    const QString renderer = QString::fromLatin1(reinterpret_cast<const char*>(context.functions()->glGetString(GL_RENDERER)));
    context.doneCurrent();

    SkeletonView view;
    view.resize(300, 300);
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    view.setClip(motioncuts::test::syntheticClip(60, 1));
    ASSERT_FALSE(view.grabFramebuffer().isNull());
    auto* gl = view.findChild<motioncuts::SkeletonGlWidget*>();
    ASSERT_NE(gl, nullptr);
    EXPECT_EQ(gl->samples(), motioncuts::SkeletonRenderer::rendersOnTheCpu(renderer) ? 0 : 4) << renderer.toStdString();
    if (motioncuts::test::runningInCi()) { // xvfb-run there: Mesa's llvmpipe
        EXPECT_EQ(gl->samples(), 0) << renderer.toStdString();
    }
}

namespace {
/// A red bone across the middle of a 64 x 48 image and a joint above its centre (pixel 32, 12),
/// in clip space.
motioncuts::SkeletonScene boneAcrossTheMiddle(quint64 serial)
{
    motioncuts::SkeletonScene scene;
    scene.pixels = QSize(64, 48);
    scene.bones = {-0.8f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.8f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f};
    scene.joints = {0.0f, 0.5f, 0.0f};
    scene.serial = serial;
    return scene;
}

bool isJoint(QColor c) // (0.95, 0.95, 0.95), rounded either way
{
    return std::abs(c.red() - 242) <= 1 && std::abs(c.green() - 242) <= 1 && std::abs(c.blue() - 242) <= 1;
}
} // namespace

// The renderer on its own: where the scene puts things, whichever thread it lives on.
TEST(SkeletonRenderer, DrawsTheSceneOnTheCallingThreadWhenNeverMoved)
{
    requireOpenGl();
    QOffscreenSurface surface;
    surface.setFormat(motioncuts::SkeletonRenderer::requestedFormat());
    surface.create();
    motioncuts::SkeletonRenderer renderer(&surface);
    const QImage image = renderer.renderNow(boneAcrossTheMiddle(1));
    ASSERT_EQ(image.size(), QSize(64, 48));
    EXPECT_TRUE(isJoint(image.pixelColor(32, 12))) << "the joint";
    const QColor bone = image.pixelColor(12, 24);
    EXPECT_GT(bone.red(), 200) << "the bone";
    EXPECT_LT(bone.green(), 60);
    EXPECT_TRUE(isBackgroundOrGrid(image.pixelColor(32, 40))) << "nothing below the bone";
    EXPECT_GE(renderer.samples(), 0);
}

TEST(SkeletonRenderer, OnItsThreadTheNewestSubmittedSceneComesLast)
{
    requireOpenGl();
    if (!QOpenGLContext::supportsThreadedOpenGL()) GTEST_SKIP() << "contexts cannot move between threads here";
    QOffscreenSurface surface;
    surface.setFormat(motioncuts::SkeletonRenderer::requestedFormat());
    surface.create();
    QThread thread;
    auto* renderer = new motioncuts::SkeletonRenderer(&surface);
    renderer->moveToThread(&thread);
    thread.start();
    std::vector<quint64> serials;
    QObject::connect(renderer, &motioncuts::SkeletonRenderer::rendered, renderer,
                     [&serials](const QImage& image, quint64 serial) {
                         EXPECT_EQ(image.size(), QSize(64, 48));
                         serials.push_back(serial);
                     }, Qt::DirectConnection); // on the renderer's thread; read after it stops
    for (quint64 serial = 1; serial <= 20; ++serial)
        renderer->submit(boneAcrossTheMiddle(serial));
    const QImage now = renderer->renderNow(boneAcrossTheMiddle(21)); // behind every submitted scene
    EXPECT_TRUE(isJoint(now.pixelColor(32, 12)));
    QMetaObject::invokeMethod(renderer, [renderer] { delete renderer; }, Qt::BlockingQueuedConnection);
    thread.quit();
    thread.wait();
    // A burst of scenes costs a frame or two (the first, while GL is set up, then the newest),
    // not one each (20); they come in order, and renderNow() answers without emitting.
    EXPECT_LT(serials.size(), 10u);
    EXPECT_TRUE(std::is_sorted(serials.begin(), serials.end()));
    EXPECT_EQ(std::count(serials.begin(), serials.end(), 21u), 0);
}

TEST(SkeletonRenderer, KnowsTheRenderersThatRunOnTheCpu)
{
    using motioncuts::SkeletonRenderer;
    EXPECT_TRUE(SkeletonRenderer::rendersOnTheCpu(QStringLiteral("llvmpipe (LLVM 15.0.6, 256 bits)")));
    EXPECT_TRUE(SkeletonRenderer::rendersOnTheCpu(QStringLiteral("softpipe")));
    EXPECT_TRUE(SkeletonRenderer::rendersOnTheCpu(QStringLiteral("Mesa DRI Software Rasterizer")));
    EXPECT_FALSE(SkeletonRenderer::rendersOnTheCpu(QStringLiteral("AMD Radeon RX 6600 (radeonsi, navi23, LLVM 15.0.6)")));
    EXPECT_FALSE(SkeletonRenderer::rendersOnTheCpu(QStringLiteral("Mesa Intel(R) UHD Graphics 620 (KBL GT2)")));
}

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
