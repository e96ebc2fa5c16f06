# @brief ptf: PTF parameter blocks (std140, mirrored C++/GLSL), the GLSL PTF library, CPU reference.
file(GLOB_RECURSE PTF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(wifixr_ptf STATIC ${PTF_SOURCES})
wifixr_module(wifixr_ptf)
target_link_libraries(wifixr_ptf PUBLIC wifixr_common glm::glm PRIVATE nlohmann_json::nlohmann_json)
# GLSL library folder: shaders of other modules add it to their include path.
set(WIFIXR_PTF_GLSL_DIR ${CMAKE_CURRENT_SOURCE_DIR}/glsl CACHE INTERNAL "ptf GLSL include folder")
