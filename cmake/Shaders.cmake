# Offline GLSL → SPIR-V with glslangValidator, checked by spirv-val, embedded as uint32_t words.
#
# vkshade_add_shaders(TARGET <name> SOURCES <file.vert|file.frag>... [VARIANTS <out>:<src>:<MACRO>...])
# makes an INTERFACE library whose include directory holds shaders/<file>.<stage>.h, each defining
#   static const uint32_t k<File><Stage>[] = { ... };   (glslangValidator --vn)
# A variant compiles <src> again with -D<MACRO> under the name <out> (phong_flat.frag:phong.frag:
# VKSHADE_FLAT_LIGHTING gives kPhongFlatFrag). glslangValidator writes a depfile, so editing an
# #included file (lighting.glsl) rebuilds every shader that includes it. No .spv is read at run
# time.
function(_vkshade_compile_shader name src define out_dir headers_var)
  string(REPLACE "." "_" ident "${name}")             # phong_frag
  string(MAKE_C_IDENTIFIER "${ident}" ident)
  # kPhongFrag: CamelCase the identifier.
  string(REPLACE "_" ";" parts "${ident}")
  set(var "k")
  foreach(part IN LISTS parts)
    string(SUBSTRING "${part}" 0 1 first)
    string(TOUPPER "${first}" first)
    string(SUBSTRING "${part}" 1 -1 rest)
    string(APPEND var "${first}${rest}")
  endforeach()
  set(spv "${out_dir}/${name}.spv")
  set(header "${out_dir}/${name}.h")
  set(abs_src "${CMAKE_CURRENT_SOURCE_DIR}/${src}")
  set(defines "")
  if(define)
    set(defines "-D${define}")
  endif()
  add_custom_command(
    OUTPUT "${spv}" "${header}"
    COMMAND "${GLSLANG_VALIDATOR}" --target-env vulkan1.0 -Os --quiet ${defines}
            --depfile "${spv}.d" -o "${spv}" "${abs_src}"
    COMMAND "${SPIRV_VAL}" --target-env vulkan1.0 "${spv}"
    COMMAND "${GLSLANG_VALIDATOR}" --target-env vulkan1.0 -Os --quiet ${defines}
            --vn "${var}" -o "${header}" "${abs_src}"
    MAIN_DEPENDENCY "${abs_src}"
    DEPFILE "${spv}.d"
    COMMENT "glslang + spirv-val: ${name}"
    VERBATIM)
  set(${headers_var} ${${headers_var}} "${header}" PARENT_SCOPE)
endfunction()

function(vkshade_add_shaders)
  cmake_parse_arguments(ARG "" "TARGET" "SOURCES;VARIANTS" ${ARGN})
  set(out_dir "${CMAKE_CURRENT_BINARY_DIR}/include/shaders")
  file(MAKE_DIRECTORY "${out_dir}")
  set(headers "")
  foreach(src IN LISTS ARG_SOURCES)
    get_filename_component(name "${src}" NAME)          # phong.frag
    _vkshade_compile_shader("${name}" "${src}" "" "${out_dir}" headers)
  endforeach()
  foreach(variant IN LISTS ARG_VARIANTS)
    string(REPLACE ":" ";" fields "${variant}")
    list(LENGTH fields n)
    if(NOT n EQUAL 3)
      message(FATAL_ERROR "vkshade_add_shaders: VARIANTS entry '${variant}' is not out:src:MACRO")
    endif()
    list(GET fields 0 name)
    list(GET fields 1 src)
    list(GET fields 2 define)
    _vkshade_compile_shader("${name}" "${src}" "${define}" "${out_dir}" headers)
  endforeach()
  add_custom_target(${ARG_TARGET}_compile DEPENDS ${headers})
  add_library(${ARG_TARGET} INTERFACE)
  target_include_directories(${ARG_TARGET} INTERFACE "${CMAKE_CURRENT_BINARY_DIR}/include")
  add_dependencies(${ARG_TARGET} ${ARG_TARGET}_compile)
endfunction()
