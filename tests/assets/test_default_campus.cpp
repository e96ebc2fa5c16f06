// @brief The default campus as a first run makes it: generated (and its survey baked) once into
// the cache folder, and the same files for the same generator version. Each generates the whole
// campus, so they run in the optimised suite only (label campus; about 54 s each under ASan).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "assets/generate/campus_generator.hpp"
#include "assets/generate/default_campus.hpp"
#include "assets/scene/scene.hpp"
#include "test_util.hpp"

namespace wifixr::assets {
namespace {

namespace fs = std::filesystem;

TEST(DefaultCampus, GeneratedOnceIntoTheConfiguredFolder) {
  const fs::path dir = test::scratch_dir() / "cache" / "campus";
  ASSERT_EQ(::setenv("WIFIXR_CAMPUS_DIR", dir.c_str(), 1), 0);
  EXPECT_EQ(default_campus_dir(), dir);
  auto first = ensure_default_campus();
  ASSERT_TRUE(first.ok()) << first.error().message();
  EXPECT_EQ(*first, dir / "scene.json");
  EXPECT_TRUE(load_scene(*first).ok());
  EXPECT_TRUE(test::read_text(dir / "buildings.glb") ==
              test::read_text(test::seed1_campus().parent_path() / "buildings.glb"))
      << "the default campus is seed 1";
  // No temporary folder is left behind.
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.parent_path())) ++entries;
  EXPECT_EQ(entries, 1);
  // A second call reuses it.
  const auto stamp = fs::last_write_time(dir / "map.png");
  auto second = ensure_default_campus();
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(fs::last_write_time(dir / "map.png"), stamp);
  ::unsetenv("WIFIXR_CAMPUS_DIR");
}

// Guards the default-campus cache: the same version must always mean the same files.
TEST(DefaultCampus, FingerprintMatchesVersion) {
  const fs::path dir = fs::path(WIFIXR_TEST_OUTPUT_DIR) / ("fingerprint-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  auto generated = generate_campus(dir, default_campus_options());
  ASSERT_TRUE(generated.ok()) << generated.error().message();
  std::uint64_t h = 1469598103934665603ull;
  std::vector<std::string> names = {"scene.json", "buildings.glb", "tree.glb", "map.png", "trees.csv"};
  std::vector<std::string> sessions;
  for (const auto& e : fs::directory_iterator(dir / "survey")) {
    if (e.path().extension() == ".csv") sessions.push_back("survey/" + e.path().filename().string());
  }
  std::sort(sessions.begin(), sessions.end());
  EXPECT_EQ(sessions.size(), 6u) << "six survey sessions";
  names.insert(names.end(), sessions.begin(), sessions.end());
  for (const auto& name : names) {
    std::ifstream in(dir / name, std::ios::binary);
    ASSERT_TRUE(in) << name;
    for (char c; in.get(c);) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  }
  fs::remove_all(dir);
  EXPECT_EQ(h, kDefaultCampusFingerprint)
      << "the generator's output changed: bump kCampusGeneratorVersion and set kDefaultCampusFingerprint to "
      << h << "ull in assets/include/assets/generate/campus_generator.hpp (and re-approve the scene goldens)";
}

}  // namespace
}  // namespace wifixr::assets
