# @brief End-to-end tests of the `wifixr` executable (label e2e): exit codes, messages, outputs.
wifixr_test(cli_tests
  SOURCES test_cli_render.cpp
  LIBS wifixr_assets
  LABELS e2e)
add_dependencies(cli_tests wifixr)
target_compile_definitions(cli_tests PRIVATE WIFIXR_EXE="$<TARGET_FILE:wifixr>")
