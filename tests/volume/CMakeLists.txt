# @brief Volume renderer tests: layer input and tile table (unit), GPU image tests on lavapipe (gpu).
# wifixr_volume_support (image metrics, the volume fixture) serves tests/ptf too.
add_library(wifixr_volume_support INTERFACE)
target_link_libraries(wifixr_volume_support INTERFACE wifixr_ptf)
target_include_directories(wifixr_volume_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

wifixr_test(volume_gpu_tests
  SOURCES test_volume_gpu.cpp
  LIBS wifixr_volume_support wifixr_test_support
  LABELS gpu)

wifixr_test(multiview_tests
  SOURCES test_multiview.cpp test_half_resolution.cpp
  LIBS wifixr_volume_support wifixr_test_support
  LABELS gpu)

wifixr_test(volume_golden_tests COST 60  # the 40 dB case against the 1/8 m reference: ~25 s
  SOURCES test_volume_goldens.cpp
  LIBS wifixr_volume_support wifixr_test_support
  LABELS gpu)

wifixr_test(volume_input_tests
  SOURCES test_baked_layers_input.cpp test_tile_table.cpp test_walking_mode.cpp
  LIBS wifixr_render wifixr_assets
  LABELS unit)

wifixr_test(volume_cli_tests
  SOURCES test_cli_volume.cpp
  LABELS e2e)
add_dependencies(volume_cli_tests wifixr)
target_compile_definitions(volume_cli_tests PRIVATE WIFIXR_EXE="$<TARGET_FILE:wifixr>")

# The height slice and the clip plane (issue 19): report-scale pixels, height, golden, every mode,
# multiview. One process: each case alone paid ~2.5 s of device and pipeline set-up (CI time).
wifixr_test(slice_clip_tests ONE_PROCESS
  SOURCES test_slice_clip.cpp
  LIBS wifixr_volume_support wifixr_test_support
  LABELS gpu)
