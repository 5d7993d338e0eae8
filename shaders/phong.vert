#version 450
// Phong shading, vertex stage: pass the camera-relative position and the transformed normal on
// (and in the phong_flat variant the draw's lighting inputs, flat); the fragment stage lights
// every pixel. The phong_vertex_specular variant (VKSHADE_VERTEX_SPECULAR) is the
// gouraud-specular-only-vertices mistake: it lights the specular term here, per vertex.
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;

layout(location = 0) out vec3 out_position;
layout(location = 1) out vec3 out_normal;
#ifdef VKSHADE_FLAT_LIGHTING
layout(location = 2) flat out vec4 out_lighting[kLightingVaryings];
#endif
#ifdef VKSHADE_VERTEX_SPECULAR
layout(location = 6) out vec3 out_specular;
#endif

void main() {
    vec4 p = draw.model * vec4(in_position, 1.0);
    out_position = p.xyz;
    out_normal = transform_normal(in_normal);
#ifdef VKSHADE_FLAT_LIGHTING
    out_lighting = pack_lighting(draw_light(), draw_material(), frame.view_pos);
#endif
#ifdef VKSHADE_VERTEX_SPECULAR
    out_specular = phong_terms(draw_material(), draw_light(), p.xyz, out_normal, frame.view_pos,
                               false, false, kSpecular);
#endif
    gl_Position = frame.view_proj * p;
}
