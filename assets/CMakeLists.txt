# @brief assets: file formats in and out, geodesy, the bake, the synthetic campus.
file(GLOB_RECURSE ASSETS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(wifixr_assets STATIC ${ASSETS_SOURCES})
wifixr_module(wifixr_assets)
target_include_directories(wifixr_assets PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(wifixr_assets
  PUBLIC wifixr_common glm::glm
  PRIVATE PkgConfig::GEOGRAPHICLIB PkgConfig::STB TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json EXPAT::EXPAT)
# GeoTIFF export (assets/export): libtiff + libgeotiff from Debian.
pkg_check_modules(TIFF REQUIRED IMPORTED_TARGET libtiff-4)
find_library(GEOTIFF_LIBRARY geotiff REQUIRED)
find_path(GEOTIFF_INCLUDE_DIR geotiff/geotiff.h REQUIRED)
target_include_directories(wifixr_assets SYSTEM PRIVATE ${GEOTIFF_INCLUDE_DIR}/geotiff)
target_link_libraries(wifixr_assets PRIVATE PkgConfig::TIFF ${GEOTIFF_LIBRARY})
target_link_libraries(wifixr_assets PRIVATE Eigen3::Eigen)
# The report page's HTML skeleton, embedded at build time (assets/report_page.hpp).
wifixr_embed_header(TARGET wifixr_assets FILE ${CMAKE_CURRENT_SOURCE_DIR}/src/analysis/report_page.html
                    HEADER assets/report_page.hpp SYMBOL kReportPageTemplate NAMESPACE wifixr::assets)
