// SPDX-License-Identifier: MIT
#include "ui/views/orbit_camera.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace motioncuts {

OrbitCamera::OrbitCamera() = default;

void OrbitCamera::setYawPitch(float yawDegrees, float pitchDegrees)
{
    float yaw = std::fmod(yawDegrees, 360.0f);
    if (yaw < 0.0f) yaw += 360.0f;
    m_yaw = yaw;
    m_pitch = std::clamp(pitchDegrees, -kMaxPitchDegrees, kMaxPitchDegrees);
}

void OrbitCamera::setDistance(float metres)
{
    m_distance = std::clamp(metres, m_minDistance, m_maxDistance);
}

void OrbitCamera::setDistanceLimits(float minMetres, float maxMetres)
{
    if (!(minMetres > 0.0f) || !(maxMetres >= minMetres))
        throw std::invalid_argument("OrbitCamera: distance limits need 0 < min <= max");
    m_minDistance = minMetres;
    m_maxDistance = maxMetres;
    setDistance(m_distance);
}

void OrbitCamera::orbit(float deltaYawDegrees, float deltaPitchDegrees)
{
    setYawPitch(m_yaw + deltaYawDegrees, m_pitch + deltaPitchDegrees);
}

void OrbitCamera::zoom(float factor)
{
    if (!(factor > 0.0f)) throw std::invalid_argument("OrbitCamera::zoom: factor must be > 0");
    setDistance(m_distance * factor);
}

void OrbitCamera::pan(float dxViewHeights, float dyViewHeights)
{
    const glm::vec3 forward = glm::normalize(m_target - eye());
    const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0.0f, 1.0f, 0.0f)));
    const glm::vec3 up = glm::cross(right, forward);
    const float viewHeight = 2.0f * m_distance * std::tan(glm::radians(m_fovY) * 0.5f);
    // Dragging right moves the scene right, i.e. the target left.
    m_target -= (right * dxViewHeights + up * dyViewHeights) * viewHeight;
}

void OrbitCamera::frame(const glm::vec3& centre, float radius)
{
    m_target = centre;
    const float halfFov = glm::radians(m_fovY) * 0.5f;
    setDistance(std::max(radius, 0.01f) / std::sin(halfFov) * 1.1f);
}

glm::vec3 OrbitCamera::eye() const
{
    const float yaw = glm::radians(m_yaw);
    const float pitch = glm::radians(m_pitch);
    const glm::vec3 offset(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
    return m_target + offset * m_distance;
}

glm::mat4 OrbitCamera::viewMatrix() const
{
    return glm::lookAt(eye(), m_target, glm::vec3(0.0f, 1.0f, 0.0f));
}

glm::mat4 OrbitCamera::projectionMatrix(float aspect) const
{
    const float a = aspect > 0.0f ? aspect : 1.0f;
    // Near/far follow the distance so zooming far out or close in keeps depth precision.
    const float nearPlane = std::max(0.01f, m_distance * 0.01f);
    const float farPlane = m_distance * 20.0f + 50.0f;
    return glm::perspective(glm::radians(m_fovY), a, nearPlane, farPlane);
}

} // namespace motioncuts
