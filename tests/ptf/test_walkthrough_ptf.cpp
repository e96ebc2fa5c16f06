// @brief The walkthrough's user PTF hook through the simulator: a scene whose `user_ptf` names a
// file draws it (the log reports the compile), and a scene whose file does not compile still
// runs every frame with the error (user-file line) in the log.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "assets/generate/default_campus.hpp"
#include "ptf_test_files.hpp"

namespace fs = std::filesystem;
using namespace wifixr;

namespace {

struct Walk {
  int exit_code = -1;
  std::string log;
};

// A scene beside the default campus's manifest, with `user_ptf` = {file}; a short headless walk.
Walk walk_with_ptf(const fs::path& ptf_file, const std::string& tag) {
  auto campus = assets::ensure_default_campus();
  EXPECT_TRUE(campus.ok()) << campus.error().message();
  if (!campus.ok()) return {};
  nlohmann::json m = nlohmann::json::parse(test::read_text(*campus));
  m["user_ptf"] = {{"file", ptf_file.string()}};
  const std::string id = tag + "-" + std::to_string(::getpid());
  const fs::path scene = campus->parent_path() / ("scene-walk-ptf-" + id + ".json");
  test::write_text(scene, m.dump(2));
  const fs::path out = fs::path(WIFIXR_TEST_OUTPUT_DIR) / ("walk-ptf-" + id);
  fs::create_directories(out);
  const std::string cmd = "WIFIXR_SIMULATOR_MANIFEST=" + std::string(WIFIXR_SIMULATOR_MANIFEST) +
                          " WIFIXR_SIM_EYE_WIDTH_PX=96 WIFIXR_SIM_EYE_HEIGHT_PX=96 WIFIXR_SIM_PACING=fast"
                          " WIFIXR_PTF_CACHE=" +
                          (out / "cache").string() + " WIFIXR_PTF_VALUES=" + (out / "values.json").string() +
                          " " + WIFIXR_EXE + " --scene " + scene.string() +
                          " --simulator --headless --validation --frames 6 > " + (out / "run.log").string() +
                          " 2>&1";
  const int status = std::system(cmd.c_str());
  Walk w;
  w.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  w.log = test::read_text(out / "run.log");
  fs::remove(scene);
  fs::remove_all(out);
  return w;
}

}  // namespace

TEST(WalkthroughPtf, SceneUserPtfIsCompiledAndDrawn) {
  const auto w = walk_with_ptf(test::examples_dir() / "strongest.ptf.glsl", "good");
  EXPECT_EQ(w.exit_code, 0) << w.log;
  EXPECT_NE(w.log.find("PTF strongest: compiled"), std::string::npos) << w.log;
}

TEST(WalkthroughPtf, BrokenPtfNeverStopsTheWalkthrough) {
  test::TempFolder dir("walk-ptf-broken");
  std::string text = test::read_text(test::examples_dir() / "strongest.ptf.glsl");
  text.replace(text.find("int best = ptf_strongest(s);"), 28, "int best = ptf_strongest(s)");  // line 5
  const auto file = dir.path / "broken.ptf.glsl";
  test::write_text(file, text);
  const auto w = walk_with_ptf(file, "broken");
  EXPECT_EQ(w.exit_code, 0) << w.log;
  EXPECT_NE(w.log.find("PTF " + file.string() + ":6: syntax error"), std::string::npos) << w.log;
}
