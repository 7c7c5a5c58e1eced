// SPDX-License-Identifier: MIT
#include "ui/views/skeleton_view.h"

#include "core/skeleton/clip.h"
#include "ui/views/skeleton_gl_widget.h"
#include "ui/views/skeleton_renderer.h"

#include <QLabel>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QStackedLayout>

// Q_INIT_RESOURCE must be used outside any namespace; the shaders live in a static library,
// whose resource initialiser the linker would otherwise drop.
static void initShaderResources()
{
    Q_INIT_RESOURCE(shaders);
}

namespace motioncuts {

namespace {
QString g_forcedReason;
} // namespace

SkeletonView::SkeletonView(QWidget* parent) : QWidget(parent)
{
    initShaderResources();
    m_stack = new QStackedLayout(this);
    m_stack->setContentsMargins(0, 0, 0, 0);
    QString reason = g_forcedReason;
    if (reason.isEmpty() && qEnvironmentVariableIntValue("MOTIONCUTS_DISABLE_OPENGL") != 0)
        reason = tr("disabled by MOTIONCUTS_DISABLE_OPENGL");
    if (reason.isEmpty()) reason = probeOpenGl();
    if (!reason.isEmpty()) {
        showUnavailable(reason);
        return;
    }
    m_gl = new SkeletonGlWidget(this);
    m_stack->addWidget(m_gl);
    // A failure found only in initializeGL (shaders, profile) swaps in the message later.
    connect(m_gl, &SkeletonGlWidget::openGlFailed, this, &SkeletonView::showUnavailable, Qt::QueuedConnection);
}

SkeletonView::~SkeletonView() = default;

QString SkeletonView::probeOpenGl()
{
    QOpenGLContext context;
    context.setFormat(SkeletonRenderer::requestedFormat());
    if (!context.create()) return tr("no OpenGL context could be created on this display");
    const QSurfaceFormat actual = context.format();
    if (actual.version() < qMakePair(3, 3))
        return tr("the driver offers OpenGL %1.%2 only").arg(actual.majorVersion()).arg(actual.minorVersion());
    QOffscreenSurface surface;
    surface.setFormat(actual);
    surface.create();
    if (!surface.isValid() || !context.makeCurrent(&surface)) return tr("an OpenGL context could not be made current");
    context.doneCurrent();
    return {};
}

void SkeletonView::forceOpenGlUnavailable(const QString& reason)
{
    g_forcedReason = reason;
}

void SkeletonView::showUnavailable(const QString& reason)
{
    m_message = tr("OpenGL 3.3 is not available: %1").arg(reason);
    if (m_gl) {
        m_stack->removeWidget(m_gl);
        m_gl->hide();
        m_gl->deleteLater();
        m_gl = nullptr;
    }
    if (!m_label) {
        m_label = new QLabel(this);
        m_label->setAlignment(Qt::AlignCenter);
        m_label->setWordWrap(true);
        m_label->setMargin(16);
        m_stack->addWidget(m_label);
    }
    m_label->setText(m_message + tr("\n\nThe 3D view is off; the plots and the segment list still work."));
    m_stack->setCurrentWidget(m_label);
}

void SkeletonView::setClip(std::shared_ptr<const Clip> clip)
{
    m_clip = std::move(clip);
    if (!m_gl) return;
    if (!m_clip) {
        m_gl->setPoses(nullptr);
        return;
    }
    m_gl->setPoses(std::make_shared<const SkeletonPoses>(m_clip));
}

void SkeletonView::setFrame(int frameNumber)
{
    if (m_gl) m_gl->setFrame(frameNumber);
}

void SkeletonView::setOverlay(const SegmentOverlay& overlay)
{
    if (m_gl) m_gl->setOverlay(overlay);
}

void SkeletonView::setFollowRoot(bool follow)
{
    if (m_gl) m_gl->setFollowRoot(follow);
}

const OrbitCamera* SkeletonView::camera() const
{
    return m_gl ? &m_gl->camera() : nullptr;
}

void SkeletonView::finishRendering()
{
    if (m_gl) m_gl->finishRendering();
}

QImage SkeletonView::grabFramebuffer()
{
    return m_gl ? m_gl->grabFramebuffer() : QImage();
}

} // namespace motioncuts
