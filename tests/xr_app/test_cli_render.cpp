// @brief `wifixr render` / `generate-campus` as a user runs them: success, usage errors, bad files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "assets/scene/map_image.hpp"
#include "run_command.hpp"

namespace fs = std::filesystem;

namespace {

using CliRun = wifixr::test::CommandRun;

CliRun run(const std::string& args) {
  return wifixr::test::run_command(std::string(WIFIXR_EXE) + " " + args);
}

void overwrite(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
}

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class CliRender : public ::testing::Test {
 protected:
  // One generated campus per process; each test corrupts its own copy.
  static void SetUpTestSuite() {
    base_ = fs::path(WIFIXR_TEST_OUTPUT_DIR) / ("cli-campus-" + std::to_string(::getpid()));
    fs::remove_all(base_);
    const CliRun g =
        run("generate-campus --seed 3 --buildings 40 --trees 300 --map-px 512 --out " + base_.string());
    ASSERT_EQ(g.exit_code, 0) << g.output;
  }
  static void TearDownTestSuite() { fs::remove_all(base_); }

  void SetUp() override {
    dir_ = base_.string() + "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::copy(base_, dir_, fs::copy_options::recursive);
    out_ = dir_ / "frame.png";
  }
  void TearDown() override { fs::remove_all(dir_); }

  CliRun render(const std::string& extra = "") {
    return run("render --scene " + (dir_ / "scene.json").string() + " --size 96x64 --out " + out_.string() +
               " " + extra);
  }

  // The failure contract: exit 1, one message naming the file and the reason, no image.
  void expect_clear_failure(const CliRun& r, const std::string& file, const std::string& reason_part) {
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(file), std::string::npos) << "message should name " << file << ":\n" << r.output;
    EXPECT_NE(r.output.find(reason_part), std::string::npos)
        << "message should say '" << reason_part << "':\n"
        << r.output;
    EXPECT_FALSE(fs::exists(out_)) << "a failed render must not leave an image";
  }

  static fs::path base_;
  fs::path dir_, out_;
};
fs::path CliRender::base_;

}  // namespace

TEST_F(CliRender, RendersACampusImageThatIsNotBlank) {
  const CliRun r = render();
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto img = wifixr::assets::load_image(out_);
  ASSERT_TRUE(img.ok()) << img.error().message();
  EXPECT_EQ(img->width, 96u);
  EXPECT_EQ(img->height, 64u);
  // A real frame has sky, ground and buildings: many distinct colours, not one clear colour.
  std::set<std::uint32_t> colours;
  for (std::size_t i = 0; i < img->pixels.size(); i += 4)
    colours.insert(img->pixels[i] | img->pixels[i + 1] << 8 | img->pixels[i + 2] << 16);
  EXPECT_GT(colours.size(), 50u);
}

// The README's main job: `wifixr demo`'s overview and top images show the WiFi volume the
// walkthrough shows (over the same scene), and only that differs from `--no-volume`.
TEST_F(CliRender, DemoImagesShowTheWifiVolumeUnlessNoVolume) {
  const std::string common = " --no-walk --scene " + (dir_ / "scene.json").string() + " --out ";
  const CliRun with = run("demo" + common + (dir_ / "with").string());
  ASSERT_EQ(with.exit_code, 0) << with.output;
  EXPECT_NE(with.output.find("WiFi volume: "), std::string::npos) << with.output;
  const CliRun without = run("demo --no-volume" + common + (dir_ / "without").string());
  ASSERT_EQ(without.exit_code, 0) << without.output;
  for (const char* name : {"campus_overview.png", "campus_top.png"}) {
    auto a = wifixr::assets::load_image(dir_ / "with" / name);
    auto b = wifixr::assets::load_image(dir_ / "without" / name);
    ASSERT_TRUE(a.ok() && b.ok()) << name;
    ASSERT_EQ(a->pixels.size(), b->pixels.size()) << name;
    std::size_t tinted = 0;
    for (std::size_t i = 0; i < a->pixels.size(); i += 4)
      for (int c = 0; c < 3; ++c)
        if (std::abs(int(a->pixels[i + c]) - int(b->pixels[i + c])) > 24) {
          ++tinted;
          break;
        }
    EXPECT_GT(tinted, a->pixels.size() / 4 / 100) << name << ": the volume should cover over 1% of the image";
  }
  EXPECT_FALSE(fs::exists(dir_ / "with" / "walk")) << "--no-walk runs no walkthrough";
}

TEST_F(CliRender, UsageErrorsExitWithTwo) {
  EXPECT_EQ(run("render").exit_code, 2);  // --out missing
  EXPECT_EQ(render("--eye-pos 1,2").exit_code, 2);
  EXPECT_EQ(render("--size 0x10").exit_code, 2);
  EXPECT_EQ(render("--passes sky,clouds").exit_code, 2);
  EXPECT_EQ(run("no-such-command").exit_code, 2);
  EXPECT_FALSE(fs::exists(out_));
  const CliRun help = run("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("render"), std::string::npos);
  EXPECT_NE(help.output.find("generate-campus"), std::string::npos);
}

TEST_F(CliRender, MissingGlbIsReported) {
  fs::remove(dir_ / "buildings.glb");
  expect_clear_failure(render(), "buildings.glb", "does not exist");
}

TEST_F(CliRender, CorruptGlbIsReported) {
  std::string glb = read_all(dir_ / "buildings.glb");
  glb.resize(glb.size() / 2);  // truncated download
  overwrite(dir_ / "buildings.glb", glb);
  expect_clear_failure(render(), "buildings.glb", "");
}

TEST_F(CliRender, MapThatDoesNotDecodeIsReported) {
  overwrite(dir_ / "map.png", "\x89PNG\r\n\x1a\n this is not really a png");
  expect_clear_failure(render(), "map.png", "");
}

TEST_F(CliRender, ManifestWithWrongTypeNamesTheField) {
  std::string json = read_all(dir_ / "scene.json");
  const auto pos = json.find("\"lat_deg\"");
  ASSERT_NE(pos, std::string::npos);
  const auto colon = json.find(':', pos);
  const auto end = json.find_first_of(",}", colon);
  json.replace(colon + 1, end - colon - 1, " \"north\"");
  overwrite(dir_ / "scene.json", json);
  expect_clear_failure(render(), "scene.json", "lat_deg");
}

TEST_F(CliRender, TreesCsvWithGarbageRowsNamesTheLines) {
  std::string csv = read_all(dir_ / "trees.csv");
  csv += "garbage,row,with,nothing,useful\n38.98,-76.94,-5,3,0\n";
  overwrite(dir_ / "trees.csv", csv);
  const CliRun r = render();
  expect_clear_failure(r, "trees.csv", "line");
}

TEST_F(CliRender, InputsAreNeverModified) {
  const std::string before = read_all(dir_ / "scene.json") + read_all(dir_ / "trees.csv");
  ASSERT_EQ(render().exit_code, 0);
  EXPECT_EQ(read_all(dir_ / "scene.json") + read_all(dir_ / "trees.csv"), before);
}

// `--slice-height` draws the Slice tab's height slice and `--clip` the clip plane (issue 19):
// each changes the image; a bad plane or a slice without a volume is a usage error naming it.
TEST_F(CliRender, SliceHeightAndClipChangeTheImage) {
  const fs::path plain = dir_ / "plain.png", sliced = dir_ / "sliced.png";
  ASSERT_EQ(render("--synthetic-networks").exit_code, 0);
  fs::rename(out_, plain);
  const CliRun s = render("--synthetic-networks --slice-height 2 --clip 0,0,1,0");
  ASSERT_EQ(s.exit_code, 0) << s.output;
  fs::rename(out_, sliced);
  auto a = wifixr::assets::load_image(plain), b = wifixr::assets::load_image(sliced);
  ASSERT_TRUE(a.ok() && b.ok());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a->pixels.size(); ++i) differing += a->pixels[i] != b->pixels[i];
  EXPECT_GT(differing, a->pixels.size() / 10);
  const CliRun bad = render("--synthetic-networks --clip 0,0,0,0");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("--clip"), std::string::npos) << bad.output;
  const CliRun no_volume = render("--slice-height 2");
  EXPECT_EQ(no_volume.exit_code, 2);
  EXPECT_NE(no_volume.output.find("--slice-height"), std::string::npos) << no_volume.output;
}
