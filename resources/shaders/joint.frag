#version 330 core
// SPDX-License-Identifier: MIT
// Round joints with a dark rim, from square point sprites.
uniform vec3 u_colour;
out vec4 fragColour;
void main()
{
    vec2 p = gl_PointCoord * 2.0 - 1.0;
    float r2 = dot(p, p);
    if (r2 > 1.0) discard;
    fragColour = vec4(r2 > 0.55 ? u_colour * 0.35 : u_colour, 1.0);
}
