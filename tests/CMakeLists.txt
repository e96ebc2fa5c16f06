# @brief Tests: unit (label `unit`, also run under ASan/UBSan), gpu image tests (`gpu`), runtime
# tests through the Khronos loader (`xr`), and benchmarks (built, never run by ctest).
find_package(GTest REQUIRED)
include(GoogleTest)

set(WIFIXR_TEST_OUTPUT_DIR ${CMAKE_BINARY_DIR}/test-output)
file(MAKE_DIRECTORY ${WIFIXR_TEST_OUTPUT_DIR})

# Every test executable labelled `unit`: the sanitizer build compiles only these.
add_custom_target(wifixr_unit_tests)

# wifixr_test(NAME [ONE_PROCESS] [COST N] SOURCES ... LIBS ... LABELS ...)
# Each gtest case becomes its own ctest entry (its own process), except with ONE_PROCESS: for
# suites whose SetUpTestSuite does expensive shared work (a whole simulator run) once.
# COST (default 0): `ctest -j` starts the highest cost first. A fresh clone (CI) has no timing
# history yet and would start long tests in the order they are defined, leaving one core idle
# while the last long one runs alone; give tests that take many seconds a cost.
function(wifixr_test name)
  cmake_parse_arguments(ARG "ONE_PROCESS" "COST" "SOURCES;LIBS;LABELS;ENVIRONMENT" ${ARGN})
  if(NOT ARG_COST)
    set(ARG_COST 0)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE wifixr_options GTest::gtest GTest::gtest_main ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE
    WIFIXR_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    WIFIXR_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data"
    WIFIXR_TEST_OUTPUT_DIR="${WIFIXR_TEST_OUTPUT_DIR}")
  if(ARG_ONE_PROCESS)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" ENVIRONMENT "${ARG_ENVIRONMENT}"
      COST ${ARG_COST})
  else()
    gtest_discover_tests(${name}
      PROPERTIES LABELS "${ARG_LABELS}" COST ${ARG_COST} ENVIRONMENT "${ARG_ENVIRONMENT}"
      DISCOVERY_TIMEOUT 60)
  endif()
  if("unit" IN_LIST ARG_LABELS)
    add_dependencies(wifixr_unit_tests ${name})
  endif()
endfunction()

# wifixr_app_test(NAME SOURCES ... [LIBS ...]): a test of the real `wifixr` on the simulator
# runtime, in one process (label xr), built after both and told where they are (WIFIXR_EXE,
# WIFIXR_SIMULATOR_MANIFEST). Nothing when the simulator is not built.
function(wifixr_app_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  if(NOT TARGET wifixr_simulator)
    return()
  endif()
  wifixr_test(${name} ONE_PROCESS COST 30 SOURCES ${ARG_SOURCES} LIBS ${ARG_LIBS} LABELS xr)  # whole simulator runs
  add_dependencies(${name} wifixr wifixr_simulator)
  target_compile_definitions(${name} PRIVATE WIFIXR_EXE="$<TARGET_FILE:wifixr>"
    WIFIXR_SIMULATOR_MANIFEST="${WIFIXR_SIMULATOR_MANIFEST}")
endfunction()

# Configuring without Eigen stops at once, naming what needs it (it was found QUIET, and the build
# failed later in biharmonic.cpp).
add_test(NAME build.eigen_required
  COMMAND ${CMAKE_COMMAND} -S ${CMAKE_SOURCE_DIR} -B ${WIFIXR_TEST_OUTPUT_DIR}/no_eigen -G ${CMAKE_GENERATOR}
          -DCMAKE_DISABLE_FIND_PACKAGE_Eigen3=ON)
set_tests_properties(build.eigen_required PROPERTIES LABELS "cli"
  PASS_REGULAR_EXPRESSION "Eigen 3 not found: the biharmonic bake")

foreach(area common assets survey analysis render volume ptf simulator xr_app import cli fuzz bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
