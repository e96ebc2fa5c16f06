/// @brief Helpers for user PTF tests: a fresh temporary folder, file writing, the shipped examples.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "test_files.hpp"

namespace wifixr::test {

/// A folder under the test output, emptied on creation and removed on destruction.
struct TempFolder {
  explicit TempFolder(const std::string& name)
      : path(std::filesystem::path(WIFIXR_TEST_OUTPUT_DIR) / (name + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::filesystem::path path;
};

inline std::filesystem::path examples_dir() {
  return std::filesystem::path(WIFIXR_SOURCE_DIR) / "ptf" / "examples";
}

/// The shipped example names (file stems without .ptf.glsl), sorted.
inline std::vector<std::string> example_names() {
  return {"cochannel",  "confidence", "difference", "intersection", "not_strongest",
          "silhouette", "specular",   "strongest",  "threshold"};
}

}  // namespace wifixr::test
