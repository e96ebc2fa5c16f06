// @brief `wifixr render` with the volume: a scripted PTF image is written; bad settings exit 2 with a clear
// message.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "run_command.hpp"

namespace fs = std::filesystem;

namespace {

using CliRun = wifixr::test::CommandRun;

CliRun run(const std::string& args) {
  return wifixr::test::run_command(std::string(WIFIXR_EXE) + " render " + args);
}

// One file per process: ctest runs these cases in parallel processes.
const fs::path kOut =
    fs::path(WIFIXR_TEST_OUTPUT_DIR) / ("cli_volume_" + std::to_string(::getpid()) + ".png");

void expect_refused(const std::string& args, const std::string& message) {
  fs::remove(kOut);
  const auto r = run("--synthetic-networks --size 64x48 " + args + " --out " + kOut.string());
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
  EXPECT_FALSE(fs::exists(kOut)) << "no image for refused settings";
}

}  // namespace

TEST(CliVolume, ScriptedPtfImage) {
  fs::remove(kOut);
  const auto r =
      run("--synthetic-networks --size 96x72 --networks 0,campus-ch6 --ptf specular,silhouette --iso -75 "
          "--validation --out " +
          kOut.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(kOut));
  EXPECT_GT(fs::file_size(kOut), 1000u);
}

TEST(CliVolume, BadSettingsAreRefusedWithReasons) {
  expect_refused("--iso -5", "outside the data range");
  expect_refused("--step 0", "step must be > 0");
  expect_refused("--step 0.000001", "too small");
  expect_refused("--networks 0,7", "no network '7'");
  expect_refused("--ptf glow", "unknown PTF 'glow'");
  expect_refused("--analytic rainbow", "unknown analytic PTF");
  expect_refused("--box-top -5", "box top");
  expect_refused("--volume sideways", "unknown mode");
  expect_refused("--difference 0", "expected A,B");
}
