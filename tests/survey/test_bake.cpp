// @brief Bake pipeline: per-AP fields combined by maximum, clamping, confidence, skipped networks.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "assets/bake/bake.hpp"

using namespace wifixr::assets;

namespace {

const GeoPoint kOrigin{38.9869, -76.9426, 0.0};

// Two APs of one SSID, 100 m apart, each with a smooth log-distance field.
double ap_field(double x, double y, double ax) {
  return -40.0 - 25.0 * std::log10(1.0 + std::hypot(x - ax, y) / 2.0);
}

std::vector<Sample> two_ap_survey(std::size_t per_ap) {
  const EnuFrame f(kOrigin);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-80, 80);
  std::vector<Sample> v;
  for (int ap = 0; ap < 2; ++ap) {
    const double ax = ap == 0 ? -50.0 : 50.0;
    for (std::size_t k = 0; k < per_ap; ++k) {
      const double x = u(rng), y = u(rng);
      if (std::fabs(x - ax) > 60) continue;  // each AP is heard only near itself
      const GeoPoint g = f.to_geo({x, y, 0});
      Sample s;
      s.bssid = 0x100 + static_cast<unsigned>(ap);
      s.ssid = "campus";
      s.channel = 6;
      s.band = Band::k2g4;
      s.rssi_dbm = ap_field(x, y, ax);
      s.lat_deg = g.lat_deg;
      s.lon_deg = g.lon_deg;
      v.push_back(s);
    }
  }
  return v;
}

BakeArea square(double half) {
  return BakeArea{kOrigin, -half, -half, half, half};
}

}  // namespace

TEST(Bake, NetworkIsTheStrongestAccessPoint) {
  const auto samples = two_ap_survey(1500);
  const auto nets = group_networks(samples, NetworkKey::kSsidChannel, {});
  ASSERT_EQ(nets.networks.size(), 1u);
  BakeOptions opt;
  opt.cell_m = 2.0;
  opt.smoothing_m2 = 1.0;
  std::vector<std::string> notes;
  auto r = bake_layers(samples, nets, square(80), opt, &notes);
  ASSERT_TRUE(r.ok()) << r.error().message();
  const BakedLayers& L = r.value();
  ASSERT_EQ(L.layers.size(), 1u);
  EXPECT_EQ(L.layers[0].bssids.size(), 2u);
  EXPECT_EQ(L.layers[0].key, "campus/ch6");
  EXPECT_EQ(L.layers[0].sample_count, samples.size());
  // Compare with max of the two true fields at nodes well inside the data.
  double sum = 0.0;
  int n = 0;
  for (int j = 0; j < L.grid.ny; ++j) {
    for (int i = 0; i < L.grid.nx; ++i) {
      const double x = L.grid.x_m(i), y = L.grid.y_m(j);
      if (std::fabs(x) > 70 || std::fabs(y) > 70) continue;
      const double truth = std::max(ap_field(x, y, -50), ap_field(x, y, 50));
      const double d = L.values(0)[L.grid.index(i, j)] - truth;
      sum += d * d;
      ++n;
    }
  }
  const double rms = std::sqrt(sum / n);
  std::printf("two-AP bake vs truth: rms %.3f dB over %d nodes\n", rms, n);
  EXPECT_LT(rms, 0.5);
  EXPECT_GT(L.layers[0].max_dbm, -50.0f);  // true peak −40 dBm at the APs, smoothed by the 2 m grid
  EXPECT_LE(L.layers[0].max_dbm, 0.0f);
  // Confidence: distance is 0-ish near data and large outside the sampled square.
  EXPECT_LT(L.distances(0)[L.grid.index(L.grid.nx / 2, L.grid.ny / 2)], 3.0f);
}

TEST(Bake, ExactMethodAndClampingAndConfidence) {
  auto samples = two_ap_survey(150);
  const auto nets = group_networks(samples, NetworkKey::kSsid, {});
  BakeOptions opt;
  opt.method = BakeMethod::kExact;
  opt.smoothing_m2 = 0.0;
  opt.cell_m = 4.0;
  opt.clamp_min_dbm = -70.0f;
  opt.clamp_max_dbm = -50.0f;
  auto r = bake_layers(samples, nets, square(200), opt);
  ASSERT_TRUE(r.ok()) << r.error().message();
  const BakedLayers& L = r.value();
  EXPECT_EQ(L.layers[0].method, "exact-v4");
  for (std::size_t c = 0; c < L.grid.count(); ++c) {
    ASSERT_GE(L.values(0)[c], -70.0f);
    ASSERT_LE(L.values(0)[c], -50.0f);
  }
  // The corner of a 400 m square is far from every sample (data lie within ±80 m).
  EXPECT_GT(L.distances(0)[0], 150.0f);
  opt.exact_max_samples = 10;
  std::vector<std::string> notes;
  auto too_many = bake_layers(samples, nets, square(200), opt, &notes);
  EXPECT_FALSE(too_many.ok());
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes[0].find("exact method's limit"), std::string::npos);
}

TEST(Bake, OneSampleNetworkIsSkippedAndNoNetworksIsAnError) {
  auto samples = two_ap_survey(300);
  Sample lone = samples.front();
  lone.ssid = "lonely";
  lone.bssid = 0x999;
  samples.push_back(lone);
  const auto nets = group_networks(samples, NetworkKey::kSsidChannel, {});
  ASSERT_EQ(nets.networks.size(), 2u);
  std::vector<std::string> notes;
  std::size_t calls = 0;
  BakeOptions opt;
  opt.progress = [&](std::size_t done, std::size_t total) {
    ++calls;
    EXPECT_LE(done, total);
  };
  auto r = bake_layers(samples, nets, square(80), opt, &notes);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->layers.size(), 1u);
  EXPECT_EQ(calls, 2u);
  std::vector<std::string> skipped;
  for (const auto& n : notes) {
    if (n.rfind("skipped", 0) == 0) skipped.push_back(n);
  }
  ASSERT_EQ(skipped.size(), 1u);
  EXPECT_NE(skipped[0].find("'lonely/ch6': 1 sample(s)"), std::string::npos) << skipped[0];

  NetworkFilter none;
  none.ssid_globs = {"nope"};
  auto empty = bake_layers(samples, group_networks(samples, NetworkKey::kSsidChannel, none), square(80), opt);
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().message().find("no networks to bake"), std::string::npos);
  BakeOptions huge;
  huge.cell_m = 0.001;
  EXPECT_FALSE(bake_layers(samples, nets, square(80), huge).ok());
}
