// @brief Survey/bake benchmark: exact vs scalable interpolation (time, hold-out RMSE) at
// N = 1k…1M, smoothing choice by blocked k-fold hold-out on the simulated campus survey (and
// RMSE against its ground truth), WiGLE parsing throughput on a 1 GB generated file, and the
// scan-kriging bake at campus scale (the generated campus's realistic survey, 1M samples) against
// the per-AP bake's cost per AP in the same run.
// Prints a table and writes JSON. Never run by ctest (figures, not assertions).
//
// usage: bench_survey [--json FILE] [--exact-max N] [--max-n N] [--parse-mb MB] [--folds K]
//                     [--lambdas a,b,c] [--networks N] [--window-margin M | --whole-grid] [--check-window]
//                     [--skip-parse] [--skip-cv] [--skip-scaling] [--skip-campus] [--tmp DIR]
// The smoothing part takes a few minutes with the defaults (5 folds, 5 lambdas, all networks);
// --folds 3 --networks 4 --lambdas 30,100,300 makes it about five times shorter.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "assets/bake/bake.hpp"
#include "assets/bake/biharmonic.hpp"
#include "assets/bake/pipeline.hpp"
#include "assets/csv/csv_reader.hpp"
#include "assets/generate/campus_generator.hpp"
#include "assets/survey/simulate.hpp"
#include "assets/survey/wigle_reader.hpp"

namespace fs = std::filesystem;
using namespace wifixr::assets;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Config {
  std::string json = "bench_survey.json";
  std::size_t exact_max = 10000;
  std::size_t max_n = 1000000;
  std::size_t parse_mb = 1024;
  int folds = 5;
  std::vector<double> lambdas = {10, 30, 100, 300, 1000};
  std::size_t networks = 0;  // 0: all
  double window_margin_m = 150.0;
  bool check_window = false;
  bool parse = true, cv = true, scaling = true, campus = true;
  fs::path tmp = fs::temp_directory_path();
  double scaling_lambda = BakeOptions{}.smoothing_m2;
};

std::ostringstream json_out;

std::string json_escape(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      out += b;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// 1. Exact vs scalable at growing N, one network (one AP of the simulated campus), 512×512 grid.
void bench_scaling(const Config& cfg) {
  const SurveyCampus campus = default_survey_campus();
  SimulationOptions so;
  const RadioModel model(campus, so);
  const std::size_t ap = 2;  // an eduroam AP
  const double cell = (campus.max_x_m - campus.min_x_m) / 511.0;
  const GridSpec grid = grid_covering(campus.min_x_m, campus.min_y_m, campus.max_x_m, campus.max_y_m, cell);
  std::printf(
      "\n== exact biharmonic vs scalable grid solver: one network, %d x %d grid (%.2f m cells), lambda %.1f "
      "m^2, "
      "2 threads ==\n",
      grid.nx, grid.ny, cell, cfg.scaling_lambda);
  std::printf("%9s | %10s %12s | %10s %12s %6s | %s\n", "N", "exact s", "holdout dB", "grid s", "holdout dB",
              "its", "|diff| dB");
  json_out << "\"scaling\": {\"grid\": [" << grid.nx << "," << grid.ny << "], \"cell_m\": " << cell
           << ", \"lambda_m2\": " << cfg.scaling_lambda << ", \"rows\": [";
  bool first = true;
  for (std::size_t n : {std::size_t{1000}, std::size_t{10000}, std::size_t{100000}, std::size_t{1000000}}) {
    if (n > cfg.max_n) break;
    std::mt19937_64 rng(n);
    std::uniform_real_distribution<double> ux(campus.min_x_m, campus.max_x_m),
        uy(campus.min_y_m, campus.max_y_m);
    std::normal_distribution<double> fade(0.0, so.fading_sigma_db);
    std::vector<ScatteredPoint> train, test;
    for (std::size_t k = 0; k < n + n / 10; ++k) {
      const double x = ux(rng), y = uy(rng);
      const ScatteredPoint p{x, y, std::round(model.rssi_dbm(ap, x, y) + fade(rng))};
      (k < n ? train : test).push_back(p);
    }
    double exact_s = NAN, exact_rmse = NAN;
    if (n <= cfg.exact_max) {
      const auto t0 = Clock::now();
      auto s = BiharmonicSpline::fit(train, cfg.scaling_lambda, true);
      if (s.ok()) {
        double sum = 0.0;
        for (const auto& p : test) {
          const double d = s->evaluate(p.x_m, p.y_m) - p.value;
          sum += d * d;
        }
        exact_s = seconds_since(t0);
        exact_rmse = std::sqrt(sum / static_cast<double>(test.size()));
      }
    }
    GridSolveOptions go;
    go.smoothing_m2 = cfg.scaling_lambda;
    go.threads = 2;
    GridSolveStats st;
    const auto t0 = Clock::now();
    auto v = solve_thin_plate_grid(train, grid, go, &st);
    const double grid_s = seconds_since(t0);
    double sum = 0.0;
    for (const auto& p : test) {
      const double d = sample_grid(grid, v.value().data(), p.x_m, p.y_m) - p.value;
      sum += d * d;
    }
    const double grid_rmse = std::sqrt(sum / static_cast<double>(test.size()));
    char exact_col[64] = "       n/a          n/a", diff_col[32] = "n/a";
    if (!std::isnan(exact_s)) {
      std::snprintf(exact_col, sizeof exact_col, "%10.3f %12.3f", exact_s, exact_rmse);
      std::snprintf(diff_col, sizeof diff_col, "%.3f", std::fabs(grid_rmse - exact_rmse));
    }
    std::printf("%9zu | %s | %10.3f %12.3f %6d | %s%s\n", n, exact_col, grid_s, grid_rmse,
                st.total_iterations, diff_col,
                n > cfg.exact_max ? "  (exact: needs 8(N+3)^2 bytes, skipped)" : "");
    std::fflush(stdout);
    json_out << (first ? "" : ",") << "{\"n\": " << n
             << ", \"exact_s\": " << (std::isnan(exact_s) ? "null" : std::to_string(exact_s))
             << ", \"exact_holdout_rmse_db\": "
             << (std::isnan(exact_rmse) ? "null" : std::to_string(exact_rmse)) << ", \"grid_s\": " << grid_s
             << ", \"grid_holdout_rmse_db\": " << grid_rmse
             << ", \"grid_iterations\": " << st.total_iterations << "}";
    first = false;
  }
  json_out << "]},\n";
}

// ---------------------------------------------------------------------------------------------
// 2. Smoothing choice: blocked k-fold hold-out on the simulated survey, and RMSE vs truth.
//
// Each access point is solved exactly as the bake does (solve_thin_plate_grid, the same 2 m
// node positions) but on the part of the campus grid around its own samples (their bounding box
// plus `window_margin_m`, at least twice the mask distance) instead of the whole campus: every
// node within the mask distance of the AP's data lies inside its window, so hold-out values and
// the network layer near data (max over APs whose data are within the mask, as in bake.cpp)
// are those of a whole-grid bake, up to the window's edge effect, which --check-window measures
// against bake_layers itself.

// The nodes of `g` covering [x0, x1] × [y0, y1] grown by `margin` (clipped to `g`).
struct Window {
  GridSpec grid;
  int i0 = 0, j0 = 0;
};
Window window_of(const GridSpec& g, double x0, double y0, double x1, double y1, double margin) {
  const int i0 = std::max(0, static_cast<int>(std::floor((x0 - margin - g.x0_m) / g.cell_m)));
  const int j0 = std::max(0, static_cast<int>(std::floor((y0 - margin - g.y0_m) / g.cell_m)));
  const int i1 = std::min(g.nx - 1, static_cast<int>(std::ceil((x1 + margin - g.x0_m) / g.cell_m)));
  const int j1 = std::min(g.ny - 1, static_cast<int>(std::ceil((y1 + margin - g.y0_m) / g.cell_m)));
  Window w;
  w.grid = GridSpec{g.x_m(i0), g.y_m(j0), g.cell_m, std::max(2, i1 - i0 + 1), std::max(2, j1 - j0 + 1)};
  w.i0 = i0;
  w.j0 = j0;
  return w;
}

void bench_cv(const Config& cfg) {
  const fs::path dir = cfg.tmp / ("wifixr_bench_sim_" + std::to_string(::getpid()));
  const auto t_start = Clock::now();
  // The default campus's own survey: its generated buildings and paths (as the app ships it).
  auto generated = generated_survey_campus(CampusOptions{});
  if (!generated.ok()) {
    std::printf("campus failed: %s\n", generated.error().message().c_str());
    return;
  }
  const SurveyCampus campus = std::move(generated.value());
  SimulationOptions so;
  auto sim = simulate_survey(campus, so, dir);
  if (!sim.ok()) {
    std::printf("simulate failed: %s\n", sim.error().message().c_str());
    return;
  }
  auto survey = read_surveys(sim->csv_files);
  auto truth = read_layers(sim->truth_file);
  if (!survey.ok() || !truth.ok()) {
    std::printf("reading the simulated survey failed\n");
    return;
  }
  std::vector<Sample>& samples = survey->samples;
  merge_duplicate_samples(samples);
  const BakeOptions defaults;
  const BakeArea area{campus.origin, campus.min_x_m, campus.min_y_m, campus.max_x_m, campus.max_y_m};
  const GridSpec grid =
      grid_covering(area.min_x_m, area.min_y_m, area.max_x_m, area.max_y_m, defaults.cell_m);
  const EnuFrame frame(campus.origin);
  const auto enu = samples_to_enu(samples, frame, 2);
  NetworkSet all = group_networks(samples, NetworkKey::kSsidChannel, {});
  if (cfg.networks > 0 && all.networks.size() > cfg.networks)
    all.networks.resize(cfg.networks);  // the largest
  auto inside = [&](std::uint32_t i) {
    return enu[i][0] >= grid.x0_m && enu[i][0] <= grid.x_m(grid.nx - 1) && enu[i][1] >= grid.y0_m &&
           enu[i][1] <= grid.y_m(grid.ny - 1);
  };
  struct Ap {
    std::size_t network = 0;
    Bssid bssid = 0;
    std::vector<std::uint32_t> samples;  // inside the campus grid
    Window window;
  };
  std::vector<Ap> aps;
  for (std::size_t n = 0; n < all.networks.size(); ++n) {
    for (const auto& a : all.networks[n].access_points) {
      Ap ap{n, a.bssid, {}, {}};
      double x0 = 1e30, y0 = 1e30, x1 = -1e30, y1 = -1e30;
      for (auto i : a.samples) {
        if (!inside(i)) continue;
        ap.samples.push_back(i);
        x0 = std::min(x0, enu[i][0]);
        x1 = std::max(x1, enu[i][0]);
        y0 = std::min(y0, enu[i][1]);
        y1 = std::max(y1, enu[i][1]);
      }
      if (ap.samples.size() < defaults.min_samples) continue;
      ap.window = window_of(grid, x0, y0, x1, y1, cfg.window_margin_m);
      aps.push_back(std::move(ap));
    }
  }
  std::size_t window_nodes = 0;
  for (const auto& ap : aps) window_nodes += ap.window.grid.count();
  std::printf(
      "\n== smoothing by %d-fold hold-out (folds = 60 s blocks) on the simulated survey of the default "
      "campus: "
      "%zu samples, %zu networks, %zu APs, %d x %d grid of %.0f m cells; AP windows %.0f%% of the campus "
      "(margin %.0f m); simulated in %.0f s ==\n",
      cfg.folds, samples.size(), all.networks.size(), aps.size(), grid.nx, grid.ny, grid.cell_m,
      100.0 * static_cast<double>(window_nodes) / static_cast<double>(aps.size() * grid.count()),
      cfg.window_margin_m, seconds_since(t_start));
  std::printf(
      "%10s | %12s %12s %10s %10s | %8s   (pooled: all held-out samples; others: mean over networks)\n",
      "lambda m2", "pooled hold", "mean hold", "truth10 dB", "truth30 dB", "seconds");
  // fold of each sample: 60 s blocks of each session, round robin
  std::vector<int> fold(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    fold[i] = static_cast<int>((samples[i].time_unix_s / 60 + samples[i].file_index) %
                               static_cast<std::uint64_t>(cfg.folds));
  }
  auto points = [&](const Ap& ap, int skip_fold) {
    std::vector<ScatteredPoint> pts;
    for (auto i : ap.samples) {
      if (fold[i] != skip_fold) pts.push_back({enu[i][0], enu[i][1], samples[i].rssi_dbm});
    }
    return pts;
  };
  auto truth_layer = [&](const std::string& key) {
    for (std::size_t k = 0; k < truth->layers.size(); ++k) {
      if (truth->layers[k].key == key) return k;
    }
    return truth->layers.size();
  };
  struct Score {
    double hold = NAN, t10 = NAN, t30 = NAN;
  };
  std::map<double, std::vector<Score>> scores;  // λ → per network
  std::map<double, double> seconds, pooled;     // pooled: RMSE over every held-out sample
  // RMSE of a network layer (full grid) vs truth over nodes within 10 / 30 m of its samples.
  auto vs_truth = [&](std::size_t n, const std::vector<float>& value, const std::vector<float>& nearest,
                      const GridSpec& g, Score& score) {
    const std::size_t tl = truth_layer(all.networks[n].key);
    if (tl == truth->layers.size()) return;
    double sum = 0.0, sum10 = 0.0;
    std::size_t cnt = 0, cnt10 = 0;
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t c = g.index(i, j);
        if (!(nearest[c] <= 30.0f)) continue;
        const double t = sample_grid(truth->grid, truth->values(tl), g.x_m(i), g.y_m(j));
        if (t < so.sensitivity_dbm) continue;  // below sensitivity the truth is unobservable
        const double d = value[c] - t;
        sum += d * d;
        ++cnt;
        if (nearest[c] <= 10.0f) {
          sum10 += d * d;
          ++cnt10;
        }
      }
    }
    score.t30 = cnt ? std::sqrt(sum / static_cast<double>(cnt)) : NAN;
    score.t10 = cnt10 ? std::sqrt(sum10 / static_cast<double>(cnt10)) : NAN;
  };
  for (double lambda : cfg.lambdas) {
    const auto t0 = Clock::now();
    GridSolveOptions go;
    go.smoothing_m2 = lambda;
    go.threads = 2;
    std::vector<std::pair<double, std::size_t>> held(all.networks.size());  // sum sq, count
    for (const auto& ap : aps) {
      for (int f = 0; f < cfg.folds; ++f) {
        const auto train = points(ap, f);
        if (train.size() < defaults.min_samples) continue;
        auto field = solve_thin_plate_grid(train, ap.window.grid, go);
        if (!field.ok()) continue;
        for (auto i : ap.samples) {
          if (fold[i] != f) continue;
          const double d =
              sample_grid(ap.window.grid, field->data(), enu[i][0], enu[i][1]) - samples[i].rssi_dbm;
          held[ap.network].first += d * d;
          ++held[ap.network].second;
        }
      }
    }
    // All samples: each network's layer near its data, as bake.cpp makes it.
    std::vector<std::vector<float>> best(all.networks.size()), nearest(all.networks.size());
    for (std::size_t n = 0; n < all.networks.size(); ++n) {
      best[n].assign(grid.count(), -std::numeric_limits<float>::infinity());
      nearest[n].assign(grid.count(), std::numeric_limits<float>::infinity());
    }
    for (const auto& ap : aps) {
      const auto pts = points(ap, -1);
      auto field = solve_thin_plate_grid(pts, ap.window.grid, go);
      if (!field.ok()) continue;
      const auto dist = distance_to_nearest(pts, ap.window.grid);
      const GridSpec& w = ap.window.grid;
      for (int j = 0; j < w.ny; ++j) {
        for (int i = 0; i < w.nx; ++i) {
          const std::size_t c = grid.index(ap.window.i0 + i, ap.window.j0 + j), k = w.index(i, j);
          if (dist[k] <= defaults.mask_distance_m)
            best[ap.network][c] = std::max(best[ap.network][c], field.value()[k]);
          nearest[ap.network][c] = std::min(nearest[ap.network][c], dist[k]);
        }
      }
    }
    auto& sc = scores[lambda];
    sc.assign(all.networks.size(), Score{});
    double pooled_sum = 0.0, pooled_n = 0.0;
    for (const auto& [sum, count] : held) {
      pooled_sum += sum;
      pooled_n += static_cast<double>(count);
    }
    pooled[lambda] = std::sqrt(pooled_sum / std::max(1.0, pooled_n));
    for (std::size_t n = 0; n < all.networks.size(); ++n) {
      if (held[n].second) sc[n].hold = std::sqrt(held[n].first / static_cast<double>(held[n].second));
      for (auto& v : best[n]) v = std::clamp(v, defaults.clamp_min_dbm, defaults.clamp_max_dbm);
      vs_truth(n, best[n], nearest[n], grid, sc[n]);
    }
    seconds[lambda] = seconds_since(t0);
    Score mean{0, 0, 0};
    for (const auto& s : sc) {
      mean.hold += s.hold / static_cast<double>(sc.size());
      mean.t10 += s.t10 / static_cast<double>(sc.size());
      mean.t30 += s.t30 / static_cast<double>(sc.size());
    }
    std::printf("%10g | %12.3f %12.3f %10.3f %10.3f | %8.1f\n", lambda, pooled[lambda], mean.hold, mean.t10,
                mean.t30, seconds[lambda]);
  }
  auto mean_of = [&](double lambda, double Score::*m) {
    double s = 0.0;
    for (const auto& x : scores[lambda]) s += x.*m / static_cast<double>(scores[lambda].size());
    return s;
  };
  double best_lambda = cfg.lambdas.front();
  for (double lambda : cfg.lambdas) {  // every held-out sample counts once (a network with few
    if (pooled[lambda] < pooled[best_lambda]) best_lambda = lambda;  // samples does not decide)
  }
  std::printf("\nper network (hold-out / truth within 10 m / truth within 30 m, dB):\n%-22s %8s", "network",
              "samples");
  for (double lambda : cfg.lambdas) std::printf(" | l=%-16g", lambda);
  std::printf("\n");
  for (std::size_t n = 0; n < all.networks.size(); ++n) {
    std::printf("%-22.22s %8zu", all.networks[n].key.c_str(), all.networks[n].sample_count);
    for (double lambda : cfg.lambdas) {
      const Score& s = scores[lambda][n];
      std::printf(" | %5.2f %5.2f %5.2f", s.hold, s.t10, s.t30);
    }
    std::printf("\n");
  }
  std::printf(
      "best smoothing by pooled hold-out RMSE: lambda = %g m^2 (pooled hold-out %.2f dB, mean over networks: "
      "hold-out %.2f dB, vs truth %.2f dB within 10 m, %.2f dB within 30 m)\n",
      best_lambda, pooled[best_lambda], mean_of(best_lambda, &Score::hold), mean_of(best_lambda, &Score::t10),
      mean_of(best_lambda, &Score::t30));

  // The windows against the product bake on the whole grid (bake_layers), at the default λ.
  double window_check_db = NAN;
  if (cfg.check_window) {
    const auto t0 = Clock::now();
    BakeOptions bo;
    auto baked = bake_layers(samples, all, area, bo);
    if (baked.ok()) {
      window_check_db = 0.0;
      const double lambda = bo.smoothing_m2;
      if (!scores.count(lambda))
        std::printf("(--check-window: default lambda %g not in --lambdas)\n", lambda);
      for (std::size_t l = 0; l < baked->layers.size() && scores.count(lambda); ++l) {
        std::size_t n = 0;
        while (n < all.networks.size() && all.networks[n].key != baked->layers[l].key) ++n;
        if (n == all.networks.size()) continue;
        Score whole;
        const std::vector<float> v(baked->values(l), baked->values(l) + grid.count());
        const std::vector<float> d(baked->distances(l), baked->distances(l) + grid.count());
        vs_truth(n, v, d, baked->grid, whole);
        window_check_db = std::max({window_check_db, std::fabs(whole.t10 - scores[lambda][n].t10),
                                    std::fabs(whole.t30 - scores[lambda][n].t30)});
      }
      std::printf(
          "window check at lambda %g: whole-grid bake_layers vs AP windows, max |truth RMSE difference| = "
          "%.4f dB (%.1f s)\n",
          lambda, window_check_db, seconds_since(t0));
    }
  }

  json_out << "\"smoothing_cv\": {\"folds\": " << cfg.folds << ", \"samples\": " << samples.size()
           << ", \"networks\": " << all.networks.size() << ", \"access_points\": " << aps.size()
           << ", \"cell_m\": " << grid.cell_m << ", \"window_margin_m\": " << cfg.window_margin_m
           << ", \"window_check_db\": "
           << (std::isnan(window_check_db) ? std::string("null") : std::to_string(window_check_db))
           << ", \"best_lambda_m2\": " << best_lambda << ", \"per_lambda\": [";
  bool first = true;
  for (double lambda : cfg.lambdas) {
    json_out << (first ? "" : ",") << "\n  {\"lambda_m2\": " << lambda << ", \"seconds\": " << seconds[lambda]
             << ", \"pooled_holdout_rmse_db\": " << pooled[lambda]
             << ", \"mean_holdout_rmse_db\": " << mean_of(lambda, &Score::hold)
             << ", \"mean_truth10_rmse_db\": " << mean_of(lambda, &Score::t10)
             << ", \"mean_truth30_rmse_db\": " << mean_of(lambda, &Score::t30) << ", \"networks\": {";
    for (std::size_t n = 0; n < all.networks.size(); ++n) {
      const Score& s = scores[lambda][n];
      json_out << (n ? ", " : "") << "\"" << json_escape(all.networks[n].key)
               << "\": {\"samples\": " << all.networks[n].sample_count << ", \"holdout_rmse_db\": " << s.hold
               << ", \"truth10_rmse_db\": " << s.t10 << ", \"truth30_rmse_db\": " << s.t30 << "}";
    }
    json_out << "}}";
    first = false;
  }
  json_out << "]},\n";
  fs::remove_all(dir);
}

// ---------------------------------------------------------------------------------------------
// 3. Parsing throughput on a generated WiGLE 1.6 file.
void bench_parse(const Config& cfg) {
  const fs::path path = cfg.tmp / ("wifixr_bench_" + std::to_string(::getpid()) + ".csv");
  const std::uint64_t target = static_cast<std::uint64_t>(cfg.parse_mb) * 1024 * 1024;
  {
    std::ofstream out(path, std::ios::binary);
    out << "WigleWifi-1.6,appRelease=2.70,model=Pixel "
           "6,release=13,device=oriole,display=TQ2A,board=oriole,brand=google,"
           "star=Sol,body=3,subBody=0\n"
           "MAC,SSID,AuthMode,FirstSeen,Channel,Frequency,RSSI,CurrentLatitude,CurrentLongitude,"
           "AltitudeMeters,"
           "AccuracyMeters,RCOIs,MfgrId,Type\n";
    std::mt19937_64 rng(5);
    std::string block;
    std::uint64_t written = 0;
    char line[256];
    const char* ssids[] = {"eduroam", "UMD-Guest", "\"Lab, Net \"\"B\"\"\"", "", "LabNet-5G", "Cafe Wifi"};
    int k = 0;
    while (written < target) {
      block.clear();
      for (int r = 0; r < 4096; ++r, ++k) {
        const auto v = rng();
        const int ch = 1 + static_cast<int>(v % 11);
        std::snprintf(
            line, sizeof line,
            "02:a1:b2:%02x:%02x:%02x,%s,[WPA2-EAP-CCMP][ESS],2026-04-14 "
            "1%d:%02d:%02d,%d,%d,%d,38.98%05u,-76.94%05u,"
            "%.1f,%.1f,,,WIFI\n",
            static_cast<unsigned>(v & 0xff), static_cast<unsigned>((v >> 8) & 0xff),
            static_cast<unsigned>((v >> 16) & 0xff), ssids[(v >> 24) % 6], static_cast<int>((v >> 27) % 10),
            static_cast<int>((v >> 31) % 60), static_cast<int>((v >> 37) % 60), ch, 2407 + 5 * ch,
            -40 - static_cast<int>((v >> 43) % 55), static_cast<unsigned>((v >> 20) % 100000),
            static_cast<unsigned>((v >> 40) % 100000), 10.0 + static_cast<double>((v >> 50) % 100) / 10.0,
            3.0 + static_cast<double>((v >> 56) % 120) / 10.0);
        block += line;
      }
      out << block;
      written += block.size();
    }
  }
  const double mb = static_cast<double>(fs::file_size(path)) / (1024.0 * 1024.0);
  // Wall and process CPU time (all threads). The machine may be shared, so every reader is
  // timed next to two baselines on the same file in the same run, and the ratio is reported.
  struct Timing {
    double wall = 0, cpu = 0;
  };
  auto timed = [](auto&& body) {
    const auto t0 = Clock::now();
    const std::clock_t c0 = std::clock();
    body();
    return Timing{seconds_since(t0), static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC};
  };
  std::size_t newlines = 0, records = 0;
  std::uint64_t kept = 0, rejected = 0;
  // Baseline: read(2) in 1 MiB blocks + memchr line count, one thread (the I/O and scan floor).
  const Timing raw = timed([&] {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    std::vector<char> buf(1 << 20);
    for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), f)) > 0;) {
      for (const char* p = buf.data();
           (p = static_cast<const char*>(std::memchr(p, '\n', buf.data() + n - p))); ++p)
        ++newlines;
    }
    std::fclose(f);
  });
  // CSV records only (zero-copy rows from the block reader), one thread.
  const Timing csv = timed([&] {
    auto reader = CsvReader::open(path);
    CsvRowView rec;
    for (;;) {
      auto got = reader->next(rec);
      if (!got.ok() || !got.value()) break;
      ++records;
    }
  });
  auto survey_read = [&](int threads) {
    SurveyReadOptions o;
    o.threads = threads;
    std::optional<wifixr::Result<Survey>> survey;  // freed after the timing: reading ends with the samples
    const Timing t = timed([&] { survey.emplace(read_surveys({path}, o)); });
    kept = survey->ok() ? survey->value().stats.kept : 0;
    rejected = survey->ok() ? survey->value().stats.rejected_total() : 0;
    return t;
  };
  const Timing one = survey_read(1);
  const Timing two = survey_read(2);
  const Timing raw2 = timed([&] {  // the baseline again, after: the load may have changed
    std::FILE* f = std::fopen(path.c_str(), "rb");
    std::vector<char> buf(1 << 20);
    std::size_t nl = 0;
    for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), f)) > 0;) {
      for (const char* p = buf.data();
           (p = static_cast<const char*>(std::memchr(p, '\n', buf.data() + n - p))); ++p)
        ++nl;
    }
    std::fclose(f);
    if (nl != newlines) std::printf("(line count changed?)\n");
  });
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) < 1) load[0] = NAN;
  std::printf(
      "\n== WiGLE parsing throughput: %.0f MB generated file, %zu lines, %zu records, load average %.1f ==\n",
      mb, newlines, records, load[0]);
  std::printf("%-40s %8s %8s %8s %9s %s\n", "", "wall s", "MB/s", "CPU s", "MB/CPU-s", "wall vs raw read");
  auto row = [&](const char* name, const Timing& t) {
    std::printf("%-40s %8.2f %8.0f %8.2f %9.0f %.2fx\n", name, t.wall, mb / t.wall, t.cpu, mb / t.cpu,
                raw.wall / t.wall);
  };
  row("baseline: read + memchr line count", raw);
  row("baseline again (after the reads)", raw2);
  row("CSV rows only, 1 thread", csv);
  row("survey read, 1 thread", one);
  row("survey read, 2 threads (default)", two);
  std::printf("(%llu samples kept, %llu rejected)\n", static_cast<unsigned long long>(kept),
              static_cast<unsigned long long>(rejected));
  json_out << "\"parse\": {\"megabytes\": " << mb << ", \"lines\": " << newlines
           << ", \"records\": " << records << ", \"load_average\": " << load[0]
           << ", \"raw_read_s\": " << raw.wall << ", \"raw_read_again_s\": " << raw2.wall
           << ", \"csv_s\": " << csv.wall << ", \"csv_cpu_s\": " << csv.cpu
           << ", \"survey_1thread_s\": " << one.wall << ", \"survey_1thread_cpu_s\": " << one.cpu
           << ", \"survey_s\": " << two.wall << ", \"survey_cpu_s\": " << two.cpu
           << ", \"survey_mb_per_s\": " << mb / two.wall << ", \"survey_cpu_mb_per_s\": " << mb / two.cpu
           << ", \"survey_vs_raw_read\": " << raw.wall / two.wall << ", \"kept\": " << kept << "},\n";
  fs::remove(path);
}

std::vector<double> parse_list(const char* s) {
  std::vector<double> v;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) v.push_back(std::atof(item.c_str()));
  return v;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// 4. The scan-kriging bake at campus scale, and the per-AP grid bake's cost per AP beside it.

// Seconds per AP of the per-AP grid bake: the first `aps` APs of the busiest network.
double per_ap_grid_seconds(const std::vector<Sample>& samples, const NetworkSet& nets, const BakeArea& area,
                           std::size_t aps) {
  NetworkSet one;
  one.networks.push_back(nets.networks[0]);
  auto& list = one.networks[0].access_points;
  list.resize(std::min(aps, list.size()));
  BakeOptions bo;
  bo.method = BakeMethod::kGrid;
  const auto t0 = Clock::now();
  auto r = bake_layers(samples, one, area, bo);
  return r.ok() ? seconds_since(t0) / static_cast<double>(list.size()) : NAN;
}

void bench_campus_bake(const Config& cfg) {
  std::printf(
      "\n== the bake at campus scale (2 threads): bssid-kriging, scan-kriging, and the per-AP grid bake's "
      "cost per AP ==\n");
  const fs::path dir = cfg.tmp / ("wifixr_bench_campus_" + std::to_string(::getpid()));
  auto generated = generated_survey_campus(CampusOptions{});
  if (!generated.ok()) return;
  const SurveyCampus campus = std::move(generated.value());
  // The generated campus surveyed by realistic scanners: six 15-minute routes, two phones.
  SimulationOptions so = SimulationOptions::realistic();
  so.sessions = 12;
  so.session_s = 900.0;
  auto sim = simulate_survey(campus, so, dir);
  if (!sim.ok()) {
    std::printf("simulate failed: %s\n", sim.error().message().c_str());
    return;
  }
  PipelineOptions po;
  po.area = BakeArea{campus.origin, campus.min_x_m, campus.min_y_m, campus.max_x_m, campus.max_y_m};
  PipelineReport rep;
  auto t0 = Clock::now();
  auto baked = run_bake_pipeline(sim->csv_files, po, &rep);  // the default: per-BSSID fields
  const double bssid_s = seconds_since(t0);
  PipelineOptions scan_po = po;
  scan_po.bake.method = BakeMethod::kScanKriging;
  t0 = Clock::now();
  auto scan_baked = run_bake_pipeline(sim->csv_files, scan_po, nullptr);
  const double scan_s = seconds_since(t0);
  fs::remove_all(dir);
  if (!baked.ok()) {
    std::printf("bake failed: %s\n", baked.error().message().c_str());
    return;
  }
  std::vector<Bssid> heard;
  for (const auto& s : rep.survey.samples) heard.push_back(s.bssid);
  std::sort(heard.begin(), heard.end());
  heard.erase(std::unique(heard.begin(), heard.end()), heard.end());
  const auto nets = group_networks(rep.survey.samples, NetworkKey::kSsidChannel, {});
  const double per_ap = per_ap_grid_seconds(rep.survey.samples, nets, *po.area, 8);
  std::printf(
      "generated campus, realistic survey: %zu BSSIDs heard, %zu rows, %zu networks, %d x %d nodes: "
      "bssid-kriging (default) %.2f s, scan-kriging %.2f s%s; "
      "per-AP grid %.2f s per AP -> %.0f s for all (estimate), ratio %.3f\n",
      heard.size(), rep.survey.samples.size(), baked->layers.size(), baked->grid.nx, baked->grid.ny, bssid_s,
      scan_s, scan_baked.ok() ? "" : " (failed)", per_ap, per_ap * static_cast<double>(heard.size()),
      bssid_s / (per_ap * static_cast<double>(heard.size())));

  // 1M synthetic samples: 100k scans of 10 rows each over the campus, 400 BSSIDs in 16 networks.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(campus.min_x_m, campus.max_x_m),
      uy(campus.min_y_m, campus.max_y_m);
  std::normal_distribution<double> fade(0.0, 4.0);
  std::vector<std::array<double, 2>> ap_xy(400);
  for (auto& a : ap_xy) a = {ux(rng), uy(rng)};
  const EnuFrame frame(campus.origin);
  std::vector<Sample> big;
  big.reserve(1000000);
  for (int scan = 0; scan < 100000; ++scan) {
    const double x = ux(rng), y = uy(rng);
    const GeoPoint g = frame.to_geo({x, y, 0.0});
    for (int r = 0; r < 10; ++r) {
      const std::size_t a = static_cast<std::size_t>(rng() % ap_xy.size());
      const double d = std::max(1.0, std::hypot(x - ap_xy[a][0], y - ap_xy[a][1]));
      Sample s;
      s.bssid = 0x020000000000ull + a;
      s.ssid = "net" + std::to_string(a % 16);
      s.channel = 1 + static_cast<int>(a % 16);
      s.band = Band::k2g4;
      s.rssi_dbm = std::round(-40.0 - 25.0 * std::log10(d) + fade(rng));
      s.lat_deg = g.lat_deg;
      s.lon_deg = g.lon_deg;
      s.file_index = static_cast<std::uint32_t>(scan % 8);
      s.time_unix_s = 1776160800 + scan;
      s.time_known = true;
      big.push_back(std::move(s));
    }
  }
  const auto big_nets = group_networks(big, NetworkKey::kSsidChannel, {});
  BakeOptions bo;
  t0 = Clock::now();
  auto big_baked = bake_layers(big, big_nets, *po.area, bo);
  const double big_bssid_s = seconds_since(t0);
  bo.method = BakeMethod::kScanKriging;
  t0 = Clock::now();
  auto big_scan = bake_layers(big, big_nets, *po.area, bo);
  const double big_s = seconds_since(t0);
  std::printf(
      "1M synthetic samples (100k scans, 400 BSSIDs, 16 networks): bssid-kriging (default) %.2f s%s, "
      "scan-kriging %.2f s%s\n",
      big_bssid_s, big_baked.ok() ? "" : " (failed)", big_s, big_scan.ok() ? "" : " (failed)");
  json_out << "\"campus_bake\": {\"bssids_heard\": " << heard.size()
           << ", \"rows\": " << rep.survey.samples.size() << ", \"networks\": " << baked->layers.size()
           << ", \"bssid_kriging_s\": " << bssid_s << ", \"scan_kriging_s\": " << scan_s
           << ", \"per_ap_grid_s_per_ap\": " << per_ap
           << ", \"per_ap_grid_estimate_s\": " << per_ap * static_cast<double>(heard.size())
           << ", \"one_million_samples_bssid_kriging_s\": " << big_bssid_s
           << ", \"one_million_samples_scan_kriging_s\": " << big_s << "},\n";
}

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress shows as it happens, also through a pipe
  Config cfg;
  for (int i = 1; i < argc; ++i) {
    auto arg = [&](const char* name) { return std::strcmp(argv[i], name) == 0 && i + 1 < argc; };
    if (arg("--json"))
      cfg.json = argv[++i];
    else if (arg("--exact-max"))
      cfg.exact_max = std::strtoull(argv[++i], nullptr, 10);
    else if (arg("--max-n"))
      cfg.max_n = std::strtoull(argv[++i], nullptr, 10);
    else if (arg("--parse-mb"))
      cfg.parse_mb = std::strtoull(argv[++i], nullptr, 10);
    else if (arg("--folds"))
      cfg.folds = std::atoi(argv[++i]);
    else if (arg("--lambdas"))
      cfg.lambdas = parse_list(argv[++i]);
    else if (arg("--lambda"))
      cfg.scaling_lambda = std::atof(argv[++i]);
    else if (arg("--networks"))
      cfg.networks = std::strtoull(argv[++i], nullptr, 10);
    else if (arg("--window-margin"))
      cfg.window_margin_m = std::atof(argv[++i]);
    else if (std::strcmp(argv[i], "--whole-grid") == 0)
      cfg.window_margin_m = 1e9;  // every window is the whole campus grid
    else if (std::strcmp(argv[i], "--check-window") == 0)
      cfg.check_window = true;
    else if (arg("--tmp"))
      cfg.tmp = argv[++i];
    else if (std::strcmp(argv[i], "--skip-parse") == 0)
      cfg.parse = false;
    else if (std::strcmp(argv[i], "--skip-cv") == 0)
      cfg.cv = false;
    else if (std::strcmp(argv[i], "--skip-campus") == 0)
      cfg.campus = false;
    else if (std::strcmp(argv[i], "--skip-scaling") == 0)
      cfg.scaling = false;
    else {
      std::fprintf(stderr, "bench_survey: unknown argument %s\n", argv[i]);
      return 2;
    }
  }
  if (cfg.folds < 2 || cfg.lambdas.empty() || cfg.window_margin_m < BakeOptions{}.mask_distance_m) {
    std::fprintf(
        stderr,
        "bench_survey: --folds must be ≥ 2, --lambdas non-empty, --window-margin ≥ the mask distance\n");
    return 2;
  }
  json_out << "{\n\"benchmark\": \"survey\", \"threads\": 2,\n";
  if (cfg.scaling) bench_scaling(cfg);
  if (cfg.cv) bench_cv(cfg);
  if (cfg.parse) bench_parse(cfg);
  if (cfg.campus) bench_campus_bake(cfg);
  json_out << "\"done\": true\n}\n";
  std::ofstream(cfg.json) << json_out.str();
  std::printf("\nwrote %s\n", cfg.json.c_str());
  return 0;
}
