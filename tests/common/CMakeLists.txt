# @brief common unit tests: Result and its propagation macros, the number parser, parallel_for.
wifixr_test(common_unit_tests
  SOURCES
    result_test.cpp
    parse_test.cpp
    parallel_for_test.cpp
  LIBS wifixr_common
  LABELS unit)
