#version 450
// Gouraud shading's probe variant, vertex stage (`vkshade probe`): what gouraud.vert computes,
// split into its terms (each before the object colour, front and back), plus the position and
// normal, for the rasteriser to interpolate; gouraud_probe.frag writes one of them.
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"

// The flat variant (VKSHADE_FLAT_SHADING, gouraud_flat_probe): the terms as flat varyings, the
// provoking vertex's per triangle, as gouraud_flat lights.
#ifdef VKSHADE_FLAT_SHADING
#define VKSHADE_TERMS_INTERPOLATION flat
#else
#define VKSHADE_TERMS_INTERPOLATION
#endif

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;

layout(location = 0) out vec3 out_position;
layout(location = 1) out vec3 out_normal;
layout(location = 2) VKSHADE_TERMS_INTERPOLATION out vec3 out_terms[3];       // ambient, diffuse, specular
layout(location = 5) VKSHADE_TERMS_INTERPOLATION out vec3 out_back_terms[3];  // lit with the flipped normal (two-sided)

void main() {
    vec4 p = draw.model * vec4(in_position, 1.0);
    vec3 n = transform_normal(in_normal);
    Light light = draw_light();
    Material m = draw_material();
    out_position = p.xyz;
    out_normal = n;
    out_terms[0] = phong_terms(m, light, p.xyz, n, frame.view_pos, kAmbient, false, false);
    out_terms[1] = phong_terms(m, light, p.xyz, n, frame.view_pos, false, kDiffuse, false);
    out_terms[2] = phong_terms(m, light, p.xyz, n, frame.view_pos, false, false, kSpecular);
    out_back_terms[0] = phong_terms(m, light, p.xyz, -n, frame.view_pos, kAmbient, false, false);
    out_back_terms[1] = phong_terms(m, light, p.xyz, -n, frame.view_pos, false, kDiffuse, false);
    out_back_terms[2] = phong_terms(m, light, p.xyz, -n, frame.view_pos, false, false, kSpecular);
    gl_Position = frame.view_proj * p;
}
