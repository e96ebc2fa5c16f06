// @brief Planner: footprints → propagation model, region, AP estimates; metrics and what-ifs.
#include "assets/analysis/planner.hpp"

#include "assets/analysis/footprints.hpp"
#include "assets/survey/simulate.hpp"

namespace wifixr::assets {

Result<Planner> Planner::create(const Scene& scene, BakedLayers layers, const Requirements& r,
                                const std::vector<Sample>* samples, int threads) {
  if (layers.layers.empty())
    return fail(scene.manifest.file.string(), "the scene's layer set holds no network");
  PropagationModel model(footprints_from_mesh(scene.buildings).rings,
                         propagation_params(SimulationOptions{}));
  Planner p(std::move(layers), r, std::move(model), threads);
  WIFIXR_TRY_ASSIGN(p.region_, region_mask(p.layers_, r, p.model_));
  if (samples) {
    ApFitOptions o;
    o.threads = threads;
    o.walls = &p.model_;
    p.aps_ = estimate_access_points(*samples, EnuFrame(p.layers_.origin), o);
  }
  return p;
}

Metrics Planner::metrics(const BakedLayers& layers) const {
  return compute_metrics(layers, requirements_, region_, threads_);
}

Result<BakedLayers> Planner::apply(const std::vector<WhatIf>& changes) const {
  return apply_what_if(layers_, aps_, model_, changes, ApFitOptions{}.ap_height_above_receiver_m, threads_);
}

double total_overlap_area_m2(const Metrics& m) {
  double a = 0.0;
  for (const auto& c : m.channels) a += c.overlap_area_m2;
  return a;
}

std::optional<WhatIf> Planner::suggest_channel_change() const {
  const double before = total_overlap_area_m2(metrics(layers_));
  std::optional<WhatIf> best;
  double best_area = before;
  for (const auto& li : layers_.layers) {
    if (li.band != Band::k2g4) continue;
    for (int ch : {1, 6, 11}) {
      if (ch == li.channel) continue;
      WhatIf w;
      w.kind = WhatIf::Kind::kSetChannel;
      w.network = li.key;
      w.channel = ch;
      auto changed = apply({w});
      if (!changed) continue;  // e.g. the key would repeat
      const double area = total_overlap_area_m2(metrics(*changed));
      if (area < best_area - 1e-9) best_area = area, best = w;
    }
  }
  return best;
}

}  // namespace wifixr::assets
