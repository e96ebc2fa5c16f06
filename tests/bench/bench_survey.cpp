// @brief Survey/bake benchmark: exact vs scalable interpolation (time, hold-out RMSE) at
// N = 1k…1M, smoothing choice by blocked k-fold hold-out on the simulated campus survey (and
// RMSE against its ground truth), and WiGLE parsing throughput on a 1 GB generated file.
// Prints a table and writes JSON. Never run by ctest (figures, not assertions).
//
// usage: bench_survey [--json FILE] [--exact-max N] [--max-n N] [--parse-mb MB] [--folds K]
//                     [--lambdas a,b,c] [--skip-parse] [--skip-cv] [--skip-scaling] [--tmp DIR]
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "assets/bake/bake.hpp"
#include "assets/bake/biharmonic.hpp"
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
  std::vector<double> lambdas = {1, 3, 10, 30, 100, 300};
  bool parse = true, cv = true, scaling = true;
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
void bench_cv(const Config& cfg) {
  const fs::path dir = cfg.tmp / ("wifixr_bench_sim_" + std::to_string(::getpid()));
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
  const NetworkSet all = group_networks(samples, NetworkKey::kSsidChannel, {});
  const BakeArea area{campus.origin, campus.min_x_m, campus.min_y_m, campus.max_x_m, campus.max_y_m};
  const EnuFrame frame(campus.origin);
  const auto enu = samples_to_enu(samples, frame, 2);
  std::printf(
      "\n== smoothing by %d-fold hold-out (folds = 60 s blocks) on the simulated survey: %zu samples, %zu "
      "networks, 2 m cells ==\n",
      cfg.folds, samples.size(), all.networks.size());
  // fold of each sample: 60 s blocks of each session, round robin
  std::vector<int> fold(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    fold[i] = static_cast<int>((samples[i].time_unix_s / 60 + samples[i].file_index) %
                               static_cast<std::uint64_t>(cfg.folds));
  }
  // Hold-out scores each access point's own interpolated field (a sample measures one AP; the
  // network layer is the max over APs), pooled per ssid+channel network.
  const NetworkSet per_ap = group_networks(samples, NetworkKey::kBssid, {});
  std::map<Bssid, std::string> network_of;
  for (const auto& n : all.networks) {
    for (const auto& ap : n.access_points) network_of[ap.bssid] = n.key;
  }
  std::map<double, std::map<std::string, std::pair<double, std::size_t>>> holdout;  // λ → key → (sum sq, n)
  std::map<double, double> seconds;
  for (double lambda : cfg.lambdas) {
    const auto t0 = Clock::now();
    for (int f = 0; f < cfg.folds; ++f) {
      NetworkSet train = per_ap;
      for (auto& n : train.networks) {
        std::vector<std::uint32_t> keep;
        for (auto i : n.access_points[0].samples) {
          if (fold[i] != f) keep.push_back(i);
        }
        n.access_points[0].samples = std::move(keep);
        n.sample_count = n.access_points[0].samples.size();
      }
      BakeOptions bo;
      bo.smoothing_m2 = lambda;
      auto baked = bake_layers(samples, train, area, bo);
      if (!baked.ok()) continue;
      for (std::size_t l = 0; l < baked->layers.size(); ++l) {
        const Bssid b = baked->layers[l].bssids[0];
        for (const auto& n : per_ap.networks) {
          if (n.access_points[0].bssid != b) continue;
          for (auto i : n.access_points[0].samples) {
            if (fold[i] != f) continue;
            const double d =
                sample_grid(baked->grid, baked->values(l), enu[i][0], enu[i][1]) - samples[i].rssi_dbm;
            auto& acc = holdout[lambda][network_of[b]];
            acc.first += d * d;
            ++acc.second;
          }
        }
      }
    }
    seconds[lambda] = seconds_since(t0);
  }
  // RMSE vs truth for a bake on all the data with each λ, over nodes within 10 m (the walked
  // paths) and within 30 m (the default mask, reaching into unobserved building interiors).
  std::map<double, std::map<std::string, double>> vs_truth, vs_truth10;
  for (double lambda : cfg.lambdas) {
    BakeOptions bo;
    bo.smoothing_m2 = lambda;
    auto baked = bake_layers(samples, all, area, bo);
    if (!baked.ok()) continue;
    for (std::size_t l = 0; l < baked->layers.size(); ++l) {
      std::size_t tl = truth->layers.size();
      for (std::size_t k = 0; k < truth->layers.size(); ++k) {
        if (truth->layers[k].key == baked->layers[l].key) tl = k;
      }
      if (tl == truth->layers.size()) continue;
      double sum = 0.0, sum10 = 0.0;
      std::size_t n = 0, n10 = 0;
      for (int j = 0; j < baked->grid.ny; ++j) {
        for (int i = 0; i < baked->grid.nx; ++i) {
          const std::size_t c = baked->grid.index(i, j);
          if (baked->distances(l)[c] > 30.0f) continue;
          const double t =
              sample_grid(truth->grid, truth->values(tl), baked->grid.x_m(i), baked->grid.y_m(j));
          if (t < so.sensitivity_dbm) continue;  // below sensitivity the truth is unobservable
          const double d = baked->values(l)[c] - t;
          sum += d * d;
          ++n;
          if (baked->distances(l)[c] <= 10.0f) {
            sum10 += d * d;
            ++n10;
          }
        }
      }
      vs_truth[lambda][baked->layers[l].key] = n ? std::sqrt(sum / static_cast<double>(n)) : NAN;
      vs_truth10[lambda][baked->layers[l].key] = n10 ? std::sqrt(sum10 / static_cast<double>(n10)) : NAN;
    }
  }
  std::printf("%-22s", "network");
  for (double lambda : cfg.lambdas) std::printf(" | l=%-5g hold  t10  t30", lambda);
  std::printf("\n");
  std::map<double, double> mean_hold, mean_truth, mean_truth10;
  for (const auto& n : all.networks) {
    std::printf("%-22.22s", n.key.c_str());
    for (double lambda : cfg.lambdas) {
      const auto& acc = holdout[lambda][n.key];
      const double h = acc.second ? std::sqrt(acc.first / static_cast<double>(acc.second)) : NAN;
      const double t = vs_truth[lambda].count(n.key) ? vs_truth[lambda][n.key] : NAN;
      const double t10 = vs_truth10[lambda].count(n.key) ? vs_truth10[lambda][n.key] : NAN;
      std::printf(" | %10.2f %4.2f %4.2f", h, t10, t);
      if (!std::isnan(h)) mean_hold[lambda] += h / static_cast<double>(all.networks.size());
      if (!std::isnan(t)) mean_truth[lambda] += t / static_cast<double>(all.networks.size());
      if (!std::isnan(t10)) mean_truth10[lambda] += t10 / static_cast<double>(all.networks.size());
    }
    std::printf("\n");
  }
  double best = cfg.lambdas.front();
  std::printf("%-22s", "mean");
  for (double lambda : cfg.lambdas) {
    std::printf(" | %10.2f %4.2f %4.2f", mean_hold[lambda], mean_truth10[lambda], mean_truth[lambda]);
    if (mean_hold[lambda] < mean_hold[best]) best = lambda;
  }
  std::printf("\n%-22s", "seconds (all folds)");
  for (double lambda : cfg.lambdas) std::printf(" | %21.1f", seconds[lambda]);
  std::printf(
      "\n(hold = blocked hold-out RMSE vs logged samples; t10/t30 = RMSE vs ground truth within 10/30 m of "
      "samples; dB)\nbest smoothing by hold-out RMSE: lambda = %g m^2 (mean hold-out %.2f dB, vs truth %.2f "
      "dB "
      "within 10 m, %.2f dB within 30 m)\n",
      best, mean_hold[best], mean_truth10[best], mean_truth[best]);
  json_out << "\"smoothing_cv\": {\"folds\": " << cfg.folds << ", \"samples\": " << samples.size()
           << ", \"best_lambda_m2\": " << best << ", \"per_lambda\": [";
  bool first = true;
  for (double lambda : cfg.lambdas) {
    json_out << (first ? "" : ",") << "{\"lambda_m2\": " << lambda
             << ", \"mean_holdout_rmse_db\": " << mean_hold[lambda]
             << ", \"mean_truth_rmse_db\": " << mean_truth[lambda]
             << ", \"mean_truth10_rmse_db\": " << mean_truth10[lambda] << ", \"networks\": {";
    bool f2 = true;
    for (const auto& n : all.networks) {
      const auto& acc = holdout[lambda][n.key];
      json_out << (f2 ? "" : ",") << "\"" << json_escape(n.key) << "\": {\"holdout_rmse_db\": "
               << (acc.second ? std::sqrt(acc.first / static_cast<double>(acc.second)) : 0.0)
               << ", \"truth_rmse_db\": " << (vs_truth[lambda].count(n.key) ? vs_truth[lambda][n.key] : 0.0)
               << ", \"truth10_rmse_db\": "
               << (vs_truth10[lambda].count(n.key) ? vs_truth10[lambda][n.key] : 0.0) << "}";
      f2 = false;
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
      for (const char* p = buf.data(); (p = static_cast<const char*>(std::memchr(p, '\n', buf.data() + n - p)));
           ++p)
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
    return timed([&] {
      auto survey = read_surveys({path}, o);
      kept = survey.ok() ? survey->stats.kept : 0;
      rejected = survey.ok() ? survey->stats.rejected_total() : 0;
    });
  };
  const Timing one = survey_read(1);
  const Timing two = survey_read(2);
  const Timing raw2 = timed([&] {  // the baseline again, after: the load may have changed
    std::FILE* f = std::fopen(path.c_str(), "rb");
    std::vector<char> buf(1 << 20);
    std::size_t nl = 0;
    for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), f)) > 0;) {
      for (const char* p = buf.data(); (p = static_cast<const char*>(std::memchr(p, '\n', buf.data() + n - p)));
           ++p)
        ++nl;
    }
    std::fclose(f);
    if (nl != newlines) std::printf("(line count changed?)\n");
  });
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) < 1) load[0] = NAN;
  std::printf("\n== WiGLE parsing throughput: %.0f MB generated file, %zu lines, %zu records, load average %.1f ==\n",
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
  json_out << "\"parse\": {\"megabytes\": " << mb << ", \"lines\": " << newlines << ", \"records\": " << records
           << ", \"load_average\": " << load[0] << ", \"raw_read_s\": " << raw.wall
           << ", \"raw_read_again_s\": " << raw2.wall << ", \"csv_s\": " << csv.wall
           << ", \"csv_cpu_s\": " << csv.cpu << ", \"survey_1thread_s\": " << one.wall
           << ", \"survey_1thread_cpu_s\": " << one.cpu << ", \"survey_s\": " << two.wall
           << ", \"survey_cpu_s\": " << two.cpu << ", \"survey_mb_per_s\": " << mb / two.wall
           << ", \"survey_cpu_mb_per_s\": " << mb / two.cpu << ", \"survey_vs_raw_read\": " << raw.wall / two.wall
           << ", \"kept\": " << kept << "},\n";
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
    else if (arg("--tmp"))
      cfg.tmp = argv[++i];
    else if (std::strcmp(argv[i], "--skip-parse") == 0)
      cfg.parse = false;
    else if (std::strcmp(argv[i], "--skip-cv") == 0)
      cfg.cv = false;
    else if (std::strcmp(argv[i], "--skip-scaling") == 0)
      cfg.scaling = false;
    else {
      std::fprintf(stderr, "bench_survey: unknown argument %s\n", argv[i]);
      return 2;
    }
  }
  if (cfg.folds < 2 || cfg.lambdas.empty()) {
    std::fprintf(stderr, "bench_survey: --folds must be ≥ 2 and --lambdas non-empty\n");
    return 2;
  }
  json_out << "{\n\"benchmark\": \"survey\", \"threads\": 2,\n";
  if (cfg.scaling) bench_scaling(cfg);
  if (cfg.cv) bench_cv(cfg);
  if (cfg.parse) bench_parse(cfg);
  json_out << "\"done\": true\n}\n";
  std::ofstream(cfg.json) << json_out.str();
  std::printf("\nwrote %s\n", cfg.json.c_str());
  return 0;
}
