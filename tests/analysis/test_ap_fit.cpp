// @brief Access-point estimates: exact recovery on clean log-distance data with outliers, and
// the median position error on a simulated survey of the generated campus (known APs).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "assets/analysis/ap_fit.hpp"
#include "assets/generate/campus_generator.hpp"
#include "assets/survey/simulate.hpp"
#include "assets/survey/wigle_reader.hpp"

namespace fs = std::filesystem;
using namespace wifixr::assets;

TEST(ApFit, RecoversPositionPowerAndExponentDespiteOutliers) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> where(-100.0, 100.0), unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 3.0);
  const glm::dvec2 ap{37.0, -12.0};
  std::vector<glm::dvec2> pts;
  std::vector<double> rssi;
  for (int k = 0; k < 600; ++k) {
    const glm::dvec2 p{where(rng), where(rng)};
    const double d =
        std::sqrt(std::max(1.0, (p.x - ap.x) * (p.x - ap.x) + (p.y - ap.y) * (p.y - ap.y) + 4.0));
    double r = -40.0 - 28.0 * std::log10(d) + noise(rng);
    if (unit(rng) < 0.1) r -= 25.0;  // 10 % of samples behind something: outliers
    pts.push_back(p);
    rssi.push_back(r);
  }
  auto fit = fit_access_point(pts, rssi);
  ASSERT_TRUE(fit.ok()) << fit.error().message();
  EXPECT_LT(std::hypot(fit->position_m.x - ap.x, fit->position_m.y - ap.y), 2.0);
  EXPECT_NEAR(fit->exponent, 2.8, 0.2);
  EXPECT_NEAR(fit->p1m_dbm, -40.0, 2.0);
  EXPECT_NEAR(fit->residual_db, 3.0, 1.0) << "robust σ ignores the outliers";
  EXPECT_GT(fit->uncertainty_m, 0.0);
  EXPECT_LT(fit->uncertainty_m, 3.0);
}

TEST(ApFit, TooFewSamplesIsAnError) {
  auto fit = fit_access_point({{0, 0}, {1, 1}}, {-50, -60});
  ASSERT_FALSE(fit.ok());
  EXPECT_NE(fit.error().message().find("at least 4 samples"), std::string::npos);
}

// One survey's 16 APs give a noisy median (9 to 140 m over seeds 1..6, since an AP far from
// every walked path is placed by its few weak readings); three surveys pooled give a stable one.
TEST(ApFit, MedianErrorOnTheSimulatedDefaultCampusSurvey) {
  auto campus = generated_survey_campus(CampusOptions{});
  ASSERT_TRUE(campus.ok()) << campus.error().message();
  std::vector<double> errors;
  std::size_t aps_total = 0;
  for (const std::uint64_t seed : {1, 2, 3}) {
    SimulationOptions o;  // the default campus's survey: six 15-minute sessions, two receivers
    o.seed = seed;
    o.truth_cell_m = 50.0;  // the truth grid is not used here
    const fs::path dir = fs::path(WIFIXR_TEST_OUTPUT_DIR) / ("apfit-" + std::to_string(::getpid()));
    auto sim = simulate_survey(*campus, o, dir);
    ASSERT_TRUE(sim.ok()) << sim.error().message();
    auto survey = read_surveys(sim->csv_files, {});
    ASSERT_TRUE(survey.ok()) << survey.error().message();
    // The planner knows the buildings: the fit models their walls (the simulator's loss figures).
    const PropagationModel walls(campus->buildings, propagation_params(o));
    ApFitOptions fit;
    fit.walls = &walls;
    const auto aps = estimate_access_points(survey->samples, EnuFrame(campus->origin), fit);
    std::vector<double> these;
    for (const auto& truth : sim->access_points) {
      auto e =
          std::find_if(aps.begin(), aps.end(), [&](const ApEstimate& a) { return a.bssid == truth.bssid; });
      if (e == aps.end()) continue;
      these.push_back(std::hypot(e->position_m.x - truth.position_m.x, e->position_m.y - truth.position_m.y));
      EXPECT_EQ(e->ssid, truth.ssid);
      EXPECT_EQ(e->channel, truth.channel);
    }
    EXPECT_GE(these.size(), sim->access_points.size() * 3 / 4) << "most APs are heard often enough to fit";
    aps_total += sim->access_points.size();
    std::sort(these.begin(), these.end());
    std::printf("seed %llu: %zu of %zu APs fitted, median position error %.1f m, worst %.1f m\n",
                static_cast<unsigned long long>(seed), these.size(), sim->access_points.size(),
                these.empty() ? 0.0 : these[these.size() / 2], these.empty() ? 0.0 : these.back());
    errors.insert(errors.end(), these.begin(), these.end());
    fs::remove_all(dir);
  }
  std::sort(errors.begin(), errors.end());
  const double median = errors[errors.size() / 2];
  std::printf(
      "AP fit on three simulated default-campus surveys: %zu of %zu APs fitted, median position error "
      "%.1f m\n",
      errors.size(), aps_total, median);
  EXPECT_LT(median, 30.0);  // 22.1 m measured (seeds 1..3: 37.6, 9.4, 26.2 m)
}
