# @brief Importer tests: footprints (GeoJSON, .osm), CityJSON, tree inventories, map placement
# (unit); a golden image of an imported campus (gpu); the import-campus command (cli).
wifixr_test(import_unit_tests
  SOURCES polygon_test.cpp footprints_test.cpp cityjson_test.cpp trees_test.cpp map_test.cpp
  LIBS wifixr_assets
  LABELS unit)
