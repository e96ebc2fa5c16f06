# @brief Importer tests: footprints (GeoJSON, .osm), CityJSON, tree inventories, map placement
# (unit); a golden image of an imported campus (gpu); the import-campus command (cli).
wifixr_test(import_unit_tests
  SOURCES test_polygon.cpp test_footprints.cpp test_cityjson.cpp test_trees.cpp test_map.cpp test_robustness.cpp test_osm_xml.cpp
  LIBS wifixr_assets
  LABELS unit)

wifixr_test(import_gpu_tests
  SOURCES test_import_golden.cpp
  LIBS wifixr_test_support
  LABELS gpu)

# The import-campus command's exit codes, summary and scene folder.
add_test(NAME cli.import_campus
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_import_campus_test.sh $<TARGET_FILE:wifixr> ${CMAKE_CURRENT_SOURCE_DIR}/data
          ${WIFIXR_TEST_OUTPUT_DIR}/cli_import_campus)
set_tests_properties(cli.import_campus PROPERTIES LABELS "cli")
