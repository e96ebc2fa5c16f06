# @brief ptf: PTF parameter blocks (std140, mirrored C++/GLSL), the GLSL PTF library, CPU reference,
# and the run-time user PTF compiler (glslang library) with its live-reloading library.
file(GLOB_RECURSE PTF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(wifixr_ptf STATIC ${PTF_SOURCES})
wifixr_module(wifixr_ptf)
target_link_libraries(wifixr_ptf PUBLIC wifixr_common glm::glm PRIVATE nlohmann_json::nlohmann_json
  glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)
# GLSL library folder: shaders of other modules add it to their include path.
set(WIFIXR_PTF_GLSL_DIR ${CMAKE_CURRENT_SOURCE_DIR}/glsl CACHE INTERNAL "ptf GLSL include folder")
# The same GLSL as strings, for splicing user PTFs at run time.
wifixr_embed_text(TARGET wifixr_ptf SYMBOL ptf_glsl
  FILES ${CMAKE_CURRENT_SOURCE_DIR}/glsl/ptf.glsl ${CMAKE_CURRENT_SOURCE_DIR}/glsl/ptf_params.glsl)
# Debian's glslang is built without RTTI: UBSan's vptr check would need its typeinfo.
if(WIFIXR_SANITIZE)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/ptf_compiler.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
