// SPDX-License-Identifier: MIT
#pragma once

#include "ui/views/orbit_camera.h"
#include "ui/views/segment_overlay.h"
#include "ui/views/skeleton_poses.h"

#include <QOpenGLBuffer>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <QOpenGLWidget>

#include <climits>
#include <memory>
#include <vector>

namespace motioncuts {

/// The OpenGL 3.3 core renderer behind SkeletonView: bones as thick lines (geometry shader),
/// joints as round points, a ground grid, an orbit camera, and a QPainter text overlay.
/// Create it only after SkeletonView::probeOpenGl() succeeded: a QOpenGLWidget without a
/// working GL makes the whole top-level window fail to compose. Positions are metres, Y up.
class SkeletonGlWidget : public QOpenGLWidget, protected QOpenGLFunctions_3_3_Core {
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
    OrbitCamera& camera() { return m_camera; }
    const OrbitCamera& camera() const { return m_camera; }
    /// Frames the figure at the current frame (double-click does this too).
    void frameAll();

signals:
    /// GL turned out unusable after creation (version, profile or shader problem).
    void openGlFailed(const QString& reason);

protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;

private:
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
