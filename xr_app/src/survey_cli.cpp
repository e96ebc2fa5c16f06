// @brief Shared survey/bake CLI helpers.
#include "survey_cli.hpp"

#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "command.hpp"

namespace wifixr::app {

std::optional<double> parse_length_m(const std::string& text) {
  std::string t = text;
  while (!t.empty() && (t.back() == ' ' || t.back() == 'm')) t.pop_back();
  if (t.empty()) return std::nullopt;
  auto v = parse_finite_number(t);
  if (!v || !(*v > 0)) return std::nullopt;
  return v;
}

std::string channel_label(int channel) {
  return channel > 0 ? std::to_string(channel) : "?";
}

namespace {

// "auto" → nullopt, "off" → no hold, "S,M" → S seconds and M metres.
Result<std::optional<assets::ReadingHold>> parse_hold(const std::string& text) {
  if (text == "auto") return std::optional<assets::ReadingHold>{};
  if (text == "off") return std::optional<assets::ReadingHold>{assets::ReadingHold{}};
  const auto v = parse_number_list(text, 2, 2);
  if (!v || !((*v)[0] > 0 && (*v)[0] <= 3600 && (*v)[1] > 0 && (*v)[1] <= 1000)) {
    return fail("--hold",
                "expected auto, off or SECONDS,METRES (0 < s ≤ 3600, 0 < m ≤ 1000), got '" + text + "'");
  }
  return std::optional<assets::ReadingHold>{assets::ReadingHold{(*v)[0], (*v)[1]}};
}

}  // namespace

void add_bake_options(CLI::App& sub, BakeArgs& a) {
  sub.add_option("--key", a.key, "Group samples into networks by: ssid, ssid+channel, bssid")
      ->capture_default_str();
  sub.add_option("--cell", a.cell, "Grid cell size, metres (e.g. 2m)")->capture_default_str();
  sub.add_option(
         "--method", a.method,
         "scan-kriging (per-scan values, device offsets, non-detections, local kriging), bssid-kriging "
         "(per-BSSID path-loss trend + kriged residuals, max over BSSIDs near their data), grid (per-AP "
         "thin-plate solver, max over APs) or exact (per-AP biharmonic 'v4', the paper's)")
      ->capture_default_str();
  sub.add_flag("--no-device-offsets", a.no_device_offsets, "scan-kriging: do not correct each phone's gain");
  sub.add_flag("--no-non-detections", a.no_non_detections,
               "scan-kriging: ignore the scans that did not hear a network");
  sub.add_option("--hold", a.hold,
                 "scan-kriging: let a BSSID's last row count in its file's next scans for SECONDS,METRES "
                 "(WiGLE logs a BSSID only when its reading changed); auto = 60,50 for files logged that "
                 "way, off otherwise; off = the scans as logged")
      ->capture_default_str();
  sub.add_option("--bssid-reach", a.bssid_reach_m,
                 "bssid-kriging: metres (equivalent distance) a BSSID's field reaches from its own rows")
      ->capture_default_str();
  sub.add_option("--smoothing", a.smoothing_m2, "Smoothing lambda, m^2 (0 = interpolate exactly)")
      ->capture_default_str();
  sub.add_flag("--trend", a.trend,
               "Exact method: add a linear trend (thin-plate spline) instead of pure 'v4'");
  sub.add_option("--ssid", a.ssid_globs, "Keep networks whose SSID matches this glob (repeatable)");
  sub.add_option("--band", a.band, "Keep one band: 2.4, 5 or 6");
  sub.add_option("--channel", a.channels, "Keep these channels (repeatable)");
  sub.add_option("--min-samples", a.min_samples, "Skip networks with fewer samples")->capture_default_str();
  sub.add_option("--top", a.top, "Keep only the N networks with most samples (0 = all)")
      ->capture_default_str();
  sub.add_option("--max-accuracy", a.max_accuracy_m, "Drop samples with GPS accuracy worse than this, metres")
      ->capture_default_str();
  sub.add_option("--mask", a.mask_m, "Confidence mask distance, metres")->capture_default_str();
  sub.add_option("--clamp-min", a.clamp_min_dbm, "Lowest dBm value written")->capture_default_str();
  sub.add_option("--clamp-max", a.clamp_max_dbm, "Highest dBm value written")->capture_default_str();
  sub.add_option("--threads", a.threads, "Worker threads")->capture_default_str();
  sub.add_option("--margin", a.margin_m, "Without --scene: metres added around the samples' bounding box")
      ->capture_default_str();
}

Result<assets::PipelineOptions> to_pipeline_options(const BakeArgs& a) {
  assets::PipelineOptions o;
  auto key = assets::parse_network_key(a.key);
  if (!key) return fail("--key", "expected ssid, ssid+channel or bssid, got '" + a.key + "'");
  o.key = *key;
  auto cell = parse_length_m(a.cell);
  if (!cell) return fail("--cell", "expected a positive length in metres such as 2m, got '" + a.cell + "'");
  o.bake.cell_m = *cell;
  auto method = assets::parse_bake_method(a.method);
  if (!method)
    return fail("--method", "expected scan-kriging, bssid-kriging, grid or exact, got '" + a.method + "'");
  o.bake.method = *method;
  o.bake.scan.device_offsets = !a.no_device_offsets;
  o.bake.scan.non_detections = !a.no_non_detections;
  WIFIXR_TRY_ASSIGN(o.bake.scan.hold, parse_hold(a.hold));
  if (!(a.smoothing_m2 >= 0) || !std::isfinite(a.smoothing_m2)) return fail("--smoothing", "must be ≥ 0");
  o.bake.smoothing_m2 = a.smoothing_m2;
  if (!(a.bssid_reach_m > 0) || !std::isfinite(a.bssid_reach_m)) return fail("--bssid-reach", "must be > 0");
  o.bake.scan.bssid_reach_m = a.bssid_reach_m;
  o.bake.exact_linear_trend = a.trend;
  o.filter.ssid_globs = a.ssid_globs;
  if (!a.band.empty()) {
    auto b = assets::parse_band(a.band);
    if (!b) return fail("--band", "expected 2.4, 5 or 6, got '" + a.band + "'");
    o.filter.band = *b;
  }
  o.filter.channels = a.channels;
  // Networks below --min-samples are skipped by the bake, which says which ones and why.
  o.bake.min_samples = std::max<std::size_t>(1, a.min_samples);
  o.filter.top_n = a.top;
  if (!(a.max_accuracy_m > 0)) return fail("--max-accuracy", "must be > 0");
  o.read.max_accuracy_m = a.max_accuracy_m;
  if (!(a.mask_m > 0)) return fail("--mask", "must be > 0");
  o.bake.mask_distance_m = a.mask_m;
  if (!(a.clamp_min_dbm < a.clamp_max_dbm)) return fail("--clamp-min", "must be below --clamp-max");
  o.bake.clamp_min_dbm = a.clamp_min_dbm;
  o.bake.clamp_max_dbm = a.clamp_max_dbm;
  if (a.threads < 1 || a.threads > 256) return fail("--threads", "must be 1..256");
  o.bake.threads = a.threads;
  o.read.threads = a.threads;
  if (!(a.margin_m >= 0)) return fail("--margin", "must be ≥ 0");
  o.margin_m = a.margin_m;
  return o;
}

ProgressBar::ProgressBar(std::string label)
    : label_(std::move(label)),
      tty_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()) {}

void ProgressBar::update(std::size_t done, std::size_t total) {
  if (!tty_ || total == 0) return;
  const double frac = static_cast<double>(done) / static_cast<double>(total);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const int width = 30, filled = static_cast<int>(frac * width);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(width, '.');
  char eta[32] = "ETA --";
  if (done > 0) std::snprintf(eta, sizeof eta, "ETA %.0f s", elapsed / frac - elapsed);
  std::fprintf(stderr, "\r%s %zu/%zu [%s] %s   ", label_.c_str(), done, total, bar.c_str(), eta);
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

int run_and_report_bake(const std::vector<std::filesystem::path>& files, assets::PipelineOptions options) {
  ProgressBar bar("baking networks");
  options.bake.progress = [&](std::size_t done, std::size_t total) { bar.update(done, total); };
  assets::PipelineReport report;
  const auto t0 = std::chrono::steady_clock::now();
  auto baked = assets::run_bake_pipeline(files, options, &report);
  bar.finish();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!report.survey.files.empty()) std::cout << assets::format_summary(report.survey);
  if (report.duplicates_merged) std::cout << "duplicate samples merged: " << report.duplicates_merged << "\n";
  for (const auto& f : report.survey.files) {
    if (f.server_export) std::cerr << "wifixr: warning: " << assets::server_export_message(f) << "\n";
  }
  for (const auto& n : report.notes) std::cerr << "wifixr: note: " << n << "\n";
  if (!baked.ok()) return report_failure(baked.error().message() + " (nothing written)");
  const auto& L = baked.value();
  std::printf("baked %zu of %zu networks onto %d x %d nodes (%.2f m cells) in %.2f s\n",
              report.networks_baked, report.networks_total, L.grid.nx, L.grid.ny, L.grid.cell_m, secs);
  for (const auto& l : L.layers) {
    std::printf("  %-32s %2zu BSSID(s) %-7s ch %-3s %6llu samples  %7.1f .. %6.1f dBm\n", l.key.c_str(),
                l.bssids.size(), std::string(assets::band_name(l.band)).c_str(),
                channel_label(l.channel).c_str(), static_cast<unsigned long long>(l.sample_count),
                static_cast<double>(l.min_dbm), static_cast<double>(l.max_dbm));
  }
  if (!options.out.empty()) std::printf("wrote %s\n", options.out.string().c_str());
  for (const auto& t : report.geotiffs) std::printf("wrote %s\n", t.string().c_str());
  return kExitOk;
}

}  // namespace wifixr::app
