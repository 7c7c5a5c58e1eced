// SPDX-License-Identifier: MIT
#include "ui/views/skeleton_gl_widget.h"

#include "ui/views/segment_palette.h"

#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QPainter>
#include <QWheelEvent>

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>

namespace motioncuts {

namespace {
const glm::vec3 kNeutralBone(0.78f, 0.80f, 0.84f);
const glm::vec3 kJointColour(0.95f, 0.95f, 0.95f);
constexpr float kBoneWidthPixels = 6.0f;
constexpr float kJointSizePixels = 8.0f;
constexpr float kGridSpacing = 0.5f; // metres

glm::vec3 toVec(const QColor& c) { return {float(c.redF()), float(c.greenF()), float(c.blueF())}; }
} // namespace

SkeletonGlWidget::SkeletonGlWidget(QWidget* parent) : QWidget(parent)
{
    setFocusPolicy(Qt::WheelFocus);
    setAttribute(Qt::WA_OpaquePaintEvent); // the image covers every pixel
}

SkeletonGlWidget::~SkeletonGlWidget()
{
    releaseGl();
}

void SkeletonGlWidget::releaseGl()
{
    if (!m_context || !m_context->makeCurrent(m_surface.get())) return;
    m_multisampled.reset();
    m_resolved.reset();
    m_gridVao.destroy();
    m_boneVao.destroy();
    m_jointVao.destroy();
    m_gridBuffer.destroy();
    m_boneBuffer.destroy();
    m_jointBuffer.destroy();
    m_lineProgram.removeAllShaders();
    m_boneProgram.removeAllShaders();
    m_jointProgram.removeAllShaders();
    m_context->doneCurrent();
    m_glReady = false;
}

void SkeletonGlWidget::redraw()
{
    m_imageDirty = true;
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
    frameAll();
    m_gridDirty = m_poseDirty = true;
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
    m_poseDirty = true;
    redraw();
}

void SkeletonGlWidget::setOverlay(const SegmentOverlay& overlay)
{
    m_overlay = overlay;
    m_hasOverlay = true;
    m_poseDirty = true;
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

bool SkeletonGlWidget::buildProgram(QOpenGLShaderProgram& program, const char* vert, const char* geom, const char* frag)
{
    const QString base = QStringLiteral(":/motioncuts/shaders/");
    bool ok = program.addShaderFromSourceFile(QOpenGLShader::Vertex, base + QLatin1String(vert));
    if (ok && geom) ok = program.addShaderFromSourceFile(QOpenGLShader::Geometry, base + QLatin1String(geom));
    ok = ok && program.addShaderFromSourceFile(QOpenGLShader::Fragment, base + QLatin1String(frag));
    ok = ok && program.link();
    if (!ok) emit openGlFailed(tr("shader %1 failed: %2").arg(QLatin1String(vert), program.log()));
    return ok;
}

QSurfaceFormat SkeletonGlWidget::requestedFormat()
{
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    return format;
}

bool SkeletonGlWidget::rendersOnTheCpu(const QString& renderer)
{
    for (const char* name : {"llvmpipe", "softpipe", "software"})
        if (renderer.contains(QLatin1String(name), Qt::CaseInsensitive)) return true;
    return false;
}

bool SkeletonGlWidget::initializeGl()
{
    if (m_glReady) return true;
    if (m_glFailed) return false;
    auto fail = [this](const QString& reason) {
        m_glFailed = true;
        emit openGlFailed(reason);
        return false;
    };
    m_context = std::make_unique<QOpenGLContext>();
    m_context->setFormat(requestedFormat());
    if (!m_context->create()) return fail(tr("no OpenGL context could be created"));
    m_surface = std::make_unique<QOffscreenSurface>();
    m_surface->setFormat(m_context->format());
    m_surface->create();
    if (!m_surface->isValid() || !m_context->makeCurrent(m_surface.get()))
        return fail(tr("an OpenGL context could not be made current"));
    const QSurfaceFormat actual = m_context->format();
    if (actual.version() < qMakePair(3, 3))
        return fail(tr("the context is OpenGL %1.%2").arg(actual.majorVersion()).arg(actual.minorVersion()));
    if (!initializeOpenGLFunctions()) return fail(tr("OpenGL 3.3 core functions could not be resolved"));
    // A renderer on the CPU (Mesa's llvmpipe and softpipe: VMs, remote desktops, CI) spends
    // most of a frame on 4x multisampling and its resolve (~20 of ~25 ms on 86_01), which a
    // playing clip pays every frame: there the lines are drawn without it.
    m_samples = rendersOnTheCpu(QString::fromLatin1(reinterpret_cast<const char*>(glGetString(GL_RENDERER)))) ? 0 : 4;
    if (!buildProgram(m_lineProgram, "line.vert", nullptr, "line.frag")
        || !buildProgram(m_boneProgram, "line.vert", "thick_line.geom", "thick_line.frag")
        || !buildProgram(m_jointProgram, "joint.vert", nullptr, "joint.frag")) {
        m_glFailed = true; // buildProgram said why
        return false;
    }

    // Interleaved position + colour for lines; positions only for joints.
    auto setupColoured = [this](QOpenGLVertexArrayObject& vao, QOpenGLBuffer& buffer) {
        vao.create();
        vao.bind();
        buffer.create();
        buffer.setUsagePattern(QOpenGLBuffer::DynamicDraw);
        buffer.bind();
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
        vao.release();
    };
    setupColoured(m_gridVao, m_gridBuffer);
    setupColoured(m_boneVao, m_boneBuffer);
    m_jointVao.create();
    m_jointVao.bind();
    m_jointBuffer.create();
    m_jointBuffer.setUsagePattern(QOpenGLBuffer::DynamicDraw);
    m_jointBuffer.bind();
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
    m_jointVao.release();

    m_glReady = true;
    m_gridDirty = m_poseDirty = true;
    return true;
}

void SkeletonGlWidget::uploadGrid()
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
    m_gridBuffer.bind();
    m_gridBuffer.allocate(data.data(), int(data.size() * sizeof(float)));
    m_gridVertexCount = int(data.size() / 6);
    m_gridDirty = false;
}

void SkeletonGlWidget::uploadPose()
{
    std::vector<float> bones, joints;
    m_boneVertexCount = m_jointCount = 0;
    if (hasPoses()) {
        const int row = currentRow();
        glm::vec3 colour = kNeutralBone;
        if (m_hasOverlay) colour = toVec(SegmentPalette::colour(m_overlay.labelOf(m_overlay.segmentAt(m_frame))));
        const std::vector<int>& parents = m_poses->parents();
        const int n = m_poses->pointCount();
        for (int j = 0; j < n; ++j) {
            const glm::vec3 end = m_poses->at(row, j);
            joints.insert(joints.end(), {end.x, end.y, end.z});
            const int parent = parents[std::size_t(j)];
            if (parent < 0 || parent >= n) continue;
            const glm::vec3 start = m_poses->at(row, parent);
            const glm::vec3 c = m_poses->leftSide()[std::size_t(j)] ? colour * 0.62f : colour;
            bones.insert(bones.end(), {start.x, start.y, start.z, c.r, c.g, c.b, end.x, end.y, end.z, c.r, c.g, c.b});
        }
    }
    m_boneBuffer.bind();
    m_boneBuffer.allocate(bones.data(), int(bones.size() * sizeof(float)));
    m_boneVertexCount = int(bones.size() / 6);
    m_jointBuffer.bind();
    m_jointBuffer.allocate(joints.data(), int(joints.size() * sizeof(float)));
    m_jointCount = int(joints.size() / 3);
    m_poseDirty = false;
}

void SkeletonGlWidget::drawScene(int w, int h, float dpr)
{
    glViewport(0, 0, w, h);
    glClearColor(0.16f, 0.17f, 0.20f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_PROGRAM_POINT_SIZE);

    if (m_gridDirty) uploadGrid();
    if (m_poseDirty) uploadPose();
    const glm::mat4 viewProjection = m_camera.projectionMatrix(float(w) / float(std::max(1, h))) * m_camera.viewMatrix();

    m_lineProgram.bind();
    glUniformMatrix4fv(m_lineProgram.uniformLocation("u_viewProjection"), 1, GL_FALSE, glm::value_ptr(viewProjection));
    m_gridVao.bind();
    glDrawArrays(GL_LINES, 0, m_gridVertexCount);
    m_gridVao.release();
    m_lineProgram.release();

    if (m_boneVertexCount > 0) {
        m_boneProgram.bind();
        glUniformMatrix4fv(m_boneProgram.uniformLocation("u_viewProjection"), 1, GL_FALSE, glm::value_ptr(viewProjection));
        glUniform2f(m_boneProgram.uniformLocation("u_viewport"), float(w), float(h));
        glUniform1f(m_boneProgram.uniformLocation("u_width"), kBoneWidthPixels * dpr);
        m_boneVao.bind();
        glDrawArrays(GL_LINES, 0, m_boneVertexCount);
        m_boneVao.release();
        m_boneProgram.release();
    }
    if (m_jointCount > 0) {
        m_jointProgram.bind();
        glUniformMatrix4fv(m_jointProgram.uniformLocation("u_viewProjection"), 1, GL_FALSE, glm::value_ptr(viewProjection));
        glUniform1f(m_jointProgram.uniformLocation("u_pointSize"), kJointSizePixels * dpr);
        glUniform3f(m_jointProgram.uniformLocation("u_colour"), kJointColour.r, kJointColour.g, kJointColour.b);
        m_jointVao.bind();
        glDrawArrays(GL_POINTS, 0, m_jointCount);
        m_jointVao.release();
        m_jointProgram.release();
    }
    glDisable(GL_DEPTH_TEST);
}

QSize SkeletonGlWidget::pixelSize() const
{
    const qreal dpr = devicePixelRatioF();
    return {std::max(1, int(width() * dpr)), std::max(1, int(height() * dpr))};
}

void SkeletonGlWidget::renderImage()
{
    const QSize size = pixelSize();
    if (!m_context->makeCurrent(m_surface.get())) {
        emit openGlFailed(tr("the OpenGL context was lost"));
        m_glFailed = true;
        return;
    }
    if (!m_resolved || m_resolved->size() != size) {
        QOpenGLFramebufferObjectFormat format;
        format.setAttachment(QOpenGLFramebufferObject::Depth);
        m_resolved = std::make_unique<QOpenGLFramebufferObject>(size, format);
        m_multisampled.reset();
        if (m_samples > 0) {
            format.setSamples(m_samples);
            m_multisampled = std::make_unique<QOpenGLFramebufferObject>(size, format);
            if (!m_multisampled->isValid()) m_multisampled.reset(); // drawn straight into m_resolved
        }
        if (!m_resolved->isValid()) {
            m_context->doneCurrent();
            m_glFailed = true;
            emit openGlFailed(tr("no %1 x %2 framebuffer object could be made").arg(size.width()).arg(size.height()));
            return;
        }
    }
    QOpenGLFramebufferObject* target = m_multisampled ? m_multisampled.get() : m_resolved.get();
    target->bind();
    drawScene(size.width(), size.height(), float(devicePixelRatioF()));
    target->release();
    if (m_multisampled) QOpenGLFramebufferObject::blitFramebuffer(m_resolved.get(), m_multisampled.get());
    // Opaque: the shaders' alpha (edges of the thick lines) must not show what is behind the widget.
    m_resolved->bind();
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    m_resolved->release();
    m_image = m_resolved->toImage();
    m_image.setDevicePixelRatio(devicePixelRatioF());
    m_context->doneCurrent();
    m_imageDirty = false;
}

void SkeletonGlWidget::paintEvent(QPaintEvent*)
{
    if ((m_imageDirty || m_image.size() != pixelSize()) && initializeGl()) renderImage();
    QPainter p(this);
    if (m_image.isNull())
        p.fillRect(rect(), QColor::fromRgbF(0.16f, 0.17f, 0.20f));
    else
        p.drawImage(QPointF(0, 0), m_image);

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
