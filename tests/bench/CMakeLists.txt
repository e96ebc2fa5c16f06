# @brief Benchmarks: built with the tests, never run by ctest. Each prints figures and writes JSON.
add_executable(bench_scene_passes bench_scene_passes.cpp)
target_link_libraries(bench_scene_passes PRIVATE wifixr_options wifixr_render wifixr_assets)
add_executable(bench_volume bench_volume.cpp)
target_link_libraries(bench_volume PRIVATE wifixr_options wifixr_render wifixr_assets wifixr_volume_support)
