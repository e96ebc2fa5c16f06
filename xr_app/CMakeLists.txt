# @brief xr_app: the `wifixr` executable. Command files (main.cpp, cmd_*.cpp) form the executable;
# the rest (OpenXR program, locomotion, headless rendering) is a library the tests link too.
file(GLOB_RECURSE XR_APP_ALL CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
set(XR_APP_COMMANDS ${XR_APP_ALL})
list(FILTER XR_APP_COMMANDS INCLUDE REGEX "/(main|cmd_[^/]*)\\.cpp$")
set(XR_APP_LOGIC ${XR_APP_ALL})
list(FILTER XR_APP_LOGIC EXCLUDE REGEX "/(main|cmd_[^/]*)\\.cpp$")

add_library(wifixr_app STATIC ${XR_APP_LOGIC})
target_link_libraries(wifixr_app PUBLIC wifixr_render wifixr_assets wifixr_ptf PkgConfig::OPENXR CLI11::CLI11 PRIVATE wifixr_options nlohmann_json::nlohmann_json)
target_include_directories(wifixr_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)

add_executable(wifixr ${XR_APP_COMMANDS})
target_link_libraries(wifixr PRIVATE wifixr_options wifixr_app CLI11::CLI11)
# Every command file includes CLI11 (through command.hpp) and most nlohmann::json: both
# header-only and slow to parse (~10 s and ~5 s of CPU per file), so they are precompiled once.
target_precompile_headers(wifixr PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp>)
