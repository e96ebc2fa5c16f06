# @brief Root build of wifixr: one target per module, dependency graph in docs/ARCHITECTURE.md.
cmake_minimum_required(VERSION 3.25)
# RelWithDebInfo (the default) keeps line tables only (-g1): backtraces, sanitizer reports and
# profiles still name file:line, and a 2-core build is ~25% faster than with full -g. Pass
# -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g -DNDEBUG" for variables in a debugger.
set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG" CACHE STRING "C flags of RelWithDebInfo builds")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG" CACHE STRING "C++ flags of RelWithDebInfo builds")
project(wifixr VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(WIFIXR_WERROR "Treat warnings in project code as errors (on in CI)" OFF)
option(WIFIXR_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(WIFIXR_TESTS "Build tests and benchmarks" ON)

include(cmake/ProjectOptions.cmake)
include(cmake/Shaders.cmake)
include(cmake/EmbedText.cmake)

find_package(Vulkan REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(CLI11 REQUIRED)
find_package(EXPAT REQUIRED)  # the .osm reader (assets/src/import/osm_xml.cpp)
# The biharmonic bake (assets/src/bake/biharmonic.cpp) solves with Eigen: required, with a clear message.
find_package(Eigen3 NO_MODULE)
if(NOT TARGET Eigen3::Eigen)
  message(FATAL_ERROR "Eigen 3 not found: the biharmonic bake (assets/src/bake/biharmonic.cpp) needs it. "
                      "Install libeigen3-dev (listed in scripts/packages.txt) or set Eigen3_DIR.")
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(OPENXR REQUIRED IMPORTED_TARGET openxr)
# Dear ImGui 1.86 (Debian libimgui-dev): a static core that also holds the compiled Vulkan backend.
find_path(IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui REQUIRED)
find_library(IMGUI_LIBRARY NAMES libimgui.a imgui REQUIRED)
add_library(wifixr_imgui INTERFACE)
target_include_directories(wifixr_imgui SYSTEM INTERFACE ${IMGUI_INCLUDE_DIR} ${IMGUI_INCLUDE_DIR}/backends)
target_link_libraries(wifixr_imgui INTERFACE ${IMGUI_LIBRARY})
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
find_package(Threads REQUIRED)
find_package(glslang CONFIG REQUIRED)  # the library, for run-time PTF compiles

add_subdirectory(common)
add_subdirectory(ptf)
add_subdirectory(assets)
add_subdirectory(render)
add_subdirectory(simulator)
add_subdirectory(xr_app)

if(WIFIXR_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
