#version 330 core
// SPDX-License-Identifier: MIT
layout(location = 0) in vec3 a_position;
uniform mat4 u_viewProjection;
uniform float u_pointSize; // pixels
void main()
{
    gl_Position = u_viewProjection * vec4(a_position, 1.0);
    gl_PointSize = u_pointSize;
}
