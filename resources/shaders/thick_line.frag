#version 330 core
// SPDX-License-Identifier: MIT
in vec3 g_colour;
out vec4 fragColour;
void main()
{
    fragColour = vec4(g_colour, 1.0);
}
