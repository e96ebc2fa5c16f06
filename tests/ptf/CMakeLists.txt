# @brief PTF tests: the analytic PTFs' reference and settings (unit); user PTFs: parser/guard (unit),
# glslang compiles, cache and library (unit, CPU only),
# and GPU renders of the shipped examples on lavapipe (gpu).
# The analytic PTFs' CPU reference, the settings and the validation of layers and settings.
wifixr_test(ptf_unit_tests
  SOURCES test_ptf_reference.cpp test_ptf_validation.cpp test_ptf_settings.cpp
  LIBS wifixr_volume_support wifixr_ptf
  LABELS unit)

wifixr_test(ptf_source_tests
  SOURCES test_ptf_source.cpp
  LIBS wifixr_ptf
  LABELS unit)

wifixr_test(ptf_compiler_tests
  SOURCES test_ptf_compiler.cpp test_ptf_library.cpp
  LIBS wifixr_render nlohmann_json::nlohmann_json
  LABELS unit)

wifixr_test(ptf_gpu_tests
  SOURCES test_ptf_gpu.cpp
  LIBS wifixr_volume_support wifixr_test_support
  LABELS gpu)

wifixr_test(ptf_cli_tests
  SOURCES test_cli_ptf.cpp
  LIBS wifixr_assets nlohmann_json::nlohmann_json
  LABELS cli)
add_dependencies(ptf_cli_tests wifixr)
target_compile_definitions(ptf_cli_tests PRIVATE WIFIXR_EXE="$<TARGET_FILE:wifixr>")

# The walkthrough's user PTF hook through the simulator (headless, six frames).
if(TARGET wifixr_simulator)
  wifixr_test(ptf_walkthrough_tests
    SOURCES test_walkthrough_ptf.cpp
    LIBS wifixr_assets nlohmann_json::nlohmann_json
    LABELS xr)
  add_dependencies(ptf_walkthrough_tests wifixr wifixr_simulator)
  target_compile_definitions(ptf_walkthrough_tests PRIVATE WIFIXR_EXE="$<TARGET_FILE:wifixr>"
    WIFIXR_SIMULATOR_MANIFEST="${WIFIXR_SIMULATOR_MANIFEST}")
endif()
