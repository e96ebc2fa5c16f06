# @brief Render tests on lavapipe with validation on (label gpu).
add_library(wifixr_test_support STATIC
  ${CMAKE_SOURCE_DIR}/tests/support/golden_image.cpp
  ${CMAKE_SOURCE_DIR}/tests/support/vulkan_fixture.cpp
  ${CMAKE_SOURCE_DIR}/tests/support/test_scenes.cpp)
target_link_libraries(wifixr_test_support PUBLIC wifixr_render wifixr_assets GTest::gtest PRIVATE wifixr_options)
target_include_directories(wifixr_test_support PUBLIC ${CMAKE_SOURCE_DIR}/tests/support)
target_compile_definitions(wifixr_test_support PRIVATE
  WIFIXR_SOURCE_DIR="${CMAKE_SOURCE_DIR}" WIFIXR_TEST_OUTPUT_DIR="${WIFIXR_TEST_OUTPUT_DIR}")

wifixr_test(render_core_tests
  SOURCES test_vk_context.cpp test_view.cpp test_depth.cpp test_scene_goldens.cpp test_comfort_gpu.cpp
  LIBS wifixr_test_support
  LABELS gpu)

# Members named in render's header comments exist (volume_renderer.hpp once documented a `pipeline_`).
file(GLOB WIFIXR_RENDER_HEADERS ${CMAKE_SOURCE_DIR}/render/include/render/*.hpp)
add_test(NAME render.doc_members COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/doc_members_test.sh ${WIFIXR_RENDER_HEADERS})
set_tests_properties(render.doc_members PROPERTIES LABELS "unit")

# Header-only render pieces that need no GPU (also built under ASan/UBSan).
wifixr_test(render_unit_tests
  SOURCES test_variant_cache.cpp
  LABELS unit)
target_include_directories(render_unit_tests PRIVATE ${CMAKE_SOURCE_DIR}/render/include)
