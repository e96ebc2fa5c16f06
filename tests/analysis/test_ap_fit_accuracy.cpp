// @brief Access-point estimates on simulated surveys of the generated campus (known APs): the
// median position error. Label `eval`: the main suite runs it, the sanitizer pass does not (three
// surveys and their fits take over two minutes unoptimised).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "assets/analysis/ap_fit.hpp"
#include "assets/generate/campus_generator.hpp"
#include "assets/survey/simulate.hpp"
#include "assets/survey/wigle_reader.hpp"

namespace fs = std::filesystem;
using namespace wifixr::assets;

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
