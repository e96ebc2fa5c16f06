/// @brief Files in tests: a scratch folder for the running test, whole-file text read and write.
///
/// Paths live under WIFIXR_TEST_OUTPUT_DIR (the build's test-output folder), so every test
/// executable that includes this defines it (tests/CMakeLists.txt, wifixr_test).
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace wifixr::test {

/// An empty folder WIFIXR_TEST_OUTPUT_DIR/`area`/Suite.Test named after the running test (emptied
/// if it was there).
inline std::filesystem::path scratch_dir(const std::string& area) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::path(WIFIXR_TEST_OUTPUT_DIR) / area /
                                    (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Writes `text` to `p` byte for byte (replacing it); returns `p`.
inline std::filesystem::path write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
  return p;
}

/// The bytes of `p`; "" when it cannot be read.
inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace wifixr::test
