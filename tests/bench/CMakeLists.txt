# @brief Benchmarks: separate executables that print figures and write JSON (never run by ctest).
add_executable(bench_survey bench_survey.cpp)
target_link_libraries(bench_survey PRIVATE wifixr_options wifixr_assets)
