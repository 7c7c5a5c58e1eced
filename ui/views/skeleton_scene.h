// SPDX-License-Identifier: MIT
#pragma once

#include <QSize>
#include <QtGlobal>

#include <glm/mat4x4.hpp>

#include <memory>
#include <vector>

namespace motioncuts {

/// One frame of the skeleton view as SkeletonRenderer draws it: everything the GL thread
/// needs, copied from the widget's state on the GUI thread (a few KB: one pose, not the clip).
struct SkeletonScene {
    QSize pixels;        ///< the image to render, in device pixels
    qreal devicePixelRatio = 1.0;
    glm::mat4 viewProjection{1.0f};
    /// Ground grid lines: x y z r g b per vertex. Shared, so an unchanged grid is not uploaded again.
    std::shared_ptr<const std::vector<float>> grid;
    std::vector<float> bones;  ///< bone lines: x y z r g b per vertex, two vertices per bone
    std::vector<float> joints; ///< joint points: x y z per joint
    /// Increases with every scene the widget hands over: an image older than the one shown is dropped.
    quint64 serial = 0;
};

} // namespace motioncuts
