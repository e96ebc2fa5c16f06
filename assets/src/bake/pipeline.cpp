// @brief run_bake_pipeline: read, merge duplicates, group, filter, bake, write.
#include "assets/bake/pipeline.hpp"

#include "assets/bake/scans.hpp"
#include "assets/export/geotiff.hpp"
#include "common/atomic_file.hpp"

namespace wifixr::assets {

std::vector<std::string> survey_devices(const Survey& survey) {
  std::vector<std::string> models, names;
  for (const auto& f : survey.files) {
    models.push_back(f.model);
    names.push_back(f.path.filename().string());
  }
  return device_names(models, names);
}

Result<BakedLayers> run_bake_pipeline(const std::vector<std::filesystem::path>& files,
                                      const PipelineOptions& opt, PipelineReport* report) {
  PipelineReport local;
  PipelineReport& rep = report ? *report : local;
  if (files.empty()) return fail("bake", "no survey files given");
  // Every output is checked before any is written (a bad --geotiff must not leave a new .wfl).
  if (!opt.out.empty()) {
    WIFIXR_TRY(check_output_file(opt.out, "layers file"));
  }
  if (opt.geotiff_dir) {
    WIFIXR_TRY(check_output_dir(*opt.geotiff_dir, "GeoTIFF folder"));
  }
  WIFIXR_TRY_ASSIGN(rep.survey, read_surveys(files, opt.read));
  if (rep.survey.samples.empty()) {
    return fail("bake", "no usable WiFi samples in " + std::to_string(files.size()) + " file(s): " +
                            std::to_string(rep.survey.stats.rows) + " rows read, all skipped or rejected");
  }
  rep.duplicates_merged = merge_duplicate_samples(rep.survey.samples);
  const NetworkSet nets = group_networks(rep.survey.samples, opt.key, opt.filter);
  rep.networks_total = nets.networks_before_filters;
  if (nets.networks.empty()) {
    return fail("bake", "no networks left after the filters (" +
                            std::to_string(nets.networks_before_filters) + " networks before filtering)");
  }
  const BakeArea area = opt.area ? *opt.area : area_around_samples(rep.survey.samples, opt.margin_m);
  BakeOptions bake = opt.bake;
  if (bake.file_devices.empty()) bake.file_devices = survey_devices(rep.survey);
  WIFIXR_TRY_ASSIGN(auto baked, bake_layers(rep.survey.samples, nets, area, bake, &rep.notes));
  rep.networks_baked = baked.layers.size();
  // GeoTIFFs first: the layers file, the main output, is written only when they all were.
  if (opt.geotiff_dir) {
    WIFIXR_TRY_ASSIGN(rep.geotiffs, write_geotiffs(*opt.geotiff_dir, baked));
  }
  if (!opt.out.empty()) {
    WIFIXR_TRY(write_layers(opt.out, baked));
  }
  return baked;
}

}  // namespace wifixr::assets
