/// @brief The default generated campus, written and loaded once per test process.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>

#include "assets/generate/campus_generator.hpp"
#include "assets/scene/scene.hpp"

namespace wifixr::test {

/// Generates the campus of `assets::CampusOptions{}` into `test-output/<tag>-<pid>` (ctest runs
/// test cases as parallel processes: one folder each) and loads it; the destructor removes the
/// folder. On failure `scene()` is null and a gtest failure has been added.
class GeneratedCampus {
 public:
  explicit GeneratedCampus(const std::string& tag)
      : dir_(std::filesystem::path(WIFIXR_TEST_OUTPUT_DIR) / (tag + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(dir_);
    auto generated = assets::generate_campus(dir_, assets::CampusOptions{});
    if (!generated.ok()) {
      ADD_FAILURE() << generated.error().message();
      return;
    }
    auto loaded = assets::load_scene(generated->manifest);
    if (!loaded.ok()) {
      ADD_FAILURE() << loaded.error().message();
      return;
    }
    scene_ = std::make_unique<assets::Scene>(std::move(loaded).value());
  }
  ~GeneratedCampus() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  GeneratedCampus(const GeneratedCampus&) = delete;
  GeneratedCampus& operator=(const GeneratedCampus&) = delete;

  const assets::Scene* scene() const { return scene_.get(); }

 private:
  std::filesystem::path dir_;
  std::unique_ptr<assets::Scene> scene_;
};

}  // namespace wifixr::test
