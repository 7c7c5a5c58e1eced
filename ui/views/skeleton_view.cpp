// SPDX-License-Identifier: MIT
#include "ui/views/skeleton_view.h"

#include "core/skeleton/clip.h"
#include "core/skeleton/forward_kinematics.h"
#include "ui/views/skeleton_gl_widget.h"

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

/// Left-side joints: CMU names them "l..." with a mirror "r..." ("lowerback" has none); BVH
/// exporters say "Left" ("LeftArm", "mixamorig:LeftHand") or end in "_L" ("Hand_L", Bandai).
bool isLeftSide(const Skeleton& skeleton, const std::string& name)
{
    const std::string folded = lower(name);
    if (folded.find("left") != std::string::npos) return true;
    if (folded.size() > 2 && folded.compare(folded.size() - 2, 2, "_l") == 0) return true;
    const std::size_t colon = folded.rfind(':');
    const std::string base = colon == std::string::npos ? folded : folded.substr(colon + 1);
    if (base.size() > 1 && base[0] == 'l') {
        const std::string prefix = colon == std::string::npos ? std::string() : name.substr(0, colon + 1);
        return skeleton.findJoint(prefix + "r" + name.substr(prefix.size() + 1)) >= 0;
    }
    return false;
}

/// One flag per drawn point (joints, then End Sites): a segment is left when its point's
/// joint is; a joint's segment runs from its parent, an End Site's from its own joint.
std::vector<bool> leftSidePoints(const Skeleton& skeleton, const std::vector<int>& parents)
{
    std::vector<bool> left(parents.size(), false);
    for (std::size_t j = 0; j < skeleton.joints.size(); ++j)
        left[j] = isLeftSide(skeleton, skeleton.joints[j].name);
    for (std::size_t p = skeleton.joints.size(); p < parents.size(); ++p)
        left[p] = left[std::size_t(parents[p])];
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
    // Joints' origins and End Sites: what any hierarchy looks like, drawn parent to child.
    // Only the body, the root and what hangs below it: a fixed joint above the root (a BVH's
    // joint_Root left at the world origin) would draw a line across the room.
    const JointTrajectories all = fk.computeDrawing(m_clip->motion);
    const std::vector<int> allParents = fk.drawingParents();
    const std::vector<bool> allLeft = leftSidePoints(m_clip->skeleton, allParents);
    std::vector<int> kept(allParents.size(), -1); // new index of each body point
    std::vector<int> parents;
    std::vector<bool> left;
    for (std::size_t p = 0; p < allParents.size(); ++p) {
        const int parent = allParents[p];
        const bool body = int(p) == m_clip->skeleton.rootJoint || (parent >= 0 && kept[std::size_t(parent)] >= 0);
        if (!body) continue;
        kept[p] = int(parents.size());
        parents.push_back(int(p) == m_clip->skeleton.rootJoint ? -1 : kept[std::size_t(parent)]);
        left.push_back(allLeft[p]);
    }
    auto trajectories = std::make_shared<JointTrajectories>();
    trajectories->frameCount = all.frameCount;
    trajectories->jointCount = int(parents.size());
    trajectories->positions.reserve(std::size_t(all.frameCount) * parents.size());
    for (int f = 0; f < all.frameCount; ++f)
        for (std::size_t p = 0; p < allParents.size(); ++p)
            if (kept[p] >= 0) trajectories->positions.push_back(all.at(f, int(p)));
    // The root comes first among the body's points (parents precede children): point 0.
    m_gl->setTrajectories(std::move(trajectories), std::move(parents), std::move(left), m_clip->motion.firstFrame,
                          m_clip->motion.fps);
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
