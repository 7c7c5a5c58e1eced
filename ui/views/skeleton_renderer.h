// SPDX-License-Identifier: MIT
#pragma once

#include "ui/views/skeleton_scene.h"

#include <QImage>
#include <QObject>
#include <QString>
#include <QSurfaceFormat>

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>

class QOffscreenSurface;

namespace motioncuts {

/// Draws SkeletonScenes with OpenGL 3.3 core on a thread of its own and hands back images:
/// bones as thick lines (geometry shader), joints as round points, the ground grid. The GUI
/// thread never waits for GL: creating the context, compiling the shaders (~230 ms under Mesa's
/// llvmpipe while a clip is read on the other core) and every frame happen here.
///
/// Lives on the thread it was moved to; submit() and renderNow() are called from the GUI
/// thread. The offscreen surface must be created on the GUI thread and outlive the renderer.
class SkeletonRenderer : public QObject {
    Q_OBJECT
public:
    explicit SkeletonRenderer(QOffscreenSurface* surface);
    ~SkeletonRenderer() override; ///< on the renderer's thread: it releases the GL objects

    /// Renders `scene` soon on the renderer's thread; a newer scene replaces one not yet
    /// started, so a burst of changes costs one frame. rendered() gives the image.
    void submit(SkeletonScene scene);
    /// Renders `scene` now and waits for it (screenshots, tests): on the renderer's thread,
    /// which must run its event loop, or right here when it was never moved to one. Null
    /// when GL failed.
    QImage renderNow(SkeletonScene scene);

    /// Samples per pixel once GL is set up: 4, or 0 on a software renderer (-1 before).
    int samples() const { return m_samples.load(); }

    /// The context it asks for (OpenGL 3.3 core); SkeletonView::probeOpenGl asks the same.
    static QSurfaceFormat requestedFormat();
    /// Whether a GL_RENDERER string names a renderer that runs on the CPU (Mesa's llvmpipe,
    /// softpipe, "Software Rasterizer").
    static bool rendersOnTheCpu(const QString& renderer);

signals:
    /// The image of the scene with `serial`, at the scene's device pixel ratio.
    void rendered(const QImage& image, quint64 serial);
    /// GL turned out unusable (context, version, shader or framebuffer problem); said once.
    void failed(const QString& reason);

private:
    struct Gl;

    /// Renders the newest submitted scene, if any, and emits rendered(); on the renderer's thread.
    void renderPending();
    /// The image of `scene`; null when GL failed. On the renderer's thread.
    QImage render(const SkeletonScene& scene);
    bool initialize();
    void fail(const QString& reason);

    QOffscreenSurface* m_surface;
    std::unique_ptr<Gl> m_gl; ///< created and destroyed on the renderer's thread
    bool m_failed = false;
    std::atomic<int> m_samples{-1};
    std::mutex m_pendingMutex;
    std::optional<SkeletonScene> m_pending; ///< guarded by m_pendingMutex
    bool m_scheduled = false;               ///< a renderPending() call is queued; guarded too
};

} // namespace motioncuts
