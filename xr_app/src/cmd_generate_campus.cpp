// @brief `wifixr generate-campus`: write the deterministic synthetic campus to a folder.
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "assets/generate/campus_generator.hpp"
#include "command.hpp"

namespace wifixr::app {
namespace {

struct GenerateOptions {
  assets::CampusOptions campus;
  std::string out;
};

std::function<int()> add_generate_campus(CLI::App& sub) {
  auto opt = std::make_shared<GenerateOptions>();
  sub.footer(
      "Writes scene.json, buildings.glb, tree.glb, map.png and trees.csv into DIR. The same seed and\n"
      "options always give byte-identical files. Open the result with: wifixr render --scene DIR/scene.json");
  sub.add_option("--seed", opt->campus.seed, "Random seed; the same seed gives the same campus")
      ->capture_default_str();
  sub.add_option("--out", opt->out, "Output folder (created if missing; existing campus files are replaced)")
      ->required()
      ->type_name("DIR");
  sub.add_option("--lat", opt->campus.origin.lat_deg, "Origin latitude, degrees north (campus centre)")
      ->capture_default_str()
      ->check(CLI::Range(-80.0, 80.0));
  sub.add_option("--lon", opt->campus.origin.lon_deg, "Origin longitude, degrees east")
      ->capture_default_str()
      ->check(CLI::Range(-180.0, 180.0));
  sub.add_option("--size-m", opt->campus.size_m, "Side of the square campus, metres")
      ->capture_default_str()
      ->check(CLI::Range(300.0, 4000.0));
  sub.add_option("--buildings", opt->campus.building_count, "Number of buildings")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  sub.add_option("--trees", opt->campus.tree_count, "Number of trees")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  sub.add_flag(
      "--survey", opt->campus.survey,
      "Also simulate a WiGLE survey (survey/) and name it in the manifest, so the layers bake on first use");
  sub.add_flag("--realistic-survey", opt->campus.realistic_survey,
               "With --survey: a campus's density of APs (719 BSSIDs), phones like a real walk (WiGLE-like "
               "logging), 16 files; baked at 4 m");
  sub.add_option("--map-px", opt->campus.map_pixels, "Map image side, pixels")
      ->capture_default_str()
      ->check(CLI::Range(256, 8192));
  return [opt]() -> int {
    if (opt->campus.realistic_survey && !opt->campus.survey)
      return report_usage("generate-campus", "--realistic-survey needs --survey");
    const auto t0 = std::chrono::steady_clock::now();
    auto result = assets::generate_campus(opt->out, opt->campus);
    if (!result) return report_failure(result.error().message());
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("generated campus (seed %llu): %d buildings, %d trees, %dx%d map, %.0f m square, in %.2f s\n",
                static_cast<unsigned long long>(opt->campus.seed), result->buildings, result->trees,
                opt->campus.map_pixels, opt->campus.map_pixels, opt->campus.size_m, s);
    std::printf("scene: %s\n", result->manifest.string().c_str());
    return kExitOk;
  };
}

const CommandRegistrar registrar{
    {"generate-campus", "Generate the deterministic synthetic campus (buildings, map, trees, manifest)",
     add_generate_campus}};

}  // namespace
}  // namespace wifixr::app
