# @brief ptf: PTF parameter blocks (std140, mirrored C++/GLSL), the GLSL PTF library, CPU reference.
# The volume-renderer issue fills this module; until then it exports its include folders only.
add_library(wifixr_ptf INTERFACE)
target_include_directories(wifixr_ptf INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(wifixr_ptf INTERFACE wifixr_common glm::glm)
