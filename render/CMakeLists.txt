# @brief render: Vulkan device use, passes, pipelines, GPU resources, offscreen targets, readback.
file(GLOB_RECURSE RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(wifixr_render STATIC ${RENDER_SOURCES})
wifixr_module(wifixr_render)
target_link_libraries(wifixr_render PUBLIC wifixr_common wifixr_ptf wifixr_assets Vulkan::Vulkan glm::glm wifixr_imgui)
file(GLOB RENDER_SHADERS CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.comp)
wifixr_add_shaders(TARGET wifixr_render NAMESPACE spv SOURCES ${RENDER_SHADERS}
  INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/include ${WIFIXR_PTF_GLSL_DIR})
# The volume fragment shader as text, for splicing user PTFs at run time (render::volume_ptf_host).
wifixr_embed_text(TARGET wifixr_render SYMBOL volume_glsl
  FILES ${CMAKE_CURRENT_SOURCE_DIR}/shaders/volume.frag ${CMAKE_CURRENT_SOURCE_DIR}/shaders/include/volume_march.glsl
        ${CMAKE_CURRENT_SOURCE_DIR}/shaders/include/volume_marked.glsl)
