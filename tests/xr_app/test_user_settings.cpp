// @brief User settings: the file's format, its errors (file, line, reason), the broken file set
// aside and never overwritten, atomic writes, XDG_CONFIG_HOME; screenshot names.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "panel/panel_comfort_tab.hpp"
#include "user_settings.hpp"
#include "xr/screenshot.hpp"

namespace fs = std::filesystem;
using namespace wifixr::app;

namespace {

std::string read(const fs::path& p) {
  std::stringstream s;
  s << std::ifstream(p).rdbuf();
  return s.str();
}

class UserSettingsFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wifixr-settings-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

}  // namespace

TEST(UserSettings, RoundTripsEveryComfortSetting) {
  UserSettings s;
  s.comfort = {false, 0.25f, false, true, 45.0f};
  auto back = parse_user_settings("settings.json", user_settings_json(s));
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(*back, s);
  auto empty = parse_user_settings("settings.json", "{}");
  ASSERT_TRUE(empty.ok());
  EXPECT_EQ(*empty, UserSettings{}) << "every key is optional";
}

TEST(UserSettings, ErrorsNameTheFileLineAndReason) {
  struct Case {
    const char* text;
    const char* where;
    const char* reason;
  };
  const Case cases[] = {
      {"{\n  \"version\": 1,\n  \"comfort\": {\n    \"vignette\": tru\n  }\n}", "s.json:4", "not valid JSON"},
      {"{\n  \"comfort\": {\n    \"vignette_strength\": 3\n  }\n}", "s.json:3", "from 0 to 1"},
      {"{\n  \"comfort\": {\"turn\": \"sideways\"}\n}", "s.json:2", "\"snap\" or \"smooth\""},
      {"{\n\n  \"colour\": 1\n}", "s.json:3", "unknown setting \"colour\""},
      {"{\"version\": 2}", "s.json:1", "unsupported settings version"},
      {"[1, 2]", "s.json:1", "must be a JSON object"},
  };
  for (const Case& c : cases) {
    auto r = parse_user_settings("s.json", c.text);
    ASSERT_FALSE(r.ok()) << c.text;
    EXPECT_EQ(r.error().where, c.where) << c.text;
    EXPECT_NE(r.error().reason.find(c.reason), std::string::npos) << r.error().message();
  }
}

TEST_F(UserSettingsFiles, XdgConfigHomeIsHonoured) {
  const char* old = std::getenv("XDG_CONFIG_HOME");
  const std::string saved = old ? old : "";
  ::setenv("XDG_CONFIG_HOME", dir_.c_str(), 1);
  EXPECT_EQ(user_settings_path(), dir_ / "wifixr" / "settings.json");
  ::setenv("XDG_CONFIG_HOME", "", 1);
  if (const char* home = std::getenv("HOME")) {
    EXPECT_EQ(user_settings_path(), fs::path(home) / ".config" / "wifixr" / "settings.json");
  }
  if (old)
    ::setenv("XDG_CONFIG_HOME", saved.c_str(), 1);
  else
    ::unsetenv("XDG_CONFIG_HOME");
}

TEST_F(UserSettingsFiles, MissingFileGivesDefaultsAndSavingWritesItAtomically) {
  const fs::path file = dir_ / "wifixr" / "settings.json";
  const LoadedSettings loaded = load_user_settings(file);
  EXPECT_EQ(loaded.settings, UserSettings{});
  EXPECT_EQ(loaded.warning, "");
  UserSettings s;
  s.comfort.vignette_strength = 0.5f;
  ASSERT_TRUE(save_user_settings(file, s).ok());
  EXPECT_EQ(load_user_settings(file).settings, s);
  // Atomic: only the file itself is left in its folder (no temporary beside it).
  int entries = 0;
  for (const auto& e : fs::directory_iterator(file.parent_path())) entries += e.path() == file ? 1 : 100;
  EXPECT_EQ(entries, 1);
}

TEST_F(UserSettingsFiles, ABrokenFileIsSetAsideWithAWarningAndNeverOverwritten) {
  const fs::path file = dir_ / "settings.json";
  const std::string broken = "{\n  \"comfort\": {\n    \"vignette\": maybe\n  }\n}\n";
  std::ofstream(file) << broken;
  const LoadedSettings loaded = load_user_settings(file);
  EXPECT_EQ(loaded.settings, UserSettings{}) << "defaults used";
  EXPECT_NE(loaded.warning.find(file.string() + ":3: not valid JSON"), std::string::npos) << loaded.warning;
  EXPECT_NE(loaded.warning.find("using default settings"), std::string::npos) << loaded.warning;
  ASSERT_FALSE(loaded.set_aside.empty());
  EXPECT_NE(loaded.warning.find(loaded.set_aside.string()), std::string::npos) << loaded.warning;
  EXPECT_EQ(loaded.set_aside.filename().string().rfind("settings.json.broken-", 0), 0u);
  EXPECT_EQ(read(loaded.set_aside), broken) << "the user's broken file is kept as it was";
  EXPECT_FALSE(fs::exists(file));
  EXPECT_TRUE(loaded.may_save);
  // A later change writes a fresh file; the broken one is still there, untouched.
  ASSERT_TRUE(save_user_settings(file, loaded.settings).ok());
  EXPECT_EQ(read(loaded.set_aside), broken);
}

TEST(ComfortTabState, ChangesAndScreenshotRequestsAreTakenOnce) {
  ComfortTab tab;
  EXPECT_FALSE(tab.take_changed());
  EXPECT_FALSE(tab.take_screenshot_request());
  EXPECT_TRUE(tab.settings().vignette) << "the vignette is on by default";
}

TEST(Screenshot, NameCarriesDateAndPose) {
  std::tm tm{};
  tm.tm_year = 2026 - 1900;
  tm.tm_mon = 11;
  tm.tm_mday = 22;
  tm.tm_hour = 7;
  tm.tm_min = 5;
  tm.tm_sec = 9;
  tm.tm_isdst = -1;
  const std::time_t t = std::mktime(&tm);
  EXPECT_EQ(screenshot_name(t, {12.34f, -5.0f, 1.65f}, -90.0f),
            "wifixr-20261222-070509-e12.3n-5.0u1.6-yaw270.png");
}
