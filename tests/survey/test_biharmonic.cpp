// @brief Interpolation: exact biharmonic spline and the scalable grid solver against analytic cases.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "assets/bake/biharmonic.hpp"

using namespace wifixr::assets;

namespace {

double smooth_field(double x, double y) {
  return -65.0 + 12.0 * std::sin(x / 35.0) * std::cos(y / 45.0) + 0.02 * x;
}

std::vector<ScatteredPoint> scatter(std::size_t n, double half_m, unsigned seed, double noise_db = 0.0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-half_m, half_m);
  std::normal_distribution<double> e(0.0, 1.0);
  std::vector<ScatteredPoint> pts;
  for (std::size_t k = 0; k < n; ++k) {
    const double x = u(rng), y = u(rng);
    pts.push_back({x, y, smooth_field(x, y) + noise_db * e(rng)});
  }
  return pts;
}

struct Stats {
  double rms = 0.0, max = 0.0;
  std::size_t n = 0;
};

// Differences between two grids (or grid vs the analytic field) on nodes within `radius` of data.
template <typename F>
Stats compare(const GridSpec& g, const std::vector<float>& dist, double radius, F&& diff) {
  Stats s;
  double sum = 0.0;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      if (dist[g.index(i, j)] > radius) continue;
      const double d = diff(i, j);
      sum += d * d;
      s.max = std::max(s.max, std::fabs(d));
      ++s.n;
    }
  }
  s.rms = std::sqrt(sum / static_cast<double>(std::max<std::size_t>(1, s.n)));
  return s;
}

}  // namespace

TEST(Biharmonic, ExactSplineReproducesItsDataPoints) {
  const auto pts = scatter(300, 100.0, 1);
  for (bool trend : {false, true}) {
    auto s = BiharmonicSpline::fit(pts, 0.0, trend);
    ASSERT_TRUE(s.ok()) << s.error().message();
    double worst = 0.0;
    for (const auto& p : pts) worst = std::max(worst, std::fabs(s->evaluate(p.x_m, p.y_m) - p.value));
    EXPECT_LT(worst, 1e-6) << "trend " << trend;
  }
}

TEST(Biharmonic, GreenFunctionAndSmallCases) {
  EXPECT_DOUBLE_EQ(biharmonic_green(0.0), 0.0);
  EXPECT_NEAR(biharmonic_green(std::exp(1.0)), 0.0, 1e-12);
  EXPECT_NEAR(biharmonic_green(1.0), -1.0, 1e-12);
  // One point: constant. Coincident points are averaged, not a singular system.
  std::vector<ScatteredPoint> one = {{5, 5, -70}};
  auto s1 = BiharmonicSpline::fit(one, 0.0, false);
  ASSERT_TRUE(s1.ok());
  EXPECT_DOUBLE_EQ(s1->evaluate(100, -40), -70.0);
  std::vector<ScatteredPoint> dup = {{0, 0, -60}, {0, 0, -70}, {10, 0, -50}, {0, 10, -55}};
  auto s2 = BiharmonicSpline::fit(dup, 0.0, true);
  ASSERT_TRUE(s2.ok());
  EXPECT_NEAR(s2->evaluate(0, 0), -65.0, 1e-9);
  // Collinear points cannot fix the linear trend: it is dropped, data still reproduced.
  std::vector<ScatteredPoint> line = {{0, 0, -60}, {1, 0, -65}, {2, 0, -61}};
  auto s3 = BiharmonicSpline::fit(line, 0.0, true);
  ASSERT_TRUE(s3.ok());
  for (const auto& p : line) EXPECT_NEAR(s3->evaluate(p.x_m, p.y_m), p.value, 1e-9);
}

TEST(Biharmonic, ExactSplineReproducesASmoothFunction) {
  // 400 random samples over a 200 m square; error on a 2 m grid inside the data hull.
  const auto pts = scatter(400, 100.0, 2);
  auto s = BiharmonicSpline::fit(pts, 0.0, true);
  ASSERT_TRUE(s.ok());
  const GridSpec g = grid_covering(-90, -90, 90, 90, 2.0);
  const auto v = s->evaluate_grid(g, 2);
  const auto dist = distance_to_nearest(pts, g);
  const Stats st = compare(g, dist, 1e9,
                           [&](int i, int j) { return v[g.index(i, j)] - smooth_field(g.x_m(i), g.y_m(j)); });
  std::printf("exact vs analytic: rms %.4f dB, max %.4f dB over %zu nodes\n", st.rms, st.max, st.n);
  EXPECT_LT(st.rms, 0.05);  // stated bound: 0.05 dB RMS, 0.5 dB max for this sampling density
  EXPECT_LT(st.max, 0.5);
}

TEST(Biharmonic, GridSolverReproducesLinearFieldsExactly) {
  // Linear functions are in the null space of the thin-plate energy: any λ reproduces them.
  std::vector<ScatteredPoint> pts;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-50, 50);
  for (int k = 0; k < 200; ++k) {
    const double x = u(rng), y = u(rng);
    pts.push_back({x, y, -70.0 + 0.1 * x - 0.2 * y});
  }
  const GridSpec g = grid_covering(-50, -50, 50, 50, 1.0);
  for (double lambda : {0.0, 10.0}) {
    GridSolveOptions opt;
    opt.smoothing_m2 = lambda;
    opt.tolerance = 1e-9;
    auto v = solve_thin_plate_grid(pts, g, opt);
    ASSERT_TRUE(v.ok()) << v.error().message();
    double worst = 0.0;
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        worst =
            std::max(worst, std::fabs(v.value()[g.index(i, j)] - (-70.0 + 0.1 * g.x_m(i) - 0.2 * g.y_m(j))));
      }
    }
    EXPECT_LT(worst, 2e-3) << "lambda " << lambda;
  }
}

TEST(Biharmonic, GridSolverAgreesWithTheExactSpline) {
  const auto pts = scatter(400, 100.0, 4);
  const GridSpec g = grid_covering(-100, -100, 100, 100, 1.0);
  const auto dist = distance_to_nearest(pts, g);
  for (double lambda : {0.0, 5.0}) {
    auto exact = BiharmonicSpline::fit(pts, lambda, true);
    ASSERT_TRUE(exact.ok());
    const auto ve = exact->evaluate_grid(g, 2);
    GridSolveOptions opt;
    opt.smoothing_m2 = lambda;
    GridSolveStats stats;
    auto vg = solve_thin_plate_grid(pts, g, opt, &stats);
    ASSERT_TRUE(vg.ok());
    const Stats near =
        compare(g, dist, 15.0, [&](int i, int j) { return vg.value()[g.index(i, j)] - ve[g.index(i, j)]; });
    std::printf(
        "grid vs exact (lambda %.1f): rms %.4f dB, max %.4f dB within 15 m of data; %d levels, %d fine its\n",
        lambda, near.rms, near.max, stats.levels, stats.fine_iterations);
    EXPECT_LT(near.rms, 0.1);  // stated bound: 0.1 dB RMS and 1 dB max within 15 m of a sample
    EXPECT_LT(near.max, 1.0);
    EXPECT_EQ(stats.points_used, pts.size());
  }
}

TEST(Biharmonic, SmoothingReducesErrorOnNoisyData) {
  const auto pts = scatter(3000, 100.0, 5, 4.0);  // 4 dB noise, as real RSSI
  const GridSpec g = grid_covering(-90, -90, 90, 90, 2.0);
  auto err = [&](double lambda) {
    GridSolveOptions opt;
    opt.smoothing_m2 = lambda;
    auto v = solve_thin_plate_grid(pts, g, opt);
    EXPECT_TRUE(v.ok());
    double sum = 0.0;
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const double d = v.value()[g.index(i, j)] - smooth_field(g.x_m(i), g.y_m(j));
        sum += d * d;
      }
    }
    return std::sqrt(sum / static_cast<double>(g.count()));
  };
  const double rough = err(0.0), smooth = err(100.0);
  std::printf("noisy data: rmse vs truth %.3f dB (lambda 0), %.3f dB (lambda 100)\n", rough, smooth);
  EXPECT_LT(smooth, 0.6 * rough);
  EXPECT_LT(smooth, 1.0);
}

TEST(Biharmonic, DistanceToNearestMatchesBruteForce) {
  const auto pts = scatter(50, 60.0, 6);
  const GridSpec g = grid_covering(-80, -80, 80, 80, 2.0);
  const auto d = distance_to_nearest(pts, g);
  double worst = 0.0;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      double best = 1e30;
      for (const auto& p : pts) best = std::min(best, std::hypot(p.x_m - g.x_m(i), p.y_m - g.y_m(j)));
      worst = std::max(worst, std::fabs(d[g.index(i, j)] - best));
    }
  }
  EXPECT_LE(worst, g.cell_m);
  EXPECT_TRUE(std::isinf(distance_to_nearest({}, g)[0]));
}

TEST(Biharmonic, BadInputsAreErrors) {
  const GridSpec g = grid_covering(0, 0, 10, 10, 1.0);
  EXPECT_FALSE(solve_thin_plate_grid({}, g, {}).ok());
  std::vector<ScatteredPoint> outside = {{100, 100, -50}};
  EXPECT_FALSE(solve_thin_plate_grid(outside, g, {}).ok());
  GridSolveOptions neg;
  neg.smoothing_m2 = -1;
  std::vector<ScatteredPoint> one = {{5, 5, -50}};
  EXPECT_FALSE(solve_thin_plate_grid(one, g, neg).ok());
  auto single = solve_thin_plate_grid(one, g, {});
  ASSERT_TRUE(single.ok());
  EXPECT_NEAR(single.value()[g.index(2, 9)], -50.0, 1e-3);  // one sample: flat field
  EXPECT_FALSE(BiharmonicSpline::fit({}, 0.0, false).ok());
}
