# @brief Build-time shader compilation: GLSL -> SPIR-V as a generated C++ header (uint32_t array).
#
# wifixr_add_shaders(TARGET target NAMESPACE ns SOURCES a.vert b.frag INCLUDE_DIRS dir...)
# Each source `name.stage` becomes `<ns>_<name>_<stage>` (a `uint32_t[]`) in
# `${CMAKE_CURRENT_BINARY_DIR}/shaders/<name>_<stage>.spv.h`, added to the target's include path.
set(WIFIXR_SHADER_TARGET_ENV vulkan1.1)
function(wifixr_add_shaders)
  cmake_parse_arguments(ARG "" "TARGET;NAMESPACE" "SOURCES;INCLUDE_DIRS" ${ARGN})
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/shaders)
  file(MAKE_DIRECTORY ${out_dir})
  set(headers)
  set(inc_flags)
  set(deps)
  foreach(dir ${ARG_INCLUDE_DIRS})
    list(APPEND inc_flags -I${dir})
    file(GLOB_RECURSE inc_files ${dir}/*.glsl)
    list(APPEND deps ${inc_files})
  endforeach()
  foreach(src ${ARG_SOURCES})
    get_filename_component(abs ${src} ABSOLUTE)
    get_filename_component(name ${src} NAME_WE)
    get_filename_component(ext ${src} LAST_EXT)
    string(SUBSTRING ${ext} 1 -1 stage)
    set(var ${ARG_NAMESPACE}_${name}_${stage})
    set(hdr ${out_dir}/${name}_${stage}.spv.h)
    add_custom_command(
      OUTPUT ${hdr}
      COMMAND ${GLSLANG_VALIDATOR} --target-env ${WIFIXR_SHADER_TARGET_ENV} -V ${inc_flags}
              --vn ${var} -o ${hdr} ${abs}
      DEPENDS ${abs} ${deps}
      COMMENT "glslang ${name}.${stage}"
      VERBATIM)
    list(APPEND headers ${hdr})
  endforeach()
  target_sources(${ARG_TARGET} PRIVATE ${headers})
  target_include_directories(${ARG_TARGET} PRIVATE ${out_dir})
endfunction()
