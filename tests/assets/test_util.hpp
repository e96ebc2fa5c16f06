// @brief Helpers for the assets tests: a fresh scratch folder per test, whole-file read/write.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace wifixr::test {

/// An empty folder under the test output dir, named after the running test.
inline std::filesystem::path scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::path(WIFIXR_TEST_OUTPUT_DIR) / "assets" /
                                    (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

}  // namespace wifixr::test

#include "assets/generate/campus_generator.hpp"

namespace wifixr::test {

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
