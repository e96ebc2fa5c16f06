# @brief Survey ingest, networks, bake, layers file, GeoTIFF export and survey simulator tests.
file(GLOB SURVEY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
wifixr_test(survey_tests
  SOURCES ${SURVEY_TEST_SOURCES}
  LIBS wifixr_assets nlohmann_json::nlohmann_json
  LABELS unit)
