// SPDX-License-Identifier: MIT
#pragma once

#include "ui/views/segment_overlay.h"

#include <QImage>
#include <QString>
#include <QWidget>

#include <memory>

class QLabel;
class QStackedLayout;

namespace motioncuts {

struct Clip;
class OrbitCamera;
class SkeletonGlWidget;

/// Plays a clip as a 3D stick figure (the paper's Fig. 8 C): bones coloured by the current
/// frame's segment, joints, a ground grid, an orbit camera (left-drag orbits, wheel zooms,
/// right/middle-drag pans, double-click reframes) and a frame/time counter.
///
/// It is a plain QWidget holding the OpenGL 3.3 core renderer (SkeletonGlWidget) only when a
/// probe context works; otherwise it holds a label "OpenGL 3.3 is not available: <reason>"
/// and every setter still works (they are just not drawn). The probe gives the message
/// before any drawing is attempted.
/// Setting MOTIONCUTS_DISABLE_OPENGL=1 in the environment, or forceOpenGlUnavailable(),
/// takes the message path on purpose (tests, remote sessions).
class SkeletonView : public QWidget {
    Q_OBJECT
public:
    explicit SkeletonView(QWidget* parent = nullptr);
    ~SkeletonView() override;

    /// Computes forward kinematics for every frame once (metres, Y up). Null clears.
    /// Throws std::invalid_argument when the clip's motion does not fit its skeleton.
    void setClip(std::shared_ptr<const Clip> clip);
    /// Source frame number to show (clamped to the clip).
    void setFrame(int frameNumber);
    void setOverlay(const SegmentOverlay& overlay);
    /// Keep the camera target on the root as the figure moves (default: on).
    void setFollowRoot(bool follow);

    bool openGlAvailable() const { return m_gl != nullptr; }
    /// The message shown instead of the 3D view; empty while GL is available.
    QString unavailableMessage() const { return m_message; }
    /// The 3D view's camera (for tests and saved views); null without GL.
    const OrbitCamera* camera() const;
    /// The rendered frame (GL path; waits for the renderer), or a null image without GL.
    QImage grabFramebuffer();
    /// Waits until the 3D view shows the current frame (it is drawn on a thread of its own):
    /// before grabbing the window for a screenshot.
    void finishRendering();

    /// Empty when an OpenGL 3.3 core context can be created and made current, else why not.
    static QString probeOpenGl();
    /// For tests: every SkeletonView constructed afterwards shows `reason` instead of GL;
    /// an empty reason restores probing.
    static void forceOpenGlUnavailable(const QString& reason);

    QSize sizeHint() const override { return {480, 480}; }

private:
    void showUnavailable(const QString& reason);

    QStackedLayout* m_stack = nullptr;
    SkeletonGlWidget* m_gl = nullptr;
    QLabel* m_label = nullptr;
    QString m_message;
    std::shared_ptr<const Clip> m_clip;
};

} // namespace motioncuts
