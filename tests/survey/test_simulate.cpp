// @brief Survey simulator: deterministic WiGLE 1.6 output the reader accepts, the paper's channel
// plan, and the radio model's distance, wall and shadowing behaviour.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <random>
#include <set>

#include "assets/survey/networks.hpp"
#include "assets/survey/simulate.hpp"
#include "assets/survey/wigle_reader.hpp"

namespace fs = std::filesystem;
using namespace wifixr::assets;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

SimulationOptions quick() {
  SimulationOptions o;
  o.session_s = 150.0;
  o.truth_cell_m = 6.0;
  return o;
}

}  // namespace

TEST(SurveySimulator, WritesSixSessionsOfTwoReceiversThatTheReaderAccepts) {
  const SurveyCampus campus = default_survey_campus();
  const fs::path dir = fs::path(WIFIXR_TEST_OUTPUT_DIR) / "sim_a";
  auto sim = simulate_survey(campus, quick(), dir);
  ASSERT_TRUE(sim.ok()) << sim.error().message();
  ASSERT_EQ(sim->csv_files.size(), 6u);
  EXPECT_EQ(sim->csv_files[0].filename(), "session1_receiverA.csv");
  EXPECT_EQ(sim->csv_files[1].filename(), "session2_receiverB.csv");

  auto survey = read_surveys(sim->csv_files);
  ASSERT_TRUE(survey.ok()) << survey.error().message();
  const Survey& s = survey.value();
  for (const auto& f : s.files) EXPECT_EQ(f.version, "1.6");
  EXPECT_GT(s.stats.skipped_non_wifi, 0u);  // BLE rows mixed in
  EXPECT_EQ(s.stats.rejected_total(),
            s.stats.rejected.count("poor_accuracy") ? s.stats.rejected.at("poor_accuracy") : 0u);
  EXPECT_EQ(s.stats.rows, sim->wifi_rows + s.stats.skipped_non_wifi);
  EXPECT_GT(s.stats.kept, 900u);  // 900 scans: on average more than one AP heard per scan

  const auto nets = group_networks(s.samples, NetworkKey::kSsidChannel, {});
  std::set<int> ch24, ch5;
  bool multi_bssid = false;
  for (const auto& n : nets.networks) {
    (n.band == Band::k2g4 ? ch24 : ch5).insert(n.channel);
    multi_bssid = multi_bssid || n.access_points.size() > 1;
  }
  EXPECT_EQ(ch24, (std::set<int>{1, 4, 6, 9, 11}));
  EXPECT_GE(ch5.size(), 2u);
  EXPECT_TRUE(multi_bssid);
  bool quoted_ssid = false;
  for (const auto& smp : s.samples) quoted_ssid = quoted_ssid || smp.ssid == "Lab, Net \"B\"";
  EXPECT_TRUE(quoted_ssid);

  auto truth = read_layers(sim->truth_file);
  ASSERT_TRUE(truth.ok()) << truth.error().message();
  EXPECT_EQ(truth->layers.size(), 8u);
  EXPECT_EQ(truth->layers[0].method, "ground-truth");
  for (float v : truth->values_dbm) {
    ASSERT_GE(v, -130.0f);
    ASSERT_LE(v, 0.0f);
  }
}

TEST(SurveySimulator, SameSeedGivesIdenticalFilesAndAnotherSeedDoesNot) {
  const SurveyCampus campus = default_survey_campus();
  SimulationOptions o = quick();
  o.sessions = 2;
  const fs::path a = fs::path(WIFIXR_TEST_OUTPUT_DIR) / "sim_b1",
                 b = fs::path(WIFIXR_TEST_OUTPUT_DIR) / "sim_b2",
                 c = fs::path(WIFIXR_TEST_OUTPUT_DIR) / "sim_b3";
  ASSERT_TRUE(simulate_survey(campus, o, a).ok());
  ASSERT_TRUE(simulate_survey(campus, o, b).ok());
  EXPECT_EQ(slurp(a / "session1_receiverA.csv"), slurp(b / "session1_receiverA.csv"));
  EXPECT_EQ(slurp(a / "truth.wfl"), slurp(b / "truth.wfl"));
  o.seed = 2;
  ASSERT_TRUE(simulate_survey(campus, o, c).ok());
  EXPECT_NE(slurp(a / "session1_receiverA.csv"), slurp(c / "session1_receiverA.csv"));
}

TEST(SurveySimulator, RadioModelFallsWithDistanceAndWalls) {
  SurveyCampus open;
  open.origin = {38.9869, -76.9426, 0.0};
  SimulationOptions o;
  o.shadowing_sigma_db = 0.0;
  const RadioModel free_space(open, o);
  const auto& ap = free_space.access_points()[0];
  const double at10 = free_space.rssi_dbm(0, ap.position_m.x + 10, ap.position_m.y);
  const double at100 = free_space.rssi_dbm(0, ap.position_m.x + 100, ap.position_m.y);
  // Log-distance: 10·n dB per decade, up to the height difference's effect at 10 m.
  EXPECT_NEAR(at10 - at100, 10.0 * o.path_loss_exponent, 1.0);

  // One building around the AP: one wall crossing plus the indoor metres.
  SurveyCampus walled = open;
  walled.buildings.push_back({{{-20, -20}, {20, -20}, {20, 20}, {-20, 20}}, 10.0});
  const RadioModel inside(walled, o);
  const auto& ap2 = inside.access_points()[0];
  SimulationOptions no_walls = o;
  no_walls.wall_loss_2g4_db = 0.0;
  no_walls.indoor_loss_db_per_m = 0.0;
  const RadioModel bare(walled, no_walls);
  const double loss = bare.rssi_dbm(0, 60, 0) - inside.rssi_dbm(0, 60, 0);
  // The ray to (60, 0) leaves the 40 m box through its east wall x = 20.
  const double xa = ap2.position_m.x, ya = ap2.position_m.y;
  const double indoor_m = (20.0 - xa) * std::hypot(60.0 - xa, ya) / (60.0 - xa);
  EXPECT_NEAR(loss, o.wall_loss_2g4_db + o.indoor_loss_db_per_m * indoor_m, 1e-6);
  EXPECT_GT(loss, o.wall_loss_2g4_db);

  // Shadowing has the configured spread over many points.
  SimulationOptions shadowed;
  const RadioModel sh(open, shadowed);
  const RadioModel flat(open, o);
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int k = 0; k < 4000; ++k) {
    const double x = -500 + (k % 63) * 16.3, y = -500 + (k / 63) * 15.7;
    const double d = flat.rssi_dbm(0, x, y) - sh.rssi_dbm(0, x, y);
    sum += d;
    sum2 += d * d;
    ++n;
  }
  const double sd = std::sqrt(sum2 / n - (sum / n) * (sum / n));
  EXPECT_NEAR(sd, 4.0, 1.0);
}

TEST(SurveySimulator, GpsErrorMatchesTheReportedAccuracy) {
  GpsErrorModel gps(42, 1.0);
  int within = 0, n = 0, bad = 0;
  double min_acc = 1e9, max_acc = 0.0;
  for (int k = 0; k < 200000; ++k) {
    const auto f = gps.next();
    min_acc = std::min(min_acc, f.accuracy_m);
    max_acc = std::max(max_acc, f.accuracy_m);
    if (f.accuracy_m > 25.0) {
      ++bad;
      continue;
    }
    within += std::hypot(f.east_m, f.north_m) <= f.accuracy_m ? 1 : 0;
    ++n;
  }
  // WiGLE/Android accuracy is the 68 % radius; the error process must agree with the report.
  EXPECT_NEAR(static_cast<double>(within) / n, 0.68, 0.03);
  EXPECT_GE(min_acc, 3.0);
  EXPECT_LE(max_acc, 50.0);
  EXPECT_NEAR(bad / 200000.0, 0.01, 0.003);
}

TEST(SurveySimulator, CampusWithoutPathsIsAnError) {
  SurveyCampus c;
  auto r = simulate_survey(c, quick(), fs::path(WIFIXR_TEST_OUTPUT_DIR) / "sim_none");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().reason.find("no paths"), std::string::npos);
  EXPECT_FALSE(fs::exists(fs::path(WIFIXR_TEST_OUTPUT_DIR) / "sim_none" / "truth.wfl"));
}

// The campus's random sizes are drawn from std::mt19937_64 (specified bit for bit by the
// standard) through the simulator's own uniform draw, the top 53 bits of one output, so the same
// seed gives the same campus with every standard library. std::uniform_real_distribution, used
// before, leaves its algorithm to the library (libstdc++ rounds all 64 bits, so values differed).
TEST(SimulateSurvey, CampusDrawsAreDefinedByTheSimulatorNotTheLibrary) {
  const SurveyCampus c = default_survey_campus({38.9869, -76.9426, 0.0}, 600.0, 4);
  ASSERT_EQ(c.buildings.size(), 16u);
  std::mt19937_64 rng(7);
  auto uni = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  const double pitch = 600.0 / 4, street = 0.25 * pitch;
  for (std::size_t k = 0; k < 4; ++k) {
    const double w = (pitch - street) * (1.0 - 0.15 * uni());
    const double d = (pitch - street) * (1.0 - 0.15 * uni());
    const double h = 8.0 + 32.0 * uni();
    const double x0 = -300.0 + double(k) * pitch + 0.5 * street, y0 = -300.0 + 0.5 * street;
    const auto& b = c.buildings[k];
    ASSERT_EQ(b.ring_m.size(), 4u);
    EXPECT_EQ(b.ring_m[1].x, x0 + w) << k;
    EXPECT_EQ(b.ring_m[2].y, y0 + d) << k;
    EXPECT_EQ(b.height_m, h) << k;
  }
}

// Entrance APs come after the indoor and outdoor ones (the same draws as without them), stand
// just outside a footprint's wall, 3 m up, and add three radios each.
TEST(SurveySimulator, EntranceApsStandJustOutsideAWall) {
  const SurveyCampus campus = default_survey_campus();
  SimulationOptions o;
  o.deployment = ApDeployment::kCampus;
  const RadioModel base(campus, o);
  o.entrance_ap_share = 0.5;
  const RadioModel with(campus, o);
  const auto& a = base.access_points();
  const auto& b = with.access_points();
  const std::size_t entrances = std::size_t(std::lround(0.5 * double(campus.buildings.size())));
  ASSERT_EQ(b.size(), a.size() + 3 * entrances);
  const std::size_t first = a.size() - 2;  // before the two lab APs
  for (std::size_t k = 0; k < first; ++k) EXPECT_EQ(b[k].position_m, a[k].position_m) << k;
  const PropagationModel walls(campus.buildings, propagation_params(o));
  for (std::size_t k = first; k < first + 3 * entrances; ++k) {
    const glm::dvec2 p{b[k].position_m.x, b[k].position_m.y};
    EXPECT_EQ(b[k].position_m.z, 3.0) << k;
    EXPECT_FALSE(walls.indoors(p)) << k;
    double nearest = 1e9;
    for (const auto& f : campus.buildings) {
      for (std::size_t i = 0, j = f.ring_m.size() - 1; i < f.ring_m.size(); j = i++) {
        const glm::dvec2 e = f.ring_m[i] - f.ring_m[j];
        const double t = std::clamp(glm::dot(p - f.ring_m[j], e) / glm::dot(e, e), 0.0, 1.0);
        nearest = std::min(nearest, glm::length(p - (f.ring_m[j] + t * e)));
      }
    }
    EXPECT_NEAR(nearest, 1.5, 1e-6) << k;
  }
}

TEST(SurveySimulator, WithoutTruthTheSameFilesAndNoTruthFile) {
  const SurveyCampus campus = default_survey_campus();
  SimulationOptions o = quick();
  o.session_s = 60.0;
  const fs::path with = fs::path(WIFIXR_TEST_OUTPUT_DIR) / "sim_truth";
  const fs::path without = fs::path(WIFIXR_TEST_OUTPUT_DIR) / "sim_no_truth";
  fs::remove_all(without);
  auto a = simulate_survey(campus, o, with);
  o.write_truth = false;
  auto b = simulate_survey(campus, o, without);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_TRUE(b->truth_file.empty());
  EXPECT_FALSE(fs::exists(without / "truth.wfl"));
  ASSERT_EQ(a->csv_files.size(), b->csv_files.size());
  for (std::size_t k = 0; k < a->csv_files.size(); ++k)
    EXPECT_EQ(slurp(a->csv_files[k]), slurp(b->csv_files[k])) << k;
}
