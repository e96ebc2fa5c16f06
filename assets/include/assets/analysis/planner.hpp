/// @brief The planner's answers in one object, for the report CLI and the walkthrough UI:
/// metrics against requirements, access-point estimates, and what-if layer sets.
///
/// Typical use (the in-VR markers and what-if panel):
/// ```cpp
/// auto planner = Planner::create(scene, std::move(layers), requirements, &survey.samples);
/// for (const ApEstimate& ap : planner->access_points()) { /* marker at ap.position_m ± ap.uncertainty_m */ }
/// auto changed = planner->apply({parse_what_if("channel eduroam/ch6 11").value()});
/// Metrics after = planner->metrics(*changed);   // and render::layers_from_bake(*changed, ...) for the
/// volume
/// ```
/// Walls come from the scene's buildings mesh (analysis/footprints.hpp) with the survey
/// simulator's propagation parameters. Everything is CPU only; thread-safe for const calls.
#pragma once

#include <optional>
#include <vector>

#include "assets/analysis/ap_fit.hpp"
#include "assets/analysis/metrics.hpp"
#include "assets/analysis/requirements.hpp"
#include "assets/analysis/what_if.hpp"
#include "assets/bake/layers.hpp"
#include "assets/scene/scene.hpp"
#include "assets/survey/propagation.hpp"

namespace wifixr::assets {

class Planner {
 public:
  /// `samples` (optional) feed the AP estimates; without them access_points() is empty and
  /// only channel changes, disabling and virtual APs are possible. Fails on a bad region
  /// (e.g. a polygon outside the campus).
  static Result<Planner> create(const Scene& scene, BakedLayers layers, const Requirements& requirements,
                                const std::vector<Sample>* samples, int threads = 2);

  [[nodiscard]] const BakedLayers& layers() const { return layers_; }
  [[nodiscard]] const Requirements& requirements() const { return requirements_; }
  [[nodiscard]] const std::vector<ApEstimate>& access_points() const { return aps_; }
  [[nodiscard]] const PropagationModel& propagation() const { return model_; }
  [[nodiscard]] const RegionMask& region() const { return region_; }

  /// Metrics of any layer set on the same grid (the base, or a what-if result).
  [[nodiscard]] Metrics metrics(const BakedLayers& layers) const;
  /// The base layers with `changes` applied (what_if.hpp).
  [[nodiscard]] Result<BakedLayers> apply(const std::vector<WhatIf>& changes) const;
  /// The single 2.4 GHz channel change (to 1, 6 or 11) that removes the most co-channel overlap
  /// area, if any removes some.
  [[nodiscard]] std::optional<WhatIf> suggest_channel_change() const;

 private:
  Planner(BakedLayers layers, Requirements r, PropagationModel model, int threads)
      : layers_(std::move(layers)),
        requirements_(std::move(r)),
        model_(std::move(model)),
        threads_(threads) {}
  BakedLayers layers_;
  Requirements requirements_;
  PropagationModel model_;
  RegionMask region_;
  std::vector<ApEstimate> aps_;
  int threads_ = 2;
};

/// Total co-channel overlap area over all channels (m²).
double total_overlap_area_m2(const Metrics& m);

}  // namespace wifixr::assets
