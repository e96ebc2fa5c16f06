// @brief Smoke test of bench_walkthrough: with tiny eyes and a few frames on a generated campus it
// runs to the end and writes JSON of the documented shape. No timing is checked.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

namespace fs = std::filesystem;

TEST(BenchWalkthroughSmoke, RunsAndWritesTheResultsJson) {
  const fs::path dir =
      fs::path(WIFIXR_TEST_OUTPUT_DIR) / ("bench-walkthrough-smoke-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string gen = std::string(WIFIXR_EXE) +
                          " generate-campus --seed 5 --trees 100 --map-px 256 --out " +
                          (dir / "campus").string() + " > " + (dir / "generate.log").string() + " 2>&1";
  ASSERT_EQ(std::system(gen.c_str()), 0);
  const std::string cmd = "WIFIXR_SIMULATOR_MANIFEST=" + std::string(WIFIXR_SIMULATOR_MANIFEST) + " " +
                          BENCH_EXE + " --frames 4 --warmup 1 --eyes 48x54 --scene " +
                          (dir / "campus" / "scene.json").string() + " --json " +
                          (dir / "out.json").string() + " > " + (dir / "bench.log").string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  std::stringstream log;
  log << std::ifstream(dir / "bench.log").rdbuf();
  ASSERT_EQ(status, 0) << log.str();
  std::ifstream in(dir / "out.json");
  const auto j = nlohmann::json::parse(in, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << "not JSON:\n" << log.str();
  EXPECT_TRUE(j["device"].is_string());
  ASSERT_TRUE(j["results"].is_array());
  ASSERT_EQ(j["results"].size(), 6u) << j.dump(2);
  std::set<std::pair<std::string, std::string>> runs;  // (path, volume resolution or "off")
  for (const auto& r : j["results"]) {
    runs.insert({r["path"].get<std::string>(),
                 r["volume"].get<bool>() ? r["volume_resolution"].get<std::string>() : "off"});
    EXPECT_EQ(r["eyes"], "2x48x54");
    EXPECT_TRUE(r["median_ms"].is_number() && r["p95_ms"].is_number()) << r.dump();
    EXPECT_GT(r["frames"].get<int>(), 0) << r.dump();
  }
  EXPECT_EQ(runs, (std::set<std::pair<std::string, std::string>>{{"exterior", "auto"},
                                                                 {"exterior", "full"},
                                                                 {"exterior", "off"},
                                                                 {"interior", "auto"},
                                                                 {"interior", "full"},
                                                                 {"interior", "off"}}));
  EXPECT_TRUE(j["full_over_auto"]["interior"].is_number()) << j.dump(2);
  if (!HasFailure()) fs::remove_all(dir);
}
