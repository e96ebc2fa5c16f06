// @brief The bake's hold-out evaluation on a simulated survey that behaves like a real walk:
// the per-AP maximum is worse than IDW and biased high (as on the real campus walk), the
// scan-kriging bake beats IDW without bias. Label `eval`: the main suite runs it, the sanitizer
// pass does not (its per-AP grid solves take minutes unoptimised).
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

// The finding on a real walk, kept honest on a simulated one that behaves like it: the per-AP
// maximum bake predicts held-out files worse than IDW and too high; the scan-kriging bake beats
// IDW with next to no bias. Figures are printed; bounds are on the simulated hold-out.
TEST(ScanBake, OnARealisticSurveyTheBakeBeatsIdwAndThePerApMaximumDoesNot) {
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
  e.predictors = {"bake", "ap-max", "idw", "mean"};
  auto r = evaluate_bake(sim->csv_files, e);
  ASSERT_TRUE(r.ok()) << r.error().message();
  std::printf("%zu BSSIDs\n%s", sim->access_points.size(), format_eval(r.value()).c_str());
  const auto& bake = r->scores[0].pooled;
  const auto& ap_max = r->scores[1].pooled;
  const auto& idw = r->scores[2].pooled;
  EXPECT_GT(bake.n, 300u);
  EXPECT_GT(ap_max.rmse_db, idw.rmse_db);
  EXPECT_GT(ap_max.bias_db, 1.0);
  EXPECT_LT(bake.rmse_db, idw.rmse_db);
  EXPECT_LT(std::abs(bake.bias_db), 1.0);
}
