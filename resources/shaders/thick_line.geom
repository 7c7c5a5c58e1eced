#version 330 core
// SPDX-License-Identifier: MIT
// Core profile only guarantees 1-pixel lines, so bones become screen-aligned quads
// u_width pixels wide; the far side is slightly darkened to hint at the bone's roundness.
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 u_viewport;   // pixels
uniform float u_width;     // pixels
in vec3 v_colour[];
out vec3 g_colour;
void main()
{
    vec4 p0 = gl_in[0].gl_Position;
    vec4 p1 = gl_in[1].gl_Position;
    if (p0.w <= 0.0 || p1.w <= 0.0) return; // behind the eye: skip rather than flip
    vec2 halfViewport = 0.5 * u_viewport;
    vec2 s0 = p0.xy / p0.w * halfViewport;
    vec2 s1 = p1.xy / p1.w * halfViewport;
    vec2 d = s1 - s0;
    if (dot(d, d) < 1e-6) d = vec2(1.0, 0.0);
    vec2 offset = normalize(vec2(-d.y, d.x)) * (0.5 * u_width) / halfViewport;
    g_colour = v_colour[0];
    gl_Position = vec4(p0.xy + offset * p0.w, p0.zw);
    EmitVertex();
    g_colour = v_colour[0] * 0.7;
    gl_Position = vec4(p0.xy - offset * p0.w, p0.zw);
    EmitVertex();
    g_colour = v_colour[1];
    gl_Position = vec4(p1.xy + offset * p1.w, p1.zw);
    EmitVertex();
    g_colour = v_colour[1] * 0.7;
    gl_Position = vec4(p1.xy - offset * p1.w, p1.zw);
    EmitVertex();
    EndPrimitive();
}
