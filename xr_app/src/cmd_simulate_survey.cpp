// @brief `wifixr simulate-survey --out DIR`: synthetic WiGLE 1.6 survey of a campus (+ truth, + bake).
#include <cstdio>
#include <iostream>

#include "assets/generate/campus_generator.hpp"
#include "assets/survey/simulate.hpp"
#include "command.hpp"
#include "common/atomic_file.hpp"
#include "survey_cli.hpp"

namespace wifixr::app {
namespace {

struct Args {
  std::string out;
  std::uint64_t seed = 1;
  int sessions = 6;
  int receivers = 2;
  double session_s = 900.0;
  std::string campus = "generated";
  std::uint64_t campus_seed = 1;
  double size_m = 0.0;  // 0: the campus's default side
  int blocks = 4;
  std::vector<double> origin;
  std::string bake_out;
  std::string geotiff;
  bool realistic = false;
  BakeArgs bake;
};

int run(const Args& a, bool sessions_given, bool receivers_given, bool session_s_given) {
  // Each option is range-checked on its own and named: 1e10 s once overflowed to 0 rows (exit 0),
  // a 1e7 m campus ran out of memory with only "std::bad_alloc".
  const auto bad = [](const char* option, const std::string& why) {
    return report_usage("simulate-survey", std::string(option) + ": " + why);
  };
  if (a.sessions < 1 || a.sessions > 100)
    return bad("--sessions", "must be 1..100, got " + std::to_string(a.sessions));
  if (a.receivers < 1 || a.receivers > 16)
    return bad("--receivers", "must be 1..16, got " + std::to_string(a.receivers));
  if (!(a.session_s >= 1.0 && a.session_s <= 86400.0))
    return bad("--session-s", "must be 1..86400 s (a day), got " + std::to_string(a.session_s));
  if (a.size_m != 0.0 && !(a.size_m > 10.0 && a.size_m <= 5000.0))
    return bad("--size", "must be above 10 and at most 5000 m, got " + std::to_string(a.size_m));
  if (a.blocks < 1 || a.blocks > 50) return bad("--blocks", "must be 1..50, got " + std::to_string(a.blocks));
  if (Status s = check_output_dir(a.out, "survey folder"); !s.ok())
    return report_failure(s.error().message());
  if (!a.bake_out.empty()) {
    if (Status s = check_output_file(a.bake_out, "layers file"); !s.ok())
      return report_failure(s.error().message());
  }
  if (!a.geotiff.empty()) {
    if (a.bake_out.empty()) return bad("--geotiff", "needs --bake");
    if (Status s = check_output_dir(a.geotiff, "GeoTIFF folder"); !s.ok())
      return report_failure(s.error().message());
  }
  if (a.campus != "generated" && a.campus != "blocks") {
    std::cerr << "wifixr simulate-survey: --campus expects generated or blocks, got '" << a.campus << "'\n";
    return kExitUsage;
  }
  assets::GeoPoint origin{38.9869, -76.9426, 0.0};
  if (!a.origin.empty()) {
    if (a.origin.size() != 2 || std::fabs(a.origin[0]) > 90 || std::fabs(a.origin[1]) > 180) {
      std::cerr << "wifixr simulate-survey: --origin expects LAT,LON in degrees\n";
      return kExitUsage;
    }
    origin = {a.origin[0], a.origin[1], 0.0};
  }
  auto bake_opt = to_pipeline_options(a.bake);
  if (!bake_opt.ok()) {
    std::cerr << "wifixr simulate-survey: " << bake_opt.error().message() << "\n";
    return kExitUsage;
  }
  assets::SurveyCampus campus;
  if (a.campus == "generated") {  // the synthetic campus generate-campus writes (same seed, same buildings)
    assets::CampusOptions co;
    co.seed = a.campus_seed;
    co.origin = origin;
    if (a.size_m != 0.0) co.size_m = a.size_m;
    auto generated = assets::generated_survey_campus(co);
    if (!generated.ok()) return report_failure(generated.error().message());
    campus = std::move(generated.value());
  } else {
    campus = assets::default_survey_campus(origin, a.size_m != 0.0 ? a.size_m : 600.0, a.blocks);
  }
  assets::SimulationOptions so =
      a.realistic ? assets::SimulationOptions::realistic() : assets::SimulationOptions{};
  so.seed = a.seed;
  // The realistic preset has its own walk shape unless the options were given.
  if (!a.realistic || sessions_given) so.sessions = a.sessions;
  if (!a.realistic || receivers_given) so.receivers = a.receivers;
  if (!a.realistic || session_s_given) so.session_s = a.session_s;
  auto sim = assets::simulate_survey(campus, so, a.out);
  if (!sim.ok()) return report_failure(sim.error().message());
  std::printf("simulated %zu access points (BSSIDs), %llu WiFi rows in %zu files\n",
              sim->access_points.size(), static_cast<unsigned long long>(sim->wifi_rows),
              sim->csv_files.size());
  for (const auto& f : sim->csv_files) std::printf("wrote %s\n", f.string().c_str());
  if (!sim->truth_file.empty()) std::printf("wrote %s (ground truth)\n", sim->truth_file.string().c_str());
  if (a.bake_out.empty()) return kExitOk;
  bake_opt->out = a.bake_out;
  bake_opt->area =
      assets::BakeArea{campus.origin, campus.min_x_m, campus.min_y_m, campus.max_x_m, campus.max_y_m};
  if (!a.geotiff.empty()) bake_opt->geotiff_dir = a.geotiff;
  return run_and_report_bake(sim->csv_files, std::move(bake_opt.value()));
}

const CommandRegistrar kRegistrar{CommandSpec{
    "simulate-survey", "Simulate a WiFi survey of the campus: WiGLE 1.6 files, ground truth, optional bake",
    [](CLI::App& sub) -> std::function<int()> {
      auto args = std::make_shared<Args>();
      sub.add_option("--out", args->out, "Folder for the CSV files and truth.wfl")->required();
      sub.add_option("--seed", args->seed, "Random seed (same seed, same files)")->capture_default_str();
      sub.add_option("--sessions", args->sessions, "Walking sessions (one file each)")->capture_default_str();
      sub.add_option("--receivers", args->receivers, "Receivers sharing the sessions")->capture_default_str();
      sub.add_option("--session-s", args->session_s, "Length of each session, seconds")
          ->capture_default_str();
      sub.add_option("--campus", args->campus,
                     "generated: the generate-campus campus (its buildings and paths); blocks: a simple grid")
          ->capture_default_str();
      sub.add_option("--campus-seed", args->campus_seed, "Seed of the generated campus")
          ->capture_default_str();
      sub.add_option("--size", args->size_m, "Campus side, metres (default: 1000 generated, 600 blocks)");
      sub.add_option("--blocks", args->blocks, "--campus blocks: building blocks per side")
          ->capture_default_str();
      sub.add_option("--origin", args->origin, "Campus origin LAT,LON (degrees)")
          ->delimiter(',')
          ->expected(2);
      sub.add_option("--bake", args->bake_out, "Also bake the simulated files into this layers file");
      sub.add_option("--geotiff", args->geotiff, "With --bake: also write GeoTIFFs into this folder");
      sub.add_flag(
          "--realistic", args->realistic,
          "Scanners like a real walk: a campus deployment (hundreds of APs, 3 radios each), two phones "
          "a few dB apart walking together (4 routes x 8 min, 8 files), scans every 3 s that miss weak "
          "APs");
      add_bake_options(sub, args->bake);
      return [args, &sub] {
        auto given = [&](const char* name) { return sub.get_option(name)->count() > 0; };
        return run(*args, given("--sessions"), given("--receivers"), given("--session-s"));
      };
    }}};

}  // namespace
}  // namespace wifixr::app
