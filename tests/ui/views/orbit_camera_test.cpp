// SPDX-License-Identifier: MIT
#include "ui/views/orbit_camera.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec4.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using motioncuts::OrbitCamera;

TEST(OrbitCamera, ViewMatrixPutsTargetOnTheAxisAtTheDistance)
{
    OrbitCamera camera;
    camera.setTarget({1.0f, 2.0f, 3.0f});
    camera.setYawPitch(40.0f, 25.0f);
    camera.setDistance(5.0f);
    const glm::vec4 t = camera.viewMatrix() * glm::vec4(1.0f, 2.0f, 3.0f, 1.0f);
    EXPECT_NEAR(t.x, 0.0f, 1e-5f);
    EXPECT_NEAR(t.y, 0.0f, 1e-5f);
    EXPECT_NEAR(t.z, -5.0f, 1e-5f); // in front of the eye, looking down -Z
    EXPECT_NEAR(glm::length(camera.eye() - camera.target()), 5.0f, 1e-5f);
}

TEST(OrbitCamera, YawZeroLooksAlongMinusZAndPitchRaisesTheEye)
{
    OrbitCamera camera;
    camera.setTarget({0.0f, 0.0f, 0.0f});
    camera.setYawPitch(0.0f, 0.0f);
    camera.setDistance(2.0f);
    EXPECT_NEAR(camera.eye().x, 0.0f, 1e-6f);
    EXPECT_NEAR(camera.eye().y, 0.0f, 1e-6f);
    EXPECT_NEAR(camera.eye().z, 2.0f, 1e-6f);
    camera.setYawPitch(0.0f, 30.0f);
    EXPECT_NEAR(camera.eye().y, 1.0f, 1e-5f); // 2 sin 30
    // World up stays up on screen: a point above the target projects above the centre.
    const glm::vec4 above = camera.viewMatrix() * glm::vec4(0.0f, 1.0f, 0.0f, 1.0f);
    EXPECT_GT(above.y, 0.0f);
}

TEST(OrbitCamera, PitchIsClampedAndYawWraps)
{
    OrbitCamera camera;
    camera.setYawPitch(0.0f, 0.0f);
    camera.orbit(0.0f, 500.0f);
    EXPECT_FLOAT_EQ(camera.pitchDegrees(), OrbitCamera::kMaxPitchDegrees);
    camera.orbit(0.0f, -1000.0f);
    EXPECT_FLOAT_EQ(camera.pitchDegrees(), -OrbitCamera::kMaxPitchDegrees);
    camera.orbit(370.0f, 0.0f);
    EXPECT_NEAR(camera.yawDegrees(), 10.0f, 1e-4f);
    camera.orbit(-20.0f, 0.0f);
    EXPECT_NEAR(camera.yawDegrees(), 350.0f, 1e-4f);
    // At the pitch limit the view matrix is still finite (no lookAt singularity).
    camera.orbit(0.0f, 500.0f);
    const glm::mat4 v = camera.viewMatrix();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_TRUE(std::isfinite(v[c][r]));
}

TEST(OrbitCamera, ZoomIsClampedToTheDistanceLimits)
{
    OrbitCamera camera;
    camera.setDistanceLimits(0.5f, 10.0f);
    camera.setDistance(4.0f);
    camera.zoom(0.5f);
    EXPECT_FLOAT_EQ(camera.distance(), 2.0f);
    for (int k = 0; k < 20; ++k) camera.zoom(0.5f);
    EXPECT_FLOAT_EQ(camera.distance(), 0.5f);
    for (int k = 0; k < 20; ++k) camera.zoom(3.0f);
    EXPECT_FLOAT_EQ(camera.distance(), 10.0f);
    EXPECT_THROW(camera.zoom(0.0f), std::invalid_argument);
    EXPECT_THROW(camera.setDistanceLimits(2.0f, 1.0f), std::invalid_argument);
    camera.setDistanceLimits(1.0f, 3.0f); // re-clamps the current distance
    EXPECT_FLOAT_EQ(camera.distance(), 3.0f);
}

TEST(OrbitCamera, PanMovesTargetInTheViewPlane)
{
    OrbitCamera camera;
    camera.setTarget({0.0f, 1.0f, 0.0f});
    camera.setYawPitch(0.0f, 0.0f); // looking along -Z: screen right is +X
    camera.setDistance(3.0f);
    const glm::vec3 before = camera.target();
    camera.pan(0.25f, 0.0f);
    const glm::vec3 moved = camera.target() - before;
    EXPECT_LT(moved.x, 0.0f); // scene follows the mouse, so the target goes the other way
    EXPECT_NEAR(moved.y, 0.0f, 1e-5f);
    EXPECT_NEAR(moved.z, 0.0f, 1e-5f);
    EXPECT_FLOAT_EQ(camera.distance(), 3.0f);
}

TEST(OrbitCamera, FrameFitsTheSphere)
{
    OrbitCamera camera;
    camera.frame({2.0f, 1.0f, -1.0f}, 1.0f);
    EXPECT_EQ(camera.target(), glm::vec3(2.0f, 1.0f, -1.0f));
    // The sphere's silhouette half-angle must be inside the half field of view.
    const float halfAngle = std::asin(1.0f / camera.distance());
    EXPECT_LT(halfAngle, glm::radians(camera.fieldOfViewDegrees()) * 0.5f);
}
