// @brief The bake's hold-out evaluation on a simulated survey that behaves like a real walk,
// judged twice: against the held-out scans as logged (what a real walk offers) and against the
// simulator's ground truth (what a planner needs the layers to show). Label `eval`: the main
// suite runs it, the sanitizer pass does not (its per-AP grid solves take minutes unoptimised).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "assets/bake/evaluate.hpp"
#include "assets/survey/simulate.hpp"

using namespace wifixr::assets;
namespace fs = std::filesystem;

namespace {
const GeoPoint kOrigin{38.9869, -76.9426, 0.0};
}  // namespace

// On WiGLE-like files (a BSSID gets a row only when its reading changed):
//  - the real walk's finding holds: the per-AP maximum predicts held-out scans worse than IDW
//    and too high;
//  - the held-out scans under-report the signal there: the truth itself scores far above them;
//  - without held readings the bake under-reports the truth by several dB; with the automatic
//    hold the per-BSSID bake (the default) is within 0.85x of IDW of the same scan values against
//    the truth (the target), and of the bake without.
// Figures are printed; bounds are on the simulated truth and hold-out, never on timings.
TEST(ScanBake, OnARealisticSurveyTheBakeFollowsTheTruthAndThePerApMaximumMissesTheScans) {
  const fs::path dir = fs::path(WIFIXR_TEST_OUTPUT_DIR) / "realistic_eval";
  fs::remove_all(dir);
  SurveyCampus campus = default_survey_campus(kOrigin, 300.0, 2);
  SimulationOptions o = SimulationOptions::realistic();
  o.indoor_ap_floor_m2 = 6000.0;
  o.sessions = 4;  // two routes, two phones
  auto sim = simulate_survey(campus, o, dir);
  ASSERT_TRUE(sim.ok()) << sim.error().message();
  EvalOptions e;
  e.pipeline.bake.cell_m = 4.0;
  e.pipeline.area = BakeArea{campus.origin, campus.min_x_m, campus.min_y_m, campus.max_x_m, campus.max_y_m};
  e.predictors = {"bake", "ap-max", "idw", "mean", "truth"};
  e.truth = sim->truth_file;
  auto r = evaluate_bake(sim->csv_files, e);
  ASSERT_TRUE(r.ok()) << r.error().message();
  std::printf("%zu BSSIDs\n%s", sim->access_points.size(), format_eval(r.value()).c_str());
  EvalOptions logged = e;
  logged.pipeline.bake.scan.hold = ReadingHold{};
  logged.predictors = {"bake"};
  auto r0 = evaluate_bake(sim->csv_files, logged);
  ASSERT_TRUE(r0.ok()) << r0.error().message();
  std::printf("without held readings:\n%s", format_eval(r0.value()).c_str());

  const auto& bake = r->scores[0];
  const auto& ap_max = r->scores[1].pooled;
  const auto& idw = r->scores[2];
  const auto& truth = r->scores[4].pooled;
  const auto& bake_logged = r0->scores[0].vs_truth;
  EXPECT_GT(bake.pooled.n, 300u);
  EXPECT_GT(ap_max.rmse_db, idw.pooled.rmse_db);
  EXPECT_GT(ap_max.bias_db, 1.0);
  EXPECT_GT(truth.bias_db, 3.0);
  EXPECT_LT(bake_logged.bias_db, -2.0);  // -3.35 dB measured (2026-12-22)
  // The per-BSSID bake, held: 4.71 / -2.06 dB against the truth, IDW 6.21 / -2.91, the bake
  // without held readings 6.19; the scan-kriging bake of scan maxima was 5.90 / -3.00 (0.95x IDW).
  EXPECT_LT(bake.vs_truth.rmse_db, 0.85 * idw.vs_truth.rmse_db);
  EXPECT_LT(bake.vs_truth.rmse_db, 0.85 * bake_logged.rmse_db);
  EXPECT_LT(std::abs(bake.vs_truth.bias_db), 2.75);
}
