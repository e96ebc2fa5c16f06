# @brief assets unit tests: geodesy, manifest, glTF, trees CSV, map image, scene loading, campus generator.
wifixr_test(assets_unit_tests
  SOURCES
    test_geodesy.cpp
    test_manifest.cpp
    test_gltf.cpp
    test_trees.cpp
    test_map_image.cpp
    test_scene.cpp
    test_campus_generator.cpp
  LIBS wifixr_assets nlohmann_json::nlohmann_json
  LABELS unit)

# The default campus generated whole (first-run cache, fingerprint): optimised builds only.
wifixr_test(default_campus_tests
  SOURCES test_default_campus.cpp
  LIBS wifixr_assets
  LABELS campus)

# The generate-campus command's exit codes (0 ok, 1 failure, 2 usage) and output files.
add_test(NAME cli.generate_campus
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_generate_campus_test.sh $<TARGET_FILE:wifixr> ${WIFIXR_TEST_OUTPUT_DIR}/cli_generate_campus)
set_tests_properties(cli.generate_campus PROPERTIES LABELS "cli")
