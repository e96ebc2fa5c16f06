# @brief assets unit tests: geodesy, manifest, glTF, trees CSV, map image, scene loading, campus generator.
wifixr_test(assets_unit_tests
  SOURCES
    geodesy_test.cpp
    manifest_test.cpp
    gltf_test.cpp
    trees_test.cpp
    map_image_test.cpp
    scene_test.cpp
    campus_generator_test.cpp
    atomic_file_test.cpp
  LIBS wifixr_assets nlohmann_json::nlohmann_json
  LABELS unit)

# The generate-campus command's exit codes (0 ok, 1 failure, 2 usage) and output files.
add_test(NAME cli.generate_campus
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_generate_campus_test.sh $<TARGET_FILE:wifixr> ${WIFIXR_TEST_OUTPUT_DIR}/cli_generate_campus)
set_tests_properties(cli.generate_campus PROPERTIES LABELS "cli")
