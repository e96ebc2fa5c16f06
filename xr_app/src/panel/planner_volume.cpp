// @brief apply_planner_frame: poll the planner, swap the volume's layers at the frame boundary.
#include "panel/planner_volume.hpp"

#include <chrono>

namespace wifixr::app {

PlannerFrame apply_planner_frame(PlannerSession& planner, render::FrameRing& frames,
                                 render::VolumeRenderer& volume, ptf::WifiLayers& layers,
                                 ptf::PtfParams& params) {
  PlannerFrame out;
  out.outcome = planner.poll();
  auto next = planner.take_volume_update();
  if (!next) return out;
  const auto t0 = std::chrono::steady_clock::now();
  ptf::PtfParams bound = params;
  rebind_networks(bound, layers, next->layers);
  if (auto v = ptf::validate_params(bound, next->layers); !v.ok()) {
    planner.refuse("volume: " + v.error().message());
  } else if (auto s = volume.set_layers(frames, std::move(next->packed)); !s.ok()) {
    planner.refuse("volume: " + s.error().message());
  } else {
    layers = std::move(next->layers);
    params = bound;
    out.swapped = true;
  }
  out.outcome = true;
  out.upload_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace wifixr::app
