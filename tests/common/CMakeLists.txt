# @brief common unit tests: Result and its propagation macros, the number parser, parallel_for,
# atomic file writes, whole-file and block reads.
wifixr_test(common_unit_tests
  SOURCES
    test_result.cpp
    test_parse.cpp
    test_parallel_for.cpp
    test_atomic_file.cpp
    test_read_file.cpp
  LIBS wifixr_common
  LABELS unit)
