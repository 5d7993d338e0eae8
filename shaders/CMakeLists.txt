# Every shader but overlay.* includes lighting.glsl; glslangValidator's depfile tracks that.
vkshade_add_shaders(TARGET vkshade_shaders SOURCES
  phong.vert phong.frag
  gouraud.vert gouraud.frag
  lamp.vert lamp.frag
  # `vkshade probe`: the fragment's inputs instead of its colour (probe.glsl)
  phong_probe.frag gouraud_probe.vert gouraud_probe.frag
  # the wireframe and normals overlays (engine/rendering/overlay_renderer.h)
  overlay.vert overlay.frag
  # Phong with the lighting inputs as flat varyings (lighting.glsl, VKSHADE_FLAT_LIGHTING)
  VARIANTS phong_flat.vert:phong.vert:VKSHADE_FLAT_LIGHTING
           phong_flat.frag:phong.frag:VKSHADE_FLAT_LIGHTING
  # Phong with the specular term per vertex: the gouraud-specular-only-vertices mistake
  # (mistakes.glsl), which needs one more varying
           phong_vertex_specular.vert:phong.vert:VKSHADE_VERTEX_SPECULAR
           phong_vertex_specular.frag:phong.frag:VKSHADE_VERTEX_SPECULAR
  # Flat shading: Gouraud's vertex colours as flat varyings, the provoking vertex's per triangle
           gouraud_flat.vert:gouraud.vert:VKSHADE_FLAT_SHADING
           gouraud_flat.frag:gouraud.frag:VKSHADE_FLAT_SHADING
  # Flat shading's probe variant (probe.glsl): the provoking vertex's terms
           gouraud_flat_probe.vert:gouraud_probe.vert:VKSHADE_FLAT_SHADING
           gouraud_flat_probe.frag:gouraud_probe.frag:VKSHADE_FLAT_SHADING)
