# @brief libFuzzer targets for every parser of user files (issue 22): clang only (scripts/fuzz.sh
# configures build-fuzz with clang, ASan and UBSan). Label `fuzz`; each runs for
# WIFIXR_FUZZ_SECONDS (default 10, so all of them take about two minutes) from its corpus in
# tests/fuzz/corpus/NAME and the ptf_source target also from ptf/examples (new inputs found go
# to build-fuzz/fuzz-corpus/NAME). Any crash, leak,
# timeout (10 s per input), over 2 GiB of memory or sanitizer report fails the test.
#
# The parsers' sources are compiled into one static library with coverage instrumentation (not
# linked from the product libraries, whose Debug build would be the whole project): each target
# pulls in only the objects it needs.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  return()
endif()
set(_src ${PROJECT_SOURCE_DIR})
file(GLOB _csv CONFIGURE_DEPENDS ${_src}/assets/src/csv/*.cpp)
add_library(wifixr_fuzz_parsers STATIC
  ${_csv}
  ${_src}/assets/src/geo/enu_frame.cpp
  ${_src}/assets/src/import/building_tags.cpp
  ${_src}/assets/src/import/cityjson.cpp
  ${_src}/assets/src/import/crs.cpp
  ${_src}/assets/src/import/geojson.cpp
  ${_src}/assets/src/import/osm_xml.cpp
  ${_src}/assets/src/import/polygon.cpp
  ${_src}/assets/src/import/tree_inventory.cpp
  ${_src}/assets/src/scene/manifest.cpp
  ${_src}/assets/src/scene/trees.cpp
  ${_src}/assets/src/bake/layers.cpp
  ${_src}/assets/src/survey/wigle_reader.cpp
  ${_src}/assets/src/survey/networks.cpp
  ${_src}/assets/src/survey/sample.cpp
  ${_src}/assets/src/survey/propagation.cpp
  ${_src}/assets/src/analysis/pins.cpp
  ${_src}/assets/src/analysis/requirements.cpp
  ${_src}/assets/src/analysis/what_if.cpp
  ${_src}/ptf/src/ptf_source.cpp
  ${_src}/ptf/src/ptf_params.cpp
  ${_src}/simulator/src/path_script.cpp
  ${_src}/simulator/src/config.cpp)
target_include_directories(wifixr_fuzz_parsers PUBLIC ${_src}/assets/include ${_src}/assets/src ${_src}/ptf/include
                                                      ${_src}/simulator/src ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(wifixr_fuzz_parsers SYSTEM PUBLIC ${OPENXR_INCLUDE_DIRS})
target_link_libraries(wifixr_fuzz_parsers PUBLIC wifixr_options wifixr_common glm::glm nlohmann_json::nlohmann_json
                                                 PkgConfig::GEOGRAPHICLIB EXPAT::EXPAT)
target_compile_options(wifixr_fuzz_parsers PRIVATE -fsanitize=fuzzer-no-link)

set(WIFIXR_FUZZ_SECONDS 10 CACHE STRING "Seconds each fuzz test runs")
# Seeds kept elsewhere in the tree (not copied into corpus/): the shipped example PTFs.
set(_more_seeds_ptf_source ${_src}/ptf/examples)
add_custom_target(wifixr_fuzz_targets)
foreach(name layers manifest geojson osm cityjson trees requirements what_if pins ptf_source sim_path sim_config)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE wifixr_fuzz_parsers)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz-corpus/${name})
  set(_seeds ${_more_seeds_${name}})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    list(PREPEND _seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  endif()
  add_test(NAME fuzz_${name}
    COMMAND fuzz_${name} -max_total_time=${WIFIXR_FUZZ_SECONDS} -max_len=16384 -timeout=10 -rss_limit_mb=2048
            ${CMAKE_BINARY_DIR}/fuzz-corpus/${name} ${_seeds})
  set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT 600)
  add_dependencies(wifixr_fuzz_targets fuzz_${name})
endforeach()
