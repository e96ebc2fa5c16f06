# @brief End-to-end tests of the `wifixr` executable (label e2e): exit codes, messages, outputs.
wifixr_test(cli_tests
  SOURCES test_cli_render.cpp
  LIBS wifixr_assets
  LABELS e2e)
add_dependencies(cli_tests wifixr)
target_compile_definitions(cli_tests PRIVATE WIFIXR_EXE="$<TARGET_FILE:wifixr>")

# CI stereo frame checks: the walkthrough on the simulator, headless, scripted; captures checked.
wifixr_app_test(stereo_walk_tests
  SOURCES test_stereo_walk.cpp
  LIBS wifixr_app wifixr_test_support PkgConfig::STB nlohmann_json::nlohmann_json glm::glm)

wifixr_app_test(stereo_path_tests
  SOURCES test_stereo_paths.cpp
  LIBS PkgConfig::STB nlohmann_json::nlohmann_json)

# `--render-scale` and the automatic render scale's decisions, on synthetic frame times.
wifixr_test(frame_budget_tests
  SOURCES test_frame_budget.cpp
  LIBS wifixr_app
  LABELS unit)

# The frame budget on the simulator: fixed and automatic render scales, submitted rects, captures.
wifixr_app_test(render_scale_tests
  SOURCES test_render_scale.cpp
  LIBS wifixr_test_support PkgConfig::STB nlohmann_json::nlohmann_json glm::glm)

wifixr_test(locomotion_tests
  SOURCES test_locomotion.cpp test_world_grab.cpp test_user_settings.cpp
  LIBS wifixr_app wifixr_test_support
  LABELS unit)

wifixr_app_test(xr_locomotion_tests
  SOURCES test_xr_locomotion.cpp
  LIBS wifixr_assets nlohmann_json::nlohmann_json glm::glm)

# The in-VR panel: pointer geometry, PanelUi through synthetic ImGui input, probe values.
wifixr_test(panel_tests
  SOURCES test_panel.cpp test_panel_ptf.cpp test_planner_session.cpp test_slice_tab.cpp
  LIBS wifixr_app wifixr_test_support nlohmann_json::nlohmann_json
  LABELS unit)

# The Review tab (issue 19) without a GPU: tape measure, viewpoints, jumps, A/B state, markers,
# and the tab over a good and a broken pins file.
wifixr_test(review_tests
  SOURCES test_review.cpp
  LIBS wifixr_app wifixr_test_support nlohmann_json::nlohmann_json
  LABELS unit)

wifixr_test(panel_gpu_tests
  SOURCES test_panel_gpu.cpp test_planner_background_gpu.cpp
  LIBS wifixr_app wifixr_test_support
  LABELS gpu)

# Panel end to end on the simulator (core validation + Vulkan validation on).
wifixr_app_test(xr_panel_tests
  SOURCES test_xr_panel.cpp
  LIBS wifixr_app wifixr_test_support PkgConfig::STB nlohmann_json::nlohmann_json glm::glm)

# The Planner tab on the simulator: AP markers, what-ifs into the volume, metrics, refusals.
wifixr_app_test(xr_planner_tests
  SOURCES test_xr_planner.cpp
  LIBS wifixr_app wifixr_test_support PkgConfig::STB nlohmann_json::nlohmann_json glm::glm)

# The Review tab on the simulator: pins, tape measure, viewpoints, A/B after a what-if.
wifixr_app_test(xr_review_tests
  SOURCES test_xr_review.cpp
  LIBS wifixr_app wifixr_test_support PkgConfig::STB nlohmann_json::nlohmann_json glm::glm)

# The panel's "PTF files" tab end to end on the simulator: slider, PTF switch, error text.
wifixr_app_test(xr_ptf_panel_tests
  SOURCES test_xr_ptf_panel.cpp
  LIBS wifixr_app PkgConfig::STB nlohmann_json::nlohmann_json glm::glm)

# Bad input (issue 22): special, oversized and deeply nested files, --frames 0, report snapshot
# sizes; each run under a timeout so a hang fails instead of blocking.
set(_bad_input_sim "")
if(TARGET wifixr_simulator)
  set(_bad_input_sim ${WIFIXR_SIMULATOR_MANIFEST})  # the runtime-loss cases need the simulator
endif()
add_test(NAME cli.bad_input
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_input_test.sh $<TARGET_FILE:wifixr> ${WIFIXR_TEST_OUTPUT_DIR}/cli_bad_input
          ${_bad_input_sim})
set_tests_properties(cli.bad_input PROPERTIES LABELS "cli" TIMEOUT 600 COST 40)

# The spectator window (a desktop mirror of the left eye) under a private Xvfb.
find_package(X11 REQUIRED)
wifixr_app_test(xr_spectator_tests
  SOURCES test_xr_spectator.cpp
  LIBS wifixr_app X11::X11 PkgConfig::STB nlohmann_json::nlohmann_json glm::glm)

# Comfort (vignette), world grab, user settings and the screenshot button on the simulator.
wifixr_app_test(xr_comfort_tests
  SOURCES test_xr_comfort.cpp
  LIBS wifixr_app wifixr_test_support PkgConfig::STB nlohmann_json::nlohmann_json glm::glm)

# The Slice tab on the simulator (issue 19): the clip plane and the height slice ticked by the laser.
wifixr_app_test(xr_slice_tests
  SOURCES test_xr_slice.cpp
  LIBS wifixr_app wifixr_test_support PkgConfig::STB nlohmann_json::nlohmann_json glm::glm)
