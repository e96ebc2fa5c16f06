# @brief Simulator tests: the runtime driven through the real Khronos loader by a small
# OpenXR + Vulkan client (label `xr`), run twice (plain, and under the OpenXR core validation
# layer); a desktop-window test under a private Xvfb; parser unit tests (label `unit`).
find_package(PNG REQUIRED)
find_package(X11 REQUIRED)

add_library(wifixr_sim_client STATIC xr_test_client.cpp)
target_include_directories(wifixr_sim_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wifixr_sim_client PUBLIC PkgConfig::OPENXR Vulkan::Vulkan PNG::PNG PRIVATE wifixr_options)
target_compile_definitions(wifixr_sim_client PRIVATE
  WIFIXR_TEST_OUTPUT_DIR="${WIFIXR_TEST_OUTPUT_DIR}"
  WIFIXR_SIMULATOR_MANIFEST="${WIFIXR_SIMULATOR_MANIFEST}")
add_dependencies(wifixr_sim_client wifixr_simulator)

set(_core_validation XR_ENABLE_API_LAYERS=XR_APILAYER_LUNARG_core_validation)

wifixr_test(test_simulator
  SOURCES test_instance.cpp test_session.cpp test_capture.cpp test_actions.cpp test_conformance.cpp
  LIBS wifixr_sim_client nlohmann_json::nlohmann_json
  LABELS xr)
target_include_directories(test_simulator PRIVATE ${CMAKE_SOURCE_DIR}/simulator/src)  # negotiation structs
target_compile_definitions(test_simulator PRIVATE WIFIXR_SIMULATOR_LIBRARY="$<TARGET_FILE:wifixr_simulator>")
target_link_libraries(test_simulator PRIVATE ${CMAKE_DL_LIBS})
# The same tests again with the OpenXR core validation layer; the client fails on any report.
gtest_discover_tests(test_simulator TEST_PREFIX "corevalidation."
  PROPERTIES LABELS xr ENVIRONMENT "${_core_validation}" DISCOVERY_TIMEOUT 60)

wifixr_test(test_simulator_window
  SOURCES test_window.cpp
  LIBS wifixr_sim_client X11::X11 nlohmann_json::nlohmann_json
  LABELS xr)
gtest_discover_tests(test_simulator_window TEST_PREFIX "corevalidation."
  PROPERTIES LABELS xr ENVIRONMENT "${_core_validation}" DISCOVERY_TIMEOUT 60)

# An unmodified third-party app: Khronos hello_xr (Debian libopenxr-utils).
wifixr_test(test_simulator_hello_xr
  SOURCES test_hello_xr.cpp
  LIBS wifixr_sim_client
  LABELS xr)
gtest_discover_tests(test_simulator_hello_xr TEST_PREFIX "corevalidation."
  PROPERTIES LABELS xr ENVIRONMENT "${_core_validation}" DISCOVERY_TIMEOUT 60)

wifixr_test(test_simulator_parsers
  SOURCES test_sim_parsers.cpp ${CMAKE_SOURCE_DIR}/simulator/src/config.cpp ${CMAKE_SOURCE_DIR}/simulator/src/path_script.cpp
          ${CMAKE_SOURCE_DIR}/simulator/src/interaction_profiles.cpp
  LIBS wifixr_common nlohmann_json::nlohmann_json PkgConfig::OPENXR
  LABELS unit)
target_include_directories(test_simulator_parsers PRIVATE ${CMAKE_SOURCE_DIR}/simulator/src
                           ${WIFIXR_SIMULATOR_GENERATED_DIR})
