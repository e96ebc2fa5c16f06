# @brief Benchmarks: executables that print figures and write JSON; never run by ctest (one smoke
# test, bench_walkthrough_smoke, checks only that bench_walkthrough runs and writes its JSON).
add_executable(bench_scene_passes bench_scene_passes.cpp)
target_link_libraries(bench_scene_passes PRIVATE wifixr_options wifixr_render wifixr_assets)
add_executable(bench_volume bench_volume.cpp)
target_link_libraries(bench_volume PRIVATE wifixr_options wifixr_render wifixr_assets wifixr_volume_support)
add_executable(bench_import bench_import.cpp)
target_link_libraries(bench_import PRIVATE wifixr_options wifixr_assets nlohmann_json::nlohmann_json)
# The A/B of the .osm reader (scripts/bench-osm-ab.sh): bench_import linked with another
# version's assets/src/import/osm_xml.cpp, whose read_osm_xml/parse_osm_xml take the place of the
# library's (an executable's own objects come before the archive). Only built when asked for.
set(WIFIXR_BENCH_OSM_XML_BASE "" CACHE FILEPATH "osm_xml.cpp of the version bench_import_osm_base measures")
if(WIFIXR_BENCH_OSM_XML_BASE)
  add_executable(bench_import_osm_base EXCLUDE_FROM_ALL bench_import.cpp ${WIFIXR_BENCH_OSM_XML_BASE})
  target_include_directories(bench_import_osm_base PRIVATE ${PROJECT_SOURCE_DIR}/assets/src)
  target_link_libraries(bench_import_osm_base PRIVATE wifixr_options wifixr_assets nlohmann_json::nlohmann_json
                                                      EXPAT::EXPAT)
endif()


if(TARGET wifixr_sim_client)
  add_executable(bench_sim_frame_overhead sim_frame_overhead.cpp)
  target_link_libraries(bench_sim_frame_overhead PRIVATE wifixr_options wifixr_sim_client)
  target_compile_definitions(bench_sim_frame_overhead PRIVATE WIFIXR_BENCH_OUTPUT_DIR="${CMAKE_BINARY_DIR}/bench-output")
endif()

add_executable(bench_survey bench_survey.cpp)
target_link_libraries(bench_survey PRIVATE wifixr_options wifixr_assets)

add_executable(bench_stereo bench_stereo.cpp)
target_link_libraries(bench_stereo PRIVATE wifixr_options wifixr_app)
target_compile_definitions(bench_stereo PRIVATE WIFIXR_EXE="$<TARGET_FILE:wifixr>")
add_dependencies(bench_stereo wifixr)

# The real walkthrough on the simulator along two scripted paths (tests/bench/paths/), volume on/off.
add_executable(bench_walkthrough bench_walkthrough.cpp)
target_link_libraries(bench_walkthrough PRIVATE wifixr_options wifixr_app nlohmann_json::nlohmann_json)
target_compile_definitions(bench_walkthrough PRIVATE WIFIXR_EXE="$<TARGET_FILE:wifixr>"
  WIFIXR_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(bench_walkthrough wifixr)

add_executable(bench_ptf bench_ptf.cpp)
target_link_libraries(bench_ptf PRIVATE wifixr_options wifixr_render wifixr_assets)
target_compile_definitions(bench_ptf PRIVATE WIFIXR_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_executable(bench_ptf_reload bench_ptf_reload.cpp)
target_link_libraries(bench_ptf_reload PRIVATE wifixr_options wifixr_render)
target_compile_definitions(bench_ptf_reload PRIVATE WIFIXR_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(bench_analysis bench_analysis.cpp)
target_link_libraries(bench_analysis PRIVATE wifixr_options wifixr_assets wifixr_app)

add_executable(bench_planner_stall bench_planner_stall.cpp)
target_link_libraries(bench_planner_stall PRIVATE wifixr_options wifixr_assets wifixr_app)

# bench_walkthrough runs and writes JSON of its documented shape (tiny eyes, a few frames; no
# timing is checked).
if(TARGET wifixr_simulator)
  wifixr_test(bench_walkthrough_smoke ONE_PROCESS
    SOURCES bench_walkthrough_smoke.cpp
    LIBS nlohmann_json::nlohmann_json
    LABELS xr)
  add_dependencies(bench_walkthrough_smoke bench_walkthrough wifixr wifixr_simulator)
  target_compile_definitions(bench_walkthrough_smoke PRIVATE BENCH_EXE="$<TARGET_FILE:bench_walkthrough>"
    WIFIXR_EXE="$<TARGET_FILE:wifixr>" WIFIXR_SIMULATOR_MANIFEST="${WIFIXR_SIMULATOR_MANIFEST}")
endif()
