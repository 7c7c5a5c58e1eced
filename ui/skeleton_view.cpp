// SPDX-License-Identifier: MIT
#include "ui/skeleton_view.h"

#include "core/skeleton/clip.h"
#include "core/skeleton/forward_kinematics.h"
#include "ui/skeleton_gl_widget.h"

#include <QLabel>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QStackedLayout>

#include <algorithm>
#include <cctype>
#include <string>

// Q_INIT_RESOURCE must be used outside any namespace; the shaders live in a static library,
// whose resource initialiser the linker would otherwise drop.
static void initShaderResources()
{
    Q_INIT_RESOURCE(shaders);
}

namespace motioncuts {

namespace {
QString g_forcedReason;

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

/// CMU names left bones "l..." and their mirror "r..."; "lowerback" has no mirror.
std::vector<bool> leftSideBones(const Skeleton& skeleton)
{
    std::vector<bool> left(skeleton.bones.size(), false);
    for (std::size_t j = 0; j < skeleton.bones.size(); ++j) {
        const std::string name = lower(skeleton.bones[j].name);
        if (name.size() > 1 && name[0] == 'l') left[j] = skeleton.findBone("r" + name.substr(1)) >= 0;
    }
    return left;
}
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
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    QOpenGLContext context;
    context.setFormat(format);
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
        m_gl->setTrajectories(nullptr, {}, {}, 1, 120.0);
        return;
    }
    const ForwardKinematics fk(m_clip->skeleton);
    auto trajectories = std::make_shared<const JointTrajectories>(fk.computeAll(m_clip->motion));
    std::vector<int> parents;
    parents.reserve(m_clip->skeleton.bones.size());
    for (const Bone& bone : m_clip->skeleton.bones) parents.push_back(bone.parent);
    m_gl->setTrajectories(std::move(trajectories), std::move(parents), leftSideBones(m_clip->skeleton),
                          m_clip->motion.firstFrame, m_clip->motion.fps);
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

QImage SkeletonView::grabFramebuffer()
{
    return m_gl ? m_gl->grabFramebuffer() : QImage();
}

} // namespace motioncuts
