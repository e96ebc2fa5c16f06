# @brief simulator: our OpenXR runtime (shared library + manifest). Links no other wifixr module.
#
# Output: build/simulator/libwifixr_simulator.so and build/simulator/wifixr_simulator.json (the
# manifest, with a library_path relative to itself). Point the Khronos loader at it with
#   XR_RUNTIME_JSON=<build>/simulator/wifixr_simulator.json
find_package(X11 REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)

file(GLOB_RECURSE SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(wifixr_simulator SHARED ${SIM_SOURCES})
target_link_libraries(wifixr_simulator PRIVATE wifixr_options wifixr_common Vulkan::Vulkan X11::X11 PNG::PNG nlohmann_json::nlohmann_json
                      Threads::Threads)
# OpenXR headers only: the runtime must not link the loader.
target_include_directories(wifixr_simulator PRIVATE ${OPENXR_INCLUDE_DIRS} ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(wifixr_simulator PRIVATE XR_NO_PROTOTYPES XR_USE_GRAPHICS_API_VULKAN XR_USE_TIMESPEC)
set_target_properties(wifixr_simulator PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
target_link_options(wifixr_simulator PRIVATE
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map -Wl,--no-undefined)

# The interaction profile table: one data file, embedded as a generated header (re-run on change).
set(SIM_PROFILES_JSON ${CMAKE_CURRENT_SOURCE_DIR}/data/interaction_profiles.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SIM_PROFILES_JSON})
file(READ ${SIM_PROFILES_JSON} SIM_PROFILES_JSON_TEXT)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/data/interaction_profiles_data.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/interaction_profiles_data.hpp @ONLY)
set(WIFIXR_SIMULATOR_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated CACHE INTERNAL
    "generated headers of the simulator (interaction profile table)")
target_include_directories(wifixr_simulator PRIVATE ${WIFIXR_SIMULATOR_GENERATED_DIR})

# The manifest sits next to the library; library_path is relative to the manifest's folder.
set(SIM_LIBRARY_NAME "$<TARGET_FILE_NAME:wifixr_simulator>")
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/wifixr_simulator.json.in _manifest)
string(CONFIGURE "${_manifest}" _manifest @ONLY)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/wifixr_simulator.json CONTENT "${_manifest}")
set(WIFIXR_SIMULATOR_MANIFEST ${CMAKE_CURRENT_BINARY_DIR}/wifixr_simulator.json CACHE INTERNAL
    "OpenXR runtime manifest of the simulator")
