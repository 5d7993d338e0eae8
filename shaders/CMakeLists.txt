# Every shader includes lighting.glsl; the depfile from glslangValidator tracks that.
vkshade_add_shaders(TARGET vkshade_shaders SOURCES
  phong.vert phong.frag
  gouraud.vert gouraud.frag
  lamp.vert lamp.frag
  # Phong with the lighting inputs as flat varyings (lighting.glsl, VKSHADE_FLAT_LIGHTING)
  VARIANTS phong_flat.vert:phong.vert:VKSHADE_FLAT_LIGHTING
           phong_flat.frag:phong.frag:VKSHADE_FLAT_LIGHTING)
