# Every shader includes lighting.glsl; the depfile from glslangValidator tracks that.
vkshade_add_shaders(TARGET vkshade_shaders SOURCES
  phong.vert phong.frag
  gouraud.vert gouraud.frag
  lamp.vert lamp.frag)
