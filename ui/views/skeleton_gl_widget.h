// SPDX-License-Identifier: MIT
#pragma once

#include "ui/views/orbit_camera.h"
#include "ui/views/segment_overlay.h"
#include "ui/views/skeleton_poses.h"
#include "ui/views/skeleton_scene.h"

#include <QImage>
#include <QThread>
#include <QWidget>

#include <climits>
#include <memory>
#include <vector>

class QOffscreenSurface;

namespace motioncuts {

class SkeletonRenderer;

/// The 3D view behind SkeletonView: an orbit camera, the current frame's pose coloured by its
/// segment, a ground grid and a text overlay. Positions are metres, Y up. Create it only after
/// SkeletonView::probeOpenGl() succeeded.
///
/// A plain QWidget: when its scene changes it hands a SkeletonScene to a SkeletonRenderer on a
/// thread of its own and paints the newest image that comes back (one frame behind, ~1 MB).
/// A QOpenGLWidget would make Qt compose the whole top-level window through OpenGL on every
/// repaint of any view: under a software renderer (Mesa llvmpipe: VMs, remote desktops, CI)
/// that made a sigma change stall the GUI thread 81-85 ms on 86_01 instead of 32-35 ms, even
/// with nothing drawn in GL; and drawing on the GUI thread made opening a clip stall it
/// 230 ms compiling shaders.
class SkeletonGlWidget : public QWidget {
    Q_OBJECT
public:
    explicit SkeletonGlWidget(QWidget* parent = nullptr);
    ~SkeletonGlWidget() override;

    /// The clip's points, drawn from each point to its parent; point 0 is the root the camera
    /// follows. Null: nothing to draw.
    void setPoses(std::shared_ptr<const SkeletonPoses> poses);
    void setFrame(int frameNumber);
    void setOverlay(const SegmentOverlay& overlay);
    void setFollowRoot(bool follow);
    bool followRoot() const { return m_followRoot; }
    int frame() const { return m_frame; }
    const OrbitCamera& camera() const { return m_camera; }
    /// Frames the figure at the current frame (double-click does this too).
    void frameAll();
    /// What the widget shows once the current scene is rendered (waits for it), at its
    /// device pixel ratio: screenshots and tests.
    QImage grabFramebuffer();
    /// Renders the current scene now and shows it (waits for the renderer): a grab of the
    /// window afterwards has the 3D view up to date.
    void finishRendering();
    /// Samples per pixel of the scene once GL is set up: 4, or 0 on a software renderer (-1 before).
    int samples() const;
    /// Where GL runs: a thread of its own, or the GUI thread on a platform whose contexts
    /// cannot move between threads.
    QThread* renderThread() const;

signals:
    /// GL turned out unusable after creation (version, profile or shader problem).
    void openGlFailed(const QString& reason);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;

private:
    /// The scene changed: hand it to the renderer at the next paint.
    void redraw();
    /// The scene as it is now, for the renderer.
    SkeletonScene scene();
    void showImage(const QImage& image, quint64 serial);
    QSize pixelSize() const; ///< the widget in device pixels
    std::shared_ptr<const std::vector<float>> gridLines() const;
    int currentRow() const;
    glm::vec3 rootAt(int row) const;
    bool hasPoses() const;

    std::shared_ptr<const SkeletonPoses> m_poses;
    int m_firstFrame = 1;
    double m_fps = 120.0;
    int m_frame = INT_MIN;
    SegmentOverlay m_overlay;
    bool m_hasOverlay = false;
    bool m_followRoot = true; // a walking figure leaves a fixed view quickly
    glm::vec3 m_followOffset{0.0f};
    OrbitCamera m_camera;
    float m_groundHeight = 0.0f;
    glm::vec3 m_boundsMin{-1.0f}, m_boundsMax{1.0f};
    std::shared_ptr<const std::vector<float>> m_grid;

    std::unique_ptr<QOffscreenSurface> m_surface; ///< made on the GUI thread, used by the renderer's
    QThread m_renderThread;
    SkeletonRenderer* m_renderer = nullptr; ///< lives on m_renderThread
    bool m_sceneDirty = true;  ///< the scene changed since it was last handed over
    quint64 m_submitted = 0;   ///< serial of the last scene handed over
    quint64 m_shownSerial = 0; ///< serial of m_image
    QImage m_image;            ///< the newest rendered scene
    bool m_glFailed = false;

    QPoint m_lastMouse;
};

} // namespace motioncuts
