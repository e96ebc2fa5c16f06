# @brief Survey ingest, networks, bake, layers file, GeoTIFF export and survey simulator tests.
file(GLOB SURVEY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
list(FILTER SURVEY_TEST_SOURCES EXCLUDE REGEX "/test_bake_evaluation\\.cpp$")
list(FILTER SURVEY_TEST_SOURCES EXCLUDE REGEX "/test_cli\\.cpp$")
wifixr_test(survey_tests
  SOURCES ${SURVEY_TEST_SOURCES}
  LIBS wifixr_assets nlohmann_json::nlohmann_json
  LABELS unit)
# The hold-out evaluation on a realistic simulated survey: optimised builds only (label eval).
wifixr_test(survey_eval_tests
  SOURCES test_bake_evaluation.cpp
  LIBS wifixr_assets
  LABELS eval)

# libFuzzer target for the CSV + WiGLE readers: clang only (configure with CXX=clang++ and
# -DWIFIXR_SANITIZE=ON; scripts/fuzz.sh does it). Label `fuzz`: runs WIFIXR_FUZZ_SECONDS (set in
# tests/fuzz, default 10), like the other parsers' targets there.
# The reader sources are compiled into the target itself (not linked from wifixr_assets) so that
# libFuzzer's coverage instrumentation sees inside them, and so CI builds a handful of files
# instead of the whole assets library.
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  file(GLOB FUZZ_READER_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/src/csv/*.cpp)
  list(APPEND FUZZ_READER_SOURCES
    ${PROJECT_SOURCE_DIR}/assets/src/survey/wigle_reader.cpp
    ${PROJECT_SOURCE_DIR}/assets/src/survey/networks.cpp
    ${PROJECT_SOURCE_DIR}/assets/src/survey/sample.cpp)
  add_executable(fuzz_wigle_reader fuzz_wigle_reader.cpp ${FUZZ_READER_SOURCES})
  target_include_directories(fuzz_wigle_reader PRIVATE ${PROJECT_SOURCE_DIR}/assets/include
                                                       ${PROJECT_SOURCE_DIR}/assets/src)
  target_link_libraries(fuzz_wigle_reader PRIVATE wifixr_options wifixr_common glm::glm)
  target_compile_options(fuzz_wigle_reader PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_wigle_reader PRIVATE -fsanitize=fuzzer)
  set(WIFIXR_FUZZ_SECONDS 10 CACHE STRING "Seconds each fuzz test runs")
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz-corpus)
  add_test(NAME fuzz_wigle_reader
    COMMAND fuzz_wigle_reader -max_total_time=${WIFIXR_FUZZ_SECONDS} -max_len=8192 -timeout=10
            ${CMAKE_BINARY_DIR}/fuzz-corpus ${CMAKE_SOURCE_DIR}/tests/data/survey)
  set_tests_properties(fuzz_wigle_reader PROPERTIES LABELS fuzz TIMEOUT 600)
endif()

# The survey commands through the real `wifixr` executable (label cli: the optimised suite; the
# sanitizer build compiles only unit tests, and would otherwise have to build every command file
# for these alone — about a minute of CI).
wifixr_test(survey_cli_tests
  SOURCES test_cli.cpp
  LIBS wifixr_assets nlohmann_json::nlohmann_json
  LABELS cli)
target_compile_definitions(survey_cli_tests PRIVATE WIFIXR_CLI="$<TARGET_FILE:wifixr>")
add_dependencies(survey_cli_tests wifixr)
