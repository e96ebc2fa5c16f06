# @brief Benchmarks: executables that print figures and write JSON; never run by ctest.
add_executable(bench_scene_passes bench_scene_passes.cpp)
target_link_libraries(bench_scene_passes PRIVATE wifixr_options wifixr_render wifixr_assets)
add_executable(bench_volume bench_volume.cpp)
target_link_libraries(bench_volume PRIVATE wifixr_options wifixr_render wifixr_assets wifixr_volume_support)
add_executable(bench_import bench_import.cpp)
target_link_libraries(bench_import PRIVATE wifixr_options wifixr_assets nlohmann_json::nlohmann_json)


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
