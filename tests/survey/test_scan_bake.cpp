// @brief Scan-kriging bake: scans and their maxima, device offsets, kriging, censored
// non-detections, and the hold-out evaluation on a survey that behaves like a real walk.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <random>

#include "assets/bake/evaluate.hpp"
#include "assets/bake/pipeline.hpp"
#include "assets/bake/scan_bake.hpp"
#include "assets/survey/simulate.hpp"

using namespace wifixr::assets;
namespace fs = std::filesystem;

namespace {

const GeoPoint kOrigin{38.9869, -76.9426, 0.0};

Sample row(const EnuFrame& f, double x, double y, Bssid bssid, const std::string& ssid, double dbm,
           std::uint32_t file, std::int64_t t) {
  const GeoPoint g = f.to_geo({x, y, 0});
  Sample s;
  s.bssid = bssid;
  s.ssid = ssid;
  s.channel = 6;
  s.band = Band::k2g4;
  s.rssi_dbm = dbm;
  s.lat_deg = g.lat_deg;
  s.lon_deg = g.lon_deg;
  s.file_index = file;
  s.time_unix_s = t;
  s.time_known = true;
  return s;
}

std::vector<std::array<double, 2>> enu_of(const std::vector<Sample>& v) {
  return samples_to_enu(v, EnuFrame(kOrigin), 1);
}

}  // namespace

TEST(ScanBake, AScanIsOneFileTimeAndFixAndItsValueTheStrongestBssid) {
  const EnuFrame f(kOrigin);
  std::vector<Sample> v = {row(f, 0, 0, 1, "net", -80, 0, 100), row(f, 0, 0, 2, "net", -70, 0, 100),
                           row(f, 0, 0, 3, "other", -60, 0, 100), row(f, 0, 0, 1, "net", -75, 1, 100),
                           row(f, 5, 0, 1, "net", -85, 0, 103)};
  const auto nets = group_networks(v, NetworkKey::kSsid, {});
  const ScanTable t = build_scans(v, enu_of(v), nets, {"phone", "phone"});
  EXPECT_EQ(t.scans.size(), 3u);    // (file 0, t 100), (file 1, t 100), (file 0, t 103)
  EXPECT_EQ(t.devices.size(), 1u);  // both files name the same model
  std::size_t net = nets.networks[0].ssid == "net" ? 0 : 1;
  ASSERT_EQ(t.heard[net].size(), 3u);
  EXPECT_FLOAT_EQ(t.heard[net][0].dbm, -70.0f);  // strongest of BSSIDs 1 and 2
  EXPECT_EQ(t.heard[1 - net].size(), 1u);
}

// WiGLE logs a BSSID only when its reading changed: with a hold, its last row counts in the
// file's later scans, within the time and distance, until its next row; never in another file.
TEST(ScanBake, AHeldReadingCountsInLaterScansOfItsFileUntilTheNextRowOrTheLimits) {
  const EnuFrame f(kOrigin);
  std::vector<Sample> v = {
      row(f, 0, 0, 1, "net", -60, 0, 100),     // BSSID 1 logged once at t 100
      row(f, 5, 0, 2, "net", -90, 0, 103),     // scan t 103, 5 m on: 1 is held (-60 > -90)
      row(f, 50, 0, 3, "other", -70, 0, 106),  // t 106, 50 m away: beyond 30 m, not held
      row(f, 6, 0, 3, "other", -70, 0, 130),   // t 130: beyond 15 s of both rows, not held
      row(f, 4, 0, 1, "net", -80, 0, 109),     // 1's next row: the hold of -60 ends here
      row(f, 4, 0, 3, "other", -70, 0, 112),   // t 112: 1 held at -80
      row(f, 0, 0, 3, "other", -70, 1, 104),   // another file: nothing held from file 0
  };
  const auto nets = group_networks(v, NetworkKey::kSsid, {});
  const std::size_t net = nets.networks[0].ssid == "net" ? 0 : 1;
  const auto enu = enu_of(v);
  auto value_at = [&](const ScanTable& t, std::uint32_t file, std::int64_t time) -> std::optional<float> {
    for (const ScanValue& h : t.heard[net]) {
      const Scan& s = t.scans[h.scan];
      if (s.file_index == file && s.time_unix_s == time) return h.dbm;
    }
    return std::nullopt;
  };
  const ScanTable logged = build_scans(v, enu, nets, {"p", "p"});
  EXPECT_EQ(value_at(logged, 0, 103), -90.0f);
  EXPECT_FALSE(value_at(logged, 0, 112));
  const ScanTable held = build_scans(v, enu, nets, {"p", "p"}, ReadingHold{15.0, 30.0});
  EXPECT_EQ(value_at(held, 0, 100), -60.0f);
  EXPECT_EQ(value_at(held, 0, 103), -60.0f);
  EXPECT_FALSE(value_at(held, 0, 106));
  EXPECT_FALSE(value_at(held, 0, 130));
  EXPECT_EQ(value_at(held, 0, 109), -80.0f);
  EXPECT_EQ(value_at(held, 0, 112), -80.0f);
  EXPECT_FALSE(value_at(held, 1, 104));
}

// The automatic hold is on for files that log a BSSID only when it changed, off for a scanner
// that logs everything it hears.
TEST(ScanBake, TheAutomaticHoldFollowsHowTheFilesWereLogged) {
  SurveyCampus campus = default_survey_campus(kOrigin, 300.0, 2);
  for (const bool changes_only : {false, true}) {
    const fs::path dir = fs::path(WIFIXR_TEST_OUTPUT_DIR) / (changes_only ? "hold_changes" : "hold_all");
    fs::remove_all(dir);
    SimulationOptions o = SimulationOptions::realistic();
    o.indoor_ap_floor_m2 = 6000.0;
    o.sessions = 2;
    o.session_s = 240.0;
    o.log_changes_only = changes_only;
    o.detect_p_max = changes_only ? o.detect_p_max : 1.0;
    auto sim = simulate_survey(campus, o, dir);
    ASSERT_TRUE(sim.ok()) << sim.error().message();
    auto survey = read_surveys(sim->csv_files, {});
    ASSERT_TRUE(survey.ok()) << survey.error().message();
    std::vector<Sample> samples = survey->samples;
    merge_duplicate_samples(samples);
    const auto nets = group_networks(samples, NetworkKey::kSsidChannel, {});
    BakeOptions b;
    b.file_devices = survey_devices(survey.value());
    const ScanModel m = fit_scan_model(samples, enu_of(samples), nets, b);
    if (changes_only) {
      EXPECT_LT(m.detection_p_max, kChangesOnlyLoggingRate);
      EXPECT_EQ(m.hold.seconds, kAutoReadingHold.seconds);
      EXPECT_EQ(m.hold.metres, kAutoReadingHold.metres);
    } else {
      EXPECT_GT(m.detection_p_max, kChangesOnlyLoggingRate);
      EXPECT_FALSE(m.hold.on());
    }
  }
}

TEST(ScanBake, DeviceOffsetsAreRecoveredFromColocatedReadings) {
  const EnuFrame f(kOrigin);
  const double truth[] = {+3.0, 0.0, -3.0};
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 2.0);
  std::vector<Sample> v;
  for (int k = 0; k < 300; ++k) {
    const double x = (k % 30) * 8.0, y = (k / 30) * 8.0;
    const double field = -60.0 - 0.1 * x;
    for (std::uint32_t d = 0; d < 3; ++d) {
      v.push_back(row(f, x + 1.0 * d, y, 7, "net", field + truth[d] + noise(rng), d, 1000 + k));
    }
  }
  const auto nets = group_networks(v, NetworkKey::kSsid, {});
  const auto enu = enu_of(v);
  const ScanTable t = build_scans(v, enu, nets, {"A", "B", "C"});
  const auto off = estimate_device_offsets(v, enu, t, nets);
  ASSERT_EQ(off.size(), 3u);
  for (std::size_t d = 0; d < 3; ++d) EXPECT_NEAR(off[d], truth[d], 0.5) << t.devices[d];
}

TEST(Kriging, FollowsDataNearbyAndReturnsToTheMeanFarAway) {
  std::vector<KrigingPoint> pts;
  for (int i = 0; i < 20; ++i) pts.push_back({i * 5.0, 0.0, -60.0, 1.0});
  CovarianceModel m{25.0, 20.0, 1.0};
  LocalKriging k(pts, m, -80.0);
  const auto near = k.at(50.0, 1.0);
  EXPECT_NEAR(near.mean_dbm, -60.0, 1.0);
  EXPECT_LT(near.var_db2, 4.0);
  const auto far = k.at(50.0, 400.0);
  EXPECT_NEAR(far.mean_dbm, -80.0, 0.01);
  EXPECT_NEAR(far.var_db2, 25.0, 0.01);
  // Equivalent distance grows with the variance: 0 on the data, +inf with nothing known.
  EXPECT_LT(k.equivalent_distance_m(near.var_db2), 2.0);
  EXPECT_EQ(k.equivalent_distance_m(0.5), 0.0);
  EXPECT_TRUE(std::isinf(k.equivalent_distance_m(far.var_db2)));
  const double mid = k.at(50.0, 30.0).var_db2;
  EXPECT_GT(k.equivalent_distance_m(mid), 10.0);
  EXPECT_LT(k.equivalent_distance_m(mid), 60.0);
}

TEST(Kriging, FittedCovarianceFindsTheNoiseAndTheRange) {
  // Walk lines through a field of exponential covariance (an Ornstein–Uhlenbeck process along
  // each line: sill 25 dB², range 20 m), read twice at each place with 3 dB noise (two phones
  // walking together): the fit finds the nugget near 9 dB² and the range near 20 m.
  std::mt19937 rng(3);
  std::normal_distribution<double> unit(0.0, 1.0);
  std::vector<std::vector<KrigingPoint>> nets(1);
  const double rho = std::exp(-2.0 / 20.0);
  for (int line = 0; line < 4; ++line) {
    double f = 5.0 * unit(rng);
    for (int i = 0; i < 300; ++i) {
      f = rho * f + std::sqrt(1.0 - rho * rho) * 5.0 * unit(rng);
      const double x = i * 2.0, y = line * 400.0;
      nets[0].push_back({x, y, -70.0 + f + 3.0 * unit(rng), 0.0});
      nets[0].push_back({x, y + 1.0, -70.0 + f + 3.0 * unit(rng), 0.0});
    }
  }
  const auto m = fit_covariance(nets);
  EXPECT_NEAR(m.nugget_db2, 9.0, 3.0);
  EXPECT_NEAR(m.sill_db2, 25.0, 10.0);
  EXPECT_GT(m.range_m, 10.0);
  EXPECT_LT(m.range_m, 40.0);
}

TEST(Kriging, AMissPullsDownOnlyWhereItIsASurprise) {
  DetectionModel d;
  d.sensitivity_dbm = -95.0;
  d.p_max = 0.95;
  // Predicted −80 ± 6 dB by a scanner that hears 95 % of strong APs: the miss says "weaker".
  auto site = censored_site(0, 0, -80.0, 36.0, d);
  ASSERT_TRUE(site.has_value());
  EXPECT_LT(site->value_dbm, -85.0);
  // The same prediction from WiGLE-like logging (a strong AP in 10 % of scans): a miss is no news.
  d.p_max = 0.1;
  auto weak = censored_site(0, 0, -80.0, 36.0, d);
  EXPECT_TRUE(!weak.has_value() || weak->noise_db2 > 100.0);
  // Already predicted far below the sensitivity: nothing to learn.
  d.p_max = 0.95;
  auto low = censored_site(0, 0, -120.0, 4.0, d);
  EXPECT_TRUE(!low.has_value() || low->noise_db2 > 1000.0);
}

TEST(ScanBake, ScansThatHeardNothingHoldTheLayerDown) {
  // One network heard in the west only; a second network's scans cover the east, where the
  // first was never heard by a scanner that hears everything: the layer must drop there.
  const EnuFrame f(kOrigin);
  std::vector<Sample> v;
  std::int64_t t = 1000;
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < 10; ++j) {
      const double x = -100.0 + i * 5.0, y = -25.0 + j * 5.0, d = std::hypot(x + 60.0, y);
      v.push_back(row(f, x, y, 9, "other", -60 - 0.1 * std::abs(x), 0, t));
      if (d < 45.0) v.push_back(row(f, x, y, 1, "west", -50 - d + 3.0 * std::sin(0.7 * x + y), 0, t));
      ++t;
    }
  }
  const auto nets = group_networks(v, NetworkKey::kSsid, {});
  const auto enu = enu_of(v);
  BakeArea area{kOrigin, -100, -30, 100, 30};
  BakeOptions with;
  with.cell_m = 5.0;
  BakeOptions without = with;
  without.scan.non_detections = false;
  auto a = bake_layers(v, nets, area, with);
  auto b = bake_layers(v, nets, area, without);
  ASSERT_TRUE(a.ok() && b.ok());
  std::size_t west = a->layers[0].key == "west" ? 0 : 1;
  const double east_with = sample_grid(a->grid, a->values(west), 80.0, 0.0);
  const double east_without = sample_grid(b->grid, b->values(west), 80.0, 0.0);
  EXPECT_LT(east_with, east_without - 5.0) << east_with << " vs " << east_without;
  EXPECT_NEAR(sample_grid(a->grid, a->values(west), -60.0, 0.0), -50.0, 4.0);  // data kept in the west
}

// Two BSSIDs of one network with the same mean field, both heard in every scan with independent
// 4 dB fading: a scan's maximum runs σ/√π ≈ 2.3 dB above the mean, so kriging scan maxima is
// biased high; smoothing each BSSID before the maximum is not.
TEST(ScanBake, PerBssidFieldsTakeTheMaximumAfterTheFadingIsSmoothed) {
  const EnuFrame f(kOrigin);
  std::mt19937 rng(3);
  std::normal_distribution<double> fade(0.0, 4.0);
  std::vector<Sample> v;
  std::int64_t t = 1000;
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 20; ++j, ++t) {
      const double x = -50.0 + i * 5.0, y = -50.0 + j * 5.0;
      v.push_back(row(f, x, y, 1, "net", std::round(-70.0 + fade(rng)), 0, t));
      v.push_back(row(f, x, y, 2, "net", std::round(-70.0 + fade(rng)), 0, t));
    }
  }
  const auto nets = group_networks(v, NetworkKey::kSsid, {});
  const BakeArea area{kOrigin, -50, -50, 50, 50};
  BakeOptions per_bssid;
  per_bssid.cell_m = 5.0;
  ASSERT_EQ(per_bssid.method, BakeMethod::kBssidKriging);  // the default
  BakeOptions scan_max = per_bssid;
  scan_max.method = BakeMethod::kScanKriging;
  auto a = bake_layers(v, nets, area, per_bssid);
  auto b = bake_layers(v, nets, area, scan_max);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->layers[0].method, "bssid-kriging");
  auto mean_of = [](const BakedLayers& l) {
    double sum = 0;
    for (std::size_t c = 0; c < l.grid.count(); ++c) sum += l.values(0)[c];
    return sum / static_cast<double>(l.grid.count());
  };
  std::printf("mean layer: per-BSSID %.2f dBm, scan maxima %.2f dBm (the mean field: -70)\n", mean_of(*a),
              mean_of(*b));
  EXPECT_NEAR(mean_of(*a), -70.0, 1.0);
  EXPECT_GT(mean_of(*b), -69.0);
}

// A BSSID's field counts only within its reach; where two reach, the stronger wins.
TEST(ScanBake, TheBssidMaximumUsesOnlyFieldsThatReachTheNode) {
  const CovarianceModel cov{40.0, 20.0, 4.0};
  std::vector<BssidField> fields(2);
  fields[0].field = LocalKriging({{0, 0, -60.0, 4.0}}, cov, -60.0);
  fields[1].field = LocalKriging({{30, 0, -80.0, 4.0}}, cov, -80.0);
  fields[1].x0_m = fields[1].x1_m = 30.0;
  GridSpec lat;
  lat.x0_m = -100;
  lat.y0_m = 0;
  lat.cell_m = 10;
  lat.nx = 21;
  lat.ny = 1;
  const auto m = bssid_maximum(fields, lat, 25.0, 1);
  auto at = [&](double x) {
    return m[static_cast<std::size_t>(lat.index(static_cast<int>((x + 100) / 10), 0))];
  };
  EXPECT_NEAR(at(0), -60.0, 0.5);    // both reach; the stronger
  EXPECT_NEAR(at(50), -80.0, 0.5);   // 50 m from the first: only the second reaches
  EXPECT_TRUE(std::isnan(at(-50)));  // neither
  EXPECT_TRUE(std::isnan(at(100)));
  EXPECT_EQ(parse_bake_method("bssid-kriging"), BakeMethod::kBssidKriging);
}

TEST(EvalBake, NeedsTwoFilesForFileFoldsAndSharedNetworks) {
  const fs::path dir = fs::path(WIFIXR_TEST_OUTPUT_DIR) / "eval_errors";
  fs::create_directories(dir);
  const std::string header =
      "WigleWifi-1.4,appRelease=test,model=P,release=1,device=d,display=d,board=b,brand=b\n"
      "MAC,SSID,AuthMode,FirstSeen,Channel,RSSI,CurrentLatitude,CurrentLongitude,AltitudeMeters,"
      "AccuracyMeters,Type\n";
  auto write = [&](const char* name, const char* ssid, double lat0) {
    std::string text = header;
    for (int k = 0; k < 10; ++k) {
      char line[256];
      std::snprintf(line, sizeof line,
                    "aa:bb:cc:00:00:0%d,%s,[ESS],2026-04-14 10:00:%02d,6,-70,%.6f,-76.9426,10,5,WIFI\n",
                    k % 3, ssid, k, lat0 + 0.0001 * k);
      text += line;
    }
    std::FILE* fp = std::fopen((dir / name).c_str(), "w");
    std::fputs(text.c_str(), fp);
    std::fclose(fp);
    return dir / name;
  };
  const auto a = write("a.csv", "alpha", 38.9869), b = write("b.csv", "beta", 38.9870);
  EvalOptions e;
  auto one = evaluate_bake({a}, e);
  ASSERT_FALSE(one.ok());
  EXPECT_NE(one.error().message().find("at least two survey files"), std::string::npos)
      << one.error().message();
  auto disjoint = evaluate_bake({a, b}, e);
  ASSERT_FALSE(disjoint.ok());
  EXPECT_NE(disjoint.error().message().find("nothing to score"), std::string::npos)
      << disjoint.error().message();
  e.predictors = {"bake", "magic"};
  auto unknown = evaluate_bake({a, b}, e);
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message().find("unknown predictor 'magic'"), std::string::npos);
}
