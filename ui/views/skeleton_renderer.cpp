// SPDX-License-Identifier: MIT
#include "ui/views/skeleton_renderer.h"

#include <QOffscreenSurface>
#include <QOpenGLBuffer>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <QThread>

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>

namespace motioncuts {

namespace {
constexpr float kBoneWidthPixels = 6.0f;
constexpr float kJointSizePixels = 8.0f;
constexpr float kJointColour[3] = {0.95f, 0.95f, 0.95f};
} // namespace

/// Everything that needs the context current: made on the renderer's thread, destroyed there.
struct SkeletonRenderer::Gl : QOpenGLFunctions_3_3_Core {
    QOpenGLContext context;
    QOpenGLShaderProgram lineProgram, boneProgram, jointProgram;
    QOpenGLVertexArrayObject gridVao, boneVao, jointVao;
    QOpenGLBuffer gridBuffer{QOpenGLBuffer::VertexBuffer};
    QOpenGLBuffer boneBuffer{QOpenGLBuffer::VertexBuffer};
    QOpenGLBuffer jointBuffer{QOpenGLBuffer::VertexBuffer};
    std::unique_ptr<QOpenGLFramebufferObject> multisampled, resolved;
    std::shared_ptr<const std::vector<float>> uploadedGrid; ///< what gridBuffer holds
    int gridVertexCount = 0;
    int samples = 4;

    void upload(QOpenGLBuffer& buffer, const std::vector<float>& data)
    {
        buffer.bind();
        buffer.allocate(data.data(), int(data.size() * sizeof(float)));
    }
};

SkeletonRenderer::SkeletonRenderer(QOffscreenSurface* surface) : m_surface(surface) {}

SkeletonRenderer::~SkeletonRenderer()
{
    if (!m_gl || !m_gl->context.makeCurrent(m_surface)) return;
    m_gl->multisampled.reset();
    m_gl->resolved.reset();
    m_gl->gridVao.destroy();
    m_gl->boneVao.destroy();
    m_gl->jointVao.destroy();
    m_gl->gridBuffer.destroy();
    m_gl->boneBuffer.destroy();
    m_gl->jointBuffer.destroy();
    m_gl->lineProgram.removeAllShaders();
    m_gl->boneProgram.removeAllShaders();
    m_gl->jointProgram.removeAllShaders();
    m_gl->context.doneCurrent();
}

QSurfaceFormat SkeletonRenderer::requestedFormat()
{
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    return format;
}

bool SkeletonRenderer::rendersOnTheCpu(const QString& renderer)
{
    for (const char* name : {"llvmpipe", "softpipe", "software"})
        if (renderer.contains(QLatin1String(name), Qt::CaseInsensitive)) return true;
    return false;
}

void SkeletonRenderer::submit(SkeletonScene scene)
{
    std::lock_guard lock(m_pendingMutex);
    m_pending = std::move(scene);
    if (m_scheduled) return; // the queued call takes the newest scene
    m_scheduled = true;
    QMetaObject::invokeMethod(this, &SkeletonRenderer::renderPending, Qt::QueuedConnection);
}

QImage SkeletonRenderer::renderNow(SkeletonScene scene)
{
    {
        std::lock_guard lock(m_pendingMutex);
        m_pending.reset(); // older than `scene`
    }
    if (thread() == QThread::currentThread()) return render(scene); // not moved to a thread
    QImage image;
    QMetaObject::invokeMethod(this, [&] { image = render(scene); }, Qt::BlockingQueuedConnection);
    return image;
}

void SkeletonRenderer::renderPending()
{
    std::optional<SkeletonScene> scene;
    {
        std::lock_guard lock(m_pendingMutex);
        scene.swap(m_pending);
        m_scheduled = false;
    }
    if (!scene) return;
    const QImage image = render(*scene);
    if (!image.isNull()) emit rendered(image, scene->serial);
}

void SkeletonRenderer::fail(const QString& reason)
{
    if (m_failed) return;
    m_failed = true;
    emit failed(reason);
}

bool SkeletonRenderer::initialize()
{
    if (m_gl) return true;
    if (m_failed) return false;
    auto gl = std::make_unique<Gl>();
    gl->context.setFormat(requestedFormat());
    if (!gl->context.create()) {
        fail(tr("no OpenGL context could be created"));
        return false;
    }
    if (!m_surface->isValid() || !gl->context.makeCurrent(m_surface)) {
        fail(tr("an OpenGL context could not be made current"));
        return false;
    }
    const QSurfaceFormat actual = gl->context.format();
    if (actual.version() < qMakePair(3, 3)) {
        fail(tr("the context is OpenGL %1.%2").arg(actual.majorVersion()).arg(actual.minorVersion()));
        return false;
    }
    if (!gl->initializeOpenGLFunctions()) {
        fail(tr("OpenGL 3.3 core functions could not be resolved"));
        return false;
    }
    // A renderer on the CPU (Mesa's llvmpipe and softpipe: VMs, remote desktops, CI) spends
    // most of a frame on 4x multisampling and its resolve (~20 of ~25 ms on 86_01), which a
    // playing clip pays every frame: there the lines are drawn without it.
    gl->samples = rendersOnTheCpu(QString::fromLatin1(reinterpret_cast<const char*>(gl->glGetString(GL_RENDERER)))) ? 0 : 4;

    auto build = [this](QOpenGLShaderProgram& program, const char* vert, const char* geom, const char* frag) {
        const QString base = QStringLiteral(":/motioncuts/shaders/");
        bool ok = program.addShaderFromSourceFile(QOpenGLShader::Vertex, base + QLatin1String(vert));
        if (ok && geom) ok = program.addShaderFromSourceFile(QOpenGLShader::Geometry, base + QLatin1String(geom));
        ok = ok && program.addShaderFromSourceFile(QOpenGLShader::Fragment, base + QLatin1String(frag));
        ok = ok && program.link();
        if (!ok) fail(tr("shader %1 failed: %2").arg(QLatin1String(vert), program.log()));
        return ok;
    };
    if (!build(gl->lineProgram, "line.vert", nullptr, "line.frag")
        || !build(gl->boneProgram, "line.vert", "thick_line.geom", "thick_line.frag")
        || !build(gl->jointProgram, "joint.vert", nullptr, "joint.frag")) {
        gl->context.doneCurrent();
        return false;
    }

    // Interleaved position + colour for lines; positions only for joints.
    auto setup = [&gl](QOpenGLVertexArrayObject& vao, QOpenGLBuffer& buffer, bool coloured) {
        vao.create();
        vao.bind();
        buffer.create();
        buffer.setUsagePattern(QOpenGLBuffer::DynamicDraw);
        buffer.bind();
        const int stride = (coloured ? 6 : 3) * int(sizeof(float));
        gl->glEnableVertexAttribArray(0);
        gl->glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
        if (coloured) {
            gl->glEnableVertexAttribArray(1);
            gl->glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(3 * sizeof(float)));
        }
        vao.release();
    };
    setup(gl->gridVao, gl->gridBuffer, true);
    setup(gl->boneVao, gl->boneBuffer, true);
    setup(gl->jointVao, gl->jointBuffer, false);
    gl->context.doneCurrent();
    m_samples = gl->samples;
    m_gl = std::move(gl);
    return true;
}

QImage SkeletonRenderer::render(const SkeletonScene& scene)
{
    if (!initialize()) return {};
    Gl& gl = *m_gl;
    if (!gl.context.makeCurrent(m_surface)) {
        fail(tr("the OpenGL context was lost"));
        return {};
    }
    const QSize size = scene.pixels.expandedTo(QSize(1, 1));
    if (!gl.resolved || gl.resolved->size() != size) {
        QOpenGLFramebufferObjectFormat format;
        format.setAttachment(QOpenGLFramebufferObject::Depth);
        gl.resolved = std::make_unique<QOpenGLFramebufferObject>(size, format);
        gl.multisampled.reset();
        if (gl.samples > 0) {
            format.setSamples(gl.samples);
            gl.multisampled = std::make_unique<QOpenGLFramebufferObject>(size, format);
            if (!gl.multisampled->isValid()) gl.multisampled.reset(); // drawn straight into resolved
        }
        if (!gl.resolved->isValid()) {
            gl.resolved.reset();
            gl.context.doneCurrent();
            fail(tr("no %1 x %2 framebuffer object could be made").arg(size.width()).arg(size.height()));
            return {};
        }
    }
    QOpenGLFramebufferObject* target = gl.multisampled ? gl.multisampled.get() : gl.resolved.get();
    target->bind();
    gl.glViewport(0, 0, size.width(), size.height());
    gl.glClearColor(0.16f, 0.17f, 0.20f, 1.0f);
    gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.glEnable(GL_DEPTH_TEST);
    gl.glEnable(GL_PROGRAM_POINT_SIZE);

    if (scene.grid != gl.uploadedGrid) {
        gl.upload(gl.gridBuffer, scene.grid ? *scene.grid : std::vector<float>());
        gl.gridVertexCount = scene.grid ? int(scene.grid->size() / 6) : 0;
        gl.uploadedGrid = scene.grid;
    }
    const float* viewProjection = glm::value_ptr(scene.viewProjection);
    const float dpr = float(scene.devicePixelRatio);
    if (gl.gridVertexCount > 0) {
        gl.lineProgram.bind();
        gl.glUniformMatrix4fv(gl.lineProgram.uniformLocation("u_viewProjection"), 1, GL_FALSE, viewProjection);
        gl.gridVao.bind();
        gl.glDrawArrays(GL_LINES, 0, gl.gridVertexCount);
        gl.gridVao.release();
        gl.lineProgram.release();
    }
    if (!scene.bones.empty()) {
        gl.upload(gl.boneBuffer, scene.bones);
        gl.boneProgram.bind();
        gl.glUniformMatrix4fv(gl.boneProgram.uniformLocation("u_viewProjection"), 1, GL_FALSE, viewProjection);
        gl.glUniform2f(gl.boneProgram.uniformLocation("u_viewport"), float(size.width()), float(size.height()));
        gl.glUniform1f(gl.boneProgram.uniformLocation("u_width"), kBoneWidthPixels * dpr);
        gl.boneVao.bind();
        gl.glDrawArrays(GL_LINES, 0, int(scene.bones.size() / 6));
        gl.boneVao.release();
        gl.boneProgram.release();
    }
    if (!scene.joints.empty()) {
        gl.upload(gl.jointBuffer, scene.joints);
        gl.jointProgram.bind();
        gl.glUniformMatrix4fv(gl.jointProgram.uniformLocation("u_viewProjection"), 1, GL_FALSE, viewProjection);
        gl.glUniform1f(gl.jointProgram.uniformLocation("u_pointSize"), kJointSizePixels * dpr);
        gl.glUniform3f(gl.jointProgram.uniformLocation("u_colour"), kJointColour[0], kJointColour[1], kJointColour[2]);
        gl.jointVao.bind();
        gl.glDrawArrays(GL_POINTS, 0, int(scene.joints.size() / 3));
        gl.jointVao.release();
        gl.jointProgram.release();
    }
    gl.glDisable(GL_DEPTH_TEST);
    target->release();
    if (gl.multisampled) QOpenGLFramebufferObject::blitFramebuffer(gl.resolved.get(), gl.multisampled.get());
    // Opaque: the shaders' alpha (edges of the thick lines) must not show what is behind the widget.
    gl.resolved->bind();
    gl.glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    gl.glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    gl.glClear(GL_COLOR_BUFFER_BIT);
    gl.glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.resolved->release();
    QImage image = gl.resolved->toImage();
    image.setDevicePixelRatio(scene.devicePixelRatio);
    gl.context.doneCurrent();
    return image;
}

} // namespace motioncuts
