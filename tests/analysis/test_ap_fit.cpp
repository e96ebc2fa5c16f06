// @brief Access-point estimates: exact recovery on clean log-distance data with outliers (the
// accuracy on simulated surveys is in test_ap_fit_accuracy.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "assets/analysis/ap_fit.hpp"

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
