// SPDX-License-Identifier: MIT
#pragma once

#include "ui/views/orbit_camera.h"
#include "ui/views/segment_overlay.h"
#include "ui/views/skeleton_poses.h"

#include <QImage>
#include <QOpenGLBuffer>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <QSurfaceFormat>
#include <QWidget>

#include <climits>
#include <memory>
#include <vector>

class QOffscreenSurface;
class QOpenGLContext;
class QOpenGLFramebufferObject;

namespace motioncuts {

/// The OpenGL 3.3 core renderer behind SkeletonView: bones as thick lines (geometry shader),
/// joints as round points, a ground grid, an orbit camera, and a text overlay. Positions are
/// metres, Y up. Create it only after SkeletonView::probeOpenGl() succeeded.
///
/// A plain QWidget: the scene is drawn with its own context into a framebuffer object (4x
/// multisampled, but not on a software renderer) only when it changed, read back once, and
/// painted as an image. A QOpenGLWidget would make Qt compose the whole top-level window
/// through OpenGL on every repaint of any view: under a software renderer (Mesa llvmpipe:
/// VMs, remote desktops, CI) that made a sigma change stall the GUI thread 81-85 ms on 86_01
/// instead of 32-35 ms, even with nothing drawn in GL. The read-back is a small image (~1 MB)
/// per changed frame.
class SkeletonGlWidget : public QWidget, protected QOpenGLFunctions_3_3_Core {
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
    /// What the widget shows (the rendered scene and its text), at its device pixel ratio.
    QImage grabFramebuffer();
    /// Samples per pixel of the scene once GL is set up: 4, or 0 on a software renderer.
    int samples() const { return m_samples; }
    /// The context it asks for (OpenGL 3.3 core); SkeletonView::probeOpenGl asks the same.
    static QSurfaceFormat requestedFormat();
    /// Whether a GL_RENDERER string names a renderer that runs on the CPU (Mesa's llvmpipe,
    /// softpipe, "Software Rasterizer").
    static bool rendersOnTheCpu(const QString& renderer);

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
    /// The scene changed: render it again at the next paint.
    void redraw();
    /// Creates the context, surface, shaders and buffers once; false (openGlFailed emitted) when GL is unusable.
    bool initializeGl();
    /// Renders the scene into the framebuffer object and reads it back into m_image.
    void renderImage();
    void drawScene(int w, int h, float dpr);
    QSize pixelSize() const; ///< the widget in device pixels
    void uploadGrid();
    void uploadPose();
    void releaseGl();
    int currentRow() const;
    glm::vec3 rootAt(int row) const;
    bool buildProgram(QOpenGLShaderProgram& program, const char* vert, const char* geom, const char* frag);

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

    std::unique_ptr<QOpenGLContext> m_context;
    std::unique_ptr<QOffscreenSurface> m_surface;
    std::unique_ptr<QOpenGLFramebufferObject> m_multisampled, m_resolved;
    QImage m_image;           ///< the last rendered scene
    bool m_imageDirty = true; ///< the scene changed since m_image was rendered
    bool m_glFailed = false;
    int m_samples = 4; ///< multisampling of the scene; none on a software renderer
    bool m_glReady = false;
    bool m_poseDirty = true;
    bool m_gridDirty = true;
    QOpenGLShaderProgram m_lineProgram, m_boneProgram, m_jointProgram;
    QOpenGLVertexArrayObject m_gridVao, m_boneVao, m_jointVao;
    QOpenGLBuffer m_gridBuffer{QOpenGLBuffer::VertexBuffer};
    QOpenGLBuffer m_boneBuffer{QOpenGLBuffer::VertexBuffer};
    QOpenGLBuffer m_jointBuffer{QOpenGLBuffer::VertexBuffer};
    int m_gridVertexCount = 0, m_boneVertexCount = 0, m_jointCount = 0;

    QPoint m_lastMouse;
};

} // namespace motioncuts
