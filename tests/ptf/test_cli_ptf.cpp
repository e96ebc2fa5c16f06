// @brief `wifixr ptf check` and `wifixr render --ptf FILE --ptf-param ...` as a user runs them, and a
// scene manifest's `user_ptf` entry choosing the PTF.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "assets/generate/default_campus.hpp"
#include "ptf_test_files.hpp"
#include "run_command.hpp"

namespace fs = std::filesystem;
using namespace wifixr;

namespace {

std::string exe() {
  return std::string(WIFIXR_EXE);
}
// Every command gets its own SPIR-V cache under the test output.
const fs::path kCache = fs::path(WIFIXR_TEST_OUTPUT_DIR) / ("cli_ptf_cache_" + std::to_string(::getpid()));
test::CommandRun run_wifixr(const std::string& args) {
  return test::run_command("WIFIXR_PTF_CACHE=" + kCache.string() + " " + exe() + " " + args);
}
std::string example(const std::string& name) {
  return (test::examples_dir() / (name + ".ptf.glsl")).string();
}
fs::path out(const std::string& name) {
  return fs::path(WIFIXR_TEST_OUTPUT_DIR) / ("cli_ptf_" + name + "_" + std::to_string(::getpid()) + ".png");
}

}  // namespace

TEST(CliPtf, CheckPrintsParametersThenHitsTheDiskCache) {
  fs::remove_all(kCache);
  auto r = run_wifixr("ptf check " + example("threshold"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("ok (compiled"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("march: every_sample"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("float threshold_dbm = -67 [-100, -30]"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("color highlight = (0.1, 0.9, 0.25)"), std::string::npos) << r.output;
  auto again = run_wifixr("ptf check " + example("threshold"));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("ok (disk cache"), std::string::npos) << "second run: " << again.output;
  fs::remove_all(kCache);
}

TEST(CliPtf, CheckReportsTheUserLineOfAnError) {
  test::TempFolder dir("cli-ptf-bad");
  std::string text = test::read_text(example("strongest"));
  text.replace(text.find("ptf_band_weight(s.value_dbm[i])"), 31, "ptf_band_weight(s.gradient[i])");  // line 9
  const auto file = dir.path / "typo.ptf.glsl";
  test::write_text(file, text);
  auto r = run_wifixr("ptf check " + file.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find(file.string() + ":9: 'ptf_band_weight' : no matching overloaded function found"),
            std::string::npos)
      << r.output;
}

TEST(CliPtf, RenderWithParametersAndRefusals) {
  const auto a = out("a"), b = out("b");
  auto r1 = run_wifixr("render --synthetic-networks --size 96x72 --ptf " + example("threshold") +
                       " --ptf-param threshold_dbm=-60 --validation --out " + a.string());
  ASSERT_EQ(r1.exit_code, 0) << r1.output;
  auto r2 = run_wifixr("render --synthetic-networks --size 96x72 --ptf " + example("threshold") +
                       " --ptf-param threshold_dbm=-75 --ptf-param 'highlight=(1,0,1)' --out " + b.string());
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
  EXPECT_NE(test::read_text(a), test::read_text(b)) << "the parameters must change the image";
  auto bad = run_wifixr("render --synthetic-networks --size 16x16 --ptf " + example("threshold") +
                        " --ptf-param threshold_dbm=-10 --out " + a.string());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("-10 is outside its range [-100, -30]"), std::string::npos) << bad.output;
  auto unknown = run_wifixr("render --synthetic-networks --size 16x16 --ptf " + example("threshold") +
                            " --ptf-param gain=1 --out " + a.string());
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.output.find("no parameter `gain`"), std::string::npos) << unknown.output;
  fs::remove(a);
  fs::remove(b);
}

// A manifest beside the default campus's, naming a user PTF and a value, renders exactly what the
// same PTF and value give from the command line.
TEST(CliPtf, SceneManifestChoosesThePtf) {
  auto campus = assets::ensure_default_campus();
  ASSERT_TRUE(campus.ok()) << campus.error().message();
  nlohmann::json m = nlohmann::json::parse(test::read_text(*campus));
  m["user_ptf"] = {{"file", example("difference")}, {"params", {{"range_db", 6}}}};
  const fs::path scene = campus->parent_path() / ("scene-ptf-test-" + std::to_string(::getpid()) + ".json");
  test::write_text(scene, m.dump(2));
  const auto a = out("scene"), b = out("cli");
  auto r1 = run_wifixr("render --scene " + scene.string() + " --synthetic-networks --size 96x72 --out " +
                       a.string());
  auto r2 = run_wifixr("render --synthetic-networks --size 96x72 --ptf " + example("difference") +
                       " --ptf-param range_db=6 --out " + b.string());
  auto r3 = run_wifixr("render --synthetic-networks --size 96x72 --out " + b.string() + ".builtin.png");
  fs::remove(scene);
  ASSERT_EQ(r1.exit_code, 0) << r1.output;
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
  ASSERT_EQ(r3.exit_code, 0) << r3.output;
  EXPECT_EQ(test::read_text(a), test::read_text(b));
  EXPECT_NE(test::read_text(a), test::read_text(b.string() + ".builtin.png"))
      << "the scene's PTF must be used";
  fs::remove(a);
  fs::remove(b);
  fs::remove(b.string() + ".builtin.png");
}
