# @brief Planner analysis: metrics on analytic layers, AP fit, what-if, maps, report page, bad input.
file(GLOB ANALYSIS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
list(FILTER ANALYSIS_TEST_SOURCES EXCLUDE REGEX "/test_(ap_fit_accuracy|cli_report_pins)\\.cpp$")
wifixr_test(analysis_tests
  SOURCES ${ANALYSIS_TEST_SOURCES}
  LIBS wifixr_assets
  LABELS unit)
# The AP fit's accuracy on simulated surveys: optimised builds only (label eval).
wifixr_test(analysis_eval_tests
  SOURCES test_ap_fit_accuracy.cpp
  LIBS wifixr_assets
  LABELS eval)

# `wifixr report` with pins (the scene folder's pins.geojson, --pins, a broken file), as a user
# runs it: the table rows in the page, the markers' pixels in map_pins.png.
wifixr_test(report_pins_cli_tests
  SOURCES test_cli_report_pins.cpp
  LIBS wifixr_assets
  LABELS e2e)
add_dependencies(report_pins_cli_tests wifixr)
target_compile_definitions(report_pins_cli_tests PRIVATE WIFIXR_EXE="$<TARGET_FILE:wifixr>")

# The report as a user runs it, opened in headless Chromium (Debian `chromium`, in
# scripts/packages.txt; the test fails with a clear message when it is missing).
find_program(CHROMIUM_EXE NAMES chromium chromium-browser)
if(NOT CHROMIUM_EXE)
  set(CHROMIUM_EXE chromium)
endif()
add_test(NAME cli.report_in_chromium
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_report_chromium_test.sh $<TARGET_FILE:wifixr> ${CHROMIUM_EXE}
          ${CMAKE_BINARY_DIR}/test-output/report)
set_tests_properties(cli.report_in_chromium PROPERTIES LABELS "e2e" TIMEOUT 900 COST 90)  # generates the default campus
