// @brief `wifixr bake FILES... --out layers.wfl`: survey files → baked signal layers (+ GeoTIFF).
#include <iostream>

#include "assets/bake/scene_bake.hpp"
#include "command.hpp"
#include "survey_cli.hpp"

namespace wifixr::app {
namespace {

struct Args {
  std::vector<std::string> files;
  std::string scene;
  std::string out;
  std::string geotiff;
  BakeArgs bake;
};

int run(Args a, CLI::App& sub) {
  std::optional<assets::SceneBakeSettings> scene;
  if (!a.scene.empty()) {
    auto s = assets::read_scene_bake_settings(a.scene);
    if (!s.ok()) return report_failure(s.error().message());
    scene = std::move(s.value());
    // Manifest settings apply unless the option was given on the command line.
    auto given = [&](const char* name) { return sub.get_option(name)->count() > 0; };
    if (scene->key && !given("--key")) a.bake.key = *scene->key;
    if (scene->cell_m && !given("--cell")) a.bake.cell = std::to_string(*scene->cell_m);
    if (scene->smoothing_m2 && !given("--smoothing")) a.bake.smoothing_m2 = *scene->smoothing_m2;
    if (scene->max_accuracy_m && !given("--max-accuracy")) a.bake.max_accuracy_m = *scene->max_accuracy_m;
    if (scene->mask_distance_m && !given("--mask")) a.bake.mask_m = *scene->mask_distance_m;
    if (scene->min_samples && !given("--min-samples")) a.bake.min_samples = *scene->min_samples;
  }
  auto opt = to_pipeline_options(a.bake);
  if (!opt.ok()) {
    std::cerr << "wifixr bake: " << opt.error().message() << "\n";
    return kExitUsage;
  }
  std::vector<std::filesystem::path> files(a.files.begin(), a.files.end());
  if (files.empty() && scene) files = scene->survey_files;
  if (files.empty()) {
    std::cerr << "wifixr bake: no survey files (give FILES or a --scene whose manifest lists survey.files)\n";
    return kExitUsage;
  }
  if (!a.out.empty()) {
    opt->out = a.out;
  } else if (scene && scene->layers) {
    opt->out = *scene->layers;
  } else {
    std::cerr << "wifixr bake: --out is required (or a --scene naming \"layers\")\n";
    return kExitUsage;
  }
  if (scene) opt->area = scene->area;
  if (!a.geotiff.empty()) opt->geotiff_dir = a.geotiff;
  return run_and_report_bake(files, std::move(opt.value()));
}

const CommandRegistrar kRegistrar{CommandSpec{
    "bake", "Bake survey files into per-network signal layers (.wfl), optionally GeoTIFFs",
    [](CLI::App& sub) -> std::function<int()> {
      auto args = std::make_shared<Args>();
      sub.add_option("files", args->files, "Survey CSV files (WiGLE 1.4/1.6, Kismet export)");
      sub.add_option("--scene", args->scene,
                     "Scene manifest: origin and campus bounds (and optional survey block)");
      sub.add_option("--out", args->out, "Layers file to write (.wfl)");
      sub.add_option("--geotiff", args->geotiff, "Also write one GeoTIFF per network into this folder");
      add_bake_options(sub, args->bake);
      return [args, &sub] { return run(*args, sub); };
    }}};

}  // namespace
}  // namespace wifixr::app
