# @brief assets: file formats in and out, geodesy, the bake, the synthetic campus.
file(GLOB_RECURSE ASSETS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(wifixr_assets STATIC ${ASSETS_SOURCES})
wifixr_module(wifixr_assets)
target_include_directories(wifixr_assets PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(wifixr_assets
  PUBLIC wifixr_common glm::glm
  PRIVATE PkgConfig::GEOGRAPHICLIB PkgConfig::STB TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
if(TARGET Eigen3::Eigen)
  target_link_libraries(wifixr_assets PRIVATE Eigen3::Eigen)
endif()
