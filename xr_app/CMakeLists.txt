# @brief xr_app: the `wifixr` executable (CLI subcommands; OpenXR lifecycle in a later issue).
file(GLOB_RECURSE XR_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_executable(wifixr ${XR_APP_SOURCES})
target_link_libraries(wifixr PRIVATE wifixr_options wifixr_render wifixr_assets wifixr_ptf CLI11::CLI11)
target_link_libraries(wifixr PRIVATE PkgConfig::OPENXR)
target_include_directories(wifixr PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
