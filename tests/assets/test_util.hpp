// @brief Helpers for the assets tests: a scratch folder per test, the default campus once per process.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "assets/generate/campus_generator.hpp"
#include "test_files.hpp"

namespace wifixr::test {

/// An empty folder under the test output's assets/, named after the running test.
inline std::filesystem::path scratch_dir() {
  return scratch_dir("assets");
}

/// The default campus (seed 1), generated once per test process into the test output folder
/// (one folder per process: ctest runs test cases as parallel processes).
inline const std::filesystem::path& seed1_campus() {
  static const std::filesystem::path manifest = [] {
    const auto dir = std::filesystem::path(WIFIXR_TEST_OUTPUT_DIR) / "assets" /
                     ("campus-seed1-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    auto summary = assets::generate_campus(dir, assets::CampusOptions{});
    if (!summary.ok()) {
      ADD_FAILURE() << summary.error().message();
      return std::filesystem::path();
    }
    return summary->manifest;
  }();
  return manifest;
}

}  // namespace wifixr::test
