// SPDX-License-Identifier: MIT
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace motioncuts {

/// A turntable camera around a target point, world Y up, lengths in metres, angles in
/// degrees. Yaw turns about +Y (yaw 0 looks along -Z, i.e. the eye sits on +Z of the target);
/// pitch lifts the eye above the target's horizontal plane and is clamped to
/// [-maxPitch, maxPitch] so the view never flips over the pole. Distance is clamped to
/// [minDistance, maxDistance]. Pure maths: no OpenGL needed.
class OrbitCamera {
public:
    static constexpr float kMaxPitchDegrees = 89.0f;

    OrbitCamera();

    glm::vec3 target() const { return m_target; }
    float yawDegrees() const { return m_yaw; }
    float pitchDegrees() const { return m_pitch; }
    float distance() const { return m_distance; }
    float minDistance() const { return m_minDistance; }
    float maxDistance() const { return m_maxDistance; }
    float fieldOfViewDegrees() const { return m_fovY; } ///< vertical

    void setTarget(const glm::vec3& target) { m_target = target; }
    void setYawPitch(float yawDegrees, float pitchDegrees); ///< pitch clamped, yaw wrapped to [0, 360)
    void setDistance(float metres);                         ///< clamped
    /// Throws std::invalid_argument unless 0 < minMetres <= maxMetres; re-clamps distance.
    void setDistanceLimits(float minMetres, float maxMetres);

    /// Turn by the given angles (degrees); pitch stays within limits.
    void orbit(float deltaYawDegrees, float deltaPitchDegrees);
    /// Move toward (factor < 1) or away from (factor > 1) the target; factor must be > 0.
    void zoom(float factor);
    /// Slide target and eye in the view plane by a fraction of the visible height at the
    /// target (dx right, dy up): (0.5, 0) moves by half the view's height.
    void pan(float dxViewHeights, float dyViewHeights);
    /// Looks at `centre` from a distance that fits a sphere of `radius` metres in the view.
    void frame(const glm::vec3& centre, float radius);

    /// Eye position in world coordinates.
    glm::vec3 eye() const;
    /// World-to-camera matrix (right-handed, looking down -Z in camera space).
    glm::mat4 viewMatrix() const;
    /// Perspective projection for a viewport of `aspect` = width / height.
    glm::mat4 projectionMatrix(float aspect) const;

private:
    glm::vec3 m_target{0.0f, 0.9f, 0.0f};
    float m_yaw = 30.0f;
    float m_pitch = 15.0f;
    float m_distance = 4.0f;
    float m_minDistance = 0.2f;
    float m_maxDistance = 200.0f;
    float m_fovY = 45.0f;
};

} // namespace motioncuts
