// SPDX-License-Identifier: MIT
#include "ui/views/skeleton_gl_widget.h"

#include "ui/views/segment_palette.h"
#include "ui/views/skeleton_renderer.h"

#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace motioncuts {

namespace {
const glm::vec3 kNeutralBone(0.78f, 0.80f, 0.84f);
constexpr float kGridSpacing = 0.5f; // metres

glm::vec3 toVec(const QColor& c) { return {float(c.redF()), float(c.greenF()), float(c.blueF())}; }
} // namespace

SkeletonGlWidget::SkeletonGlWidget(QWidget* parent) : QWidget(parent)
{
    setFocusPolicy(Qt::WheelFocus);
    setAttribute(Qt::WA_OpaquePaintEvent); // the image covers every pixel
    m_surface = std::make_unique<QOffscreenSurface>();
    m_surface->setFormat(SkeletonRenderer::requestedFormat());
    m_surface->create();
    m_renderer = new SkeletonRenderer(m_surface.get());
    connect(m_renderer, &SkeletonRenderer::rendered, this, &SkeletonGlWidget::showImage);
    connect(m_renderer, &SkeletonRenderer::failed, this, [this](const QString& reason) {
        m_glFailed = true;
        emit openGlFailed(reason);
    });
    // A platform whose contexts cannot move between threads draws on the GUI thread, still
    // one frame per burst of changes.
    if (QOpenGLContext::supportsThreadedOpenGL()) {
        m_renderThread.setObjectName(QStringLiteral("skeleton renderer"));
        m_renderer->moveToThread(&m_renderThread);
        m_renderThread.start();
    }
}

SkeletonGlWidget::~SkeletonGlWidget()
{
    // The renderer releases its GL objects on its own thread; the surface goes after it.
    if (m_renderThread.isRunning()) {
        QMetaObject::invokeMethod(m_renderer, [renderer = m_renderer] { delete renderer; }, Qt::BlockingQueuedConnection);
        m_renderThread.quit();
        m_renderThread.wait();
    } else {
        delete m_renderer;
    }
}

void SkeletonGlWidget::redraw()
{
    m_sceneDirty = true;
    update();
}

void SkeletonGlWidget::setPoses(std::shared_ptr<const SkeletonPoses> poses)
{
    m_poses = std::move(poses);
    m_firstFrame = m_poses ? m_poses->firstFrame() : 1;
    m_fps = m_poses && m_poses->fps() > 0.0 ? m_poses->fps() : 120.0;
    m_frame = m_firstFrame;
    if (hasPoses()) {
        m_boundsMin = m_poses->boundsMin();
        m_boundsMax = m_poses->boundsMax();
        // The lowest point any joint reaches is the floor (CMU floors sit near y = 0, not exactly).
        m_groundHeight = m_boundsMin.y;
    } else {
        m_boundsMin = glm::vec3(-1.0f);
        m_boundsMax = glm::vec3(1.0f);
        m_groundHeight = 0.0f;
    }
    m_grid = gridLines();
    frameAll();
    redraw();
}

bool SkeletonGlWidget::hasPoses() const
{
    return m_poses && m_poses->frameCount() > 0 && m_poses->pointCount() > 0;
}

void SkeletonGlWidget::frameAll()
{
    // Frame the figure at the current frame (not the whole capture area, where it looks
    // tiny); following the root then keeps it in view as it walks around.
    glm::vec3 lo(-0.5f), hi(0.5f);
    if (hasPoses()) {
        const int row = currentRow();
        lo = hi = m_poses->at(row, 0);
        for (int j = 1; j < m_poses->pointCount(); ++j) {
            lo = glm::min(lo, m_poses->at(row, j));
            hi = glm::max(hi, m_poses->at(row, j));
        }
    }
    const glm::vec3 centre = 0.5f * (lo + hi);
    const float radius = std::max(0.9f, 0.5f * glm::length(hi - lo));
    const float extent = glm::length(m_boundsMax - m_boundsMin);
    m_camera.setDistanceLimits(0.2f, std::max(50.0f, extent * 5.0f));
    m_camera.frame(centre, radius);
    if (hasPoses()) m_followOffset = m_camera.target() - rootAt(currentRow());
    redraw();
}

int SkeletonGlWidget::currentRow() const
{
    if (!m_poses || m_poses->frameCount() == 0) return 0;
    return std::clamp(m_frame - m_firstFrame, 0, m_poses->frameCount() - 1);
}

glm::vec3 SkeletonGlWidget::rootAt(int row) const
{
    return hasPoses() ? m_poses->at(row, 0) : glm::vec3(0.0f);
}

void SkeletonGlWidget::setFrame(int frameNumber)
{
    if (frameNumber == m_frame) return;
    m_frame = frameNumber;
    if (m_followRoot && hasPoses()) m_camera.setTarget(rootAt(currentRow()) + m_followOffset);
    redraw();
}

void SkeletonGlWidget::setOverlay(const SegmentOverlay& overlay)
{
    m_overlay = overlay;
    m_hasOverlay = true;
    redraw();
}

void SkeletonGlWidget::setFollowRoot(bool follow)
{
    if (follow == m_followRoot) return;
    m_followRoot = follow;
    // Keep whatever offset the user has panned to; the target then moves with the root.
    if (follow && hasPoses()) m_followOffset = m_camera.target() - rootAt(currentRow());
    redraw();
}

std::shared_ptr<const std::vector<float>> SkeletonGlWidget::gridLines() const
{
    // A square grid around the motion's footprint, one line per 0.5 m, darker every metre.
    const float margin = 2.0f;
    const float x0 = std::floor((m_boundsMin.x - margin) / kGridSpacing) * kGridSpacing;
    const float x1 = std::ceil((m_boundsMax.x + margin) / kGridSpacing) * kGridSpacing;
    const float z0 = std::floor((m_boundsMin.z - margin) / kGridSpacing) * kGridSpacing;
    const float z1 = std::ceil((m_boundsMax.z + margin) / kGridSpacing) * kGridSpacing;
    const float y = m_groundHeight;
    std::vector<float> data;
    auto push = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c) {
        data.insert(data.end(), {a.x, a.y, a.z, c.r, c.g, c.b, b.x, b.y, b.z, c.r, c.g, c.b});
    };
    const glm::vec3 minor(0.30f, 0.32f, 0.36f), major(0.42f, 0.45f, 0.50f);
    for (float x = x0; x <= x1 + 1e-4f; x += kGridSpacing)
        push({x, y, z0}, {x, y, z1}, std::fmod(std::abs(x) + 1e-3f, 1.0f) < 0.01f ? major : minor);
    for (float z = z0; z <= z1 + 1e-4f; z += kGridSpacing)
        push({x0, y, z}, {x1, y, z}, std::fmod(std::abs(z) + 1e-3f, 1.0f) < 0.01f ? major : minor);
    return std::make_shared<const std::vector<float>>(std::move(data));
}

SkeletonScene SkeletonGlWidget::scene()
{
    SkeletonScene scene;
    scene.pixels = pixelSize();
    scene.devicePixelRatio = devicePixelRatioF();
    scene.viewProjection = m_camera.projectionMatrix(float(scene.pixels.width()) / float(scene.pixels.height()))
                           * m_camera.viewMatrix();
    scene.grid = m_grid;
    scene.serial = ++m_submitted;
    if (!hasPoses()) return scene;
    const int row = currentRow();
    glm::vec3 colour = kNeutralBone;
    if (m_hasOverlay) colour = toVec(SegmentPalette::colour(m_overlay.labelOf(m_overlay.segmentAt(m_frame))));
    const std::vector<int>& parents = m_poses->parents();
    const int n = m_poses->pointCount();
    scene.joints.reserve(std::size_t(n) * 3);
    scene.bones.reserve(std::size_t(n) * 12);
    for (int j = 0; j < n; ++j) {
        const glm::vec3 end = m_poses->at(row, j);
        scene.joints.insert(scene.joints.end(), {end.x, end.y, end.z});
        const int parent = parents[std::size_t(j)];
        if (parent < 0 || parent >= n) continue;
        const glm::vec3 start = m_poses->at(row, parent);
        const glm::vec3 c = m_poses->leftSide()[std::size_t(j)] ? colour * 0.62f : colour;
        scene.bones.insert(scene.bones.end(), {start.x, start.y, start.z, c.r, c.g, c.b, end.x, end.y, end.z, c.r, c.g, c.b});
    }
    return scene;
}

QSize SkeletonGlWidget::pixelSize() const
{
    const qreal dpr = devicePixelRatioF();
    return {std::max(1, int(width() * dpr)), std::max(1, int(height() * dpr))};
}

void SkeletonGlWidget::showImage(const QImage& image, quint64 serial)
{
    if (serial <= m_shownSerial) return; // renderNow() already showed a newer one
    m_shownSerial = serial;
    m_image = image;
    update();
}

void SkeletonGlWidget::finishRendering()
{
    if (m_glFailed) return;
    SkeletonScene current = scene();
    m_sceneDirty = false;
    const quint64 serial = current.serial;
    const QImage image = m_renderer->renderNow(std::move(current));
    if (!image.isNull()) showImage(image, serial);
}

int SkeletonGlWidget::samples() const
{
    return m_renderer->samples();
}

QThread* SkeletonGlWidget::renderThread() const
{
    return m_renderer->thread();
}

void SkeletonGlWidget::paintEvent(QPaintEvent*)
{
    // A resize needs an image of the new size: the old one is shown until it comes. Scenes
    // handed over while a frame is drawn replace each other in the renderer.
    if (!m_glFailed && (m_sceneDirty || m_image.size() != pixelSize())) {
        m_renderer->submit(scene());
        m_sceneDirty = false;
    }
    QPainter p(this);
    // Until the image of a new size comes, the old one may not cover the widget (opaque paint).
    if (m_image.isNull() || m_image.size() != pixelSize()) p.fillRect(rect(), QColor::fromRgbF(0.16f, 0.17f, 0.20f));
    if (!m_image.isNull()) p.drawImage(QPointF(0, 0), m_image);

    // Frame / time counter on top of the scene.
    p.setRenderHint(QPainter::TextAntialiasing);
    QString text;
    if (hasPoses()) {
        const int row = currentRow();
        text = tr("frame %1   %2 s").arg(m_firstFrame + row).arg((row) / m_fps, 0, 'f', 2);
        if (m_hasOverlay) text += tr("   segment %1").arg(m_overlay.segmentAt(m_frame) + 1);
    } else {
        text = tr("no clip loaded");
    }
    const QFontMetrics fm = p.fontMetrics();
    const QRect box(8, 8, fm.horizontalAdvance(text) + 12, fm.height() + 6);
    p.fillRect(box, QColor(0, 0, 0, 140));
    p.setPen(Qt::white);
    p.drawText(box, Qt::AlignCenter, text);
}

QImage SkeletonGlWidget::grabFramebuffer()
{
    finishRendering();
    return grab().toImage();
}

void SkeletonGlWidget::mousePressEvent(QMouseEvent* event)
{
    m_lastMouse = event->position().toPoint();
}

void SkeletonGlWidget::mouseMoveEvent(QMouseEvent* event)
{
    const QPoint pos = event->position().toPoint();
    const QPoint delta = pos - m_lastMouse;
    m_lastMouse = pos;
    if (event->buttons() & Qt::LeftButton) {
        // Half a degree per pixel; dragging up looks from higher.
        m_camera.orbit(-0.5f * float(delta.x()), 0.5f * float(delta.y()));
    } else if (event->buttons() & (Qt::RightButton | Qt::MiddleButton)) {
        const float h = float(std::max(1, height()));
        m_camera.pan(float(delta.x()) / h, -float(delta.y()) / h);
        if (m_followRoot && hasPoses()) m_followOffset = m_camera.target() - rootAt(currentRow());
    } else {
        return;
    }
    redraw();
}

void SkeletonGlWidget::wheelEvent(QWheelEvent* event)
{
    m_camera.zoom(std::pow(0.85f, float(event->angleDelta().y()) / 120.0f));
    redraw();
    event->accept();
}

void SkeletonGlWidget::mouseDoubleClickEvent(QMouseEvent*)
{
    frameAll();
}

} // namespace motioncuts
