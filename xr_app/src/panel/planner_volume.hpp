// @brief apply_planner_frame: the frame boundary where the planner's finished jobs reach the
// session's state and the volume (the walkthrough calls it once per frame; tests the same).
#pragma once

#include "panel/planner_session.hpp"
#include "ptf/ptf_params.hpp"
#include "ptf/wifi_layers.hpp"
#include "render/frame_ring.hpp"
#include "render/volume_renderer.hpp"

namespace wifixr::app {

struct PlannerFrame {
  bool outcome = false;    ///< a job's outcome was applied this frame (accepted or refused)
  bool swapped = false;    ///< the volume draws the planner's new layers from this frame on
  double upload_ms = 0.0;  ///< time of the volume's re-binding and set_layers (0: no swap)
};

/// Render thread, after FrameRing::begin() and before the volume's passes: PlannerSession::poll()
/// (never waits for a running job), then, when an accepted change left new volume layers, binds
/// `params` to them by network name (rebind_networks), validates, and records their upload into
/// this frame (VolumeRenderer::set_layers of the layers the job packed: copies only); `layers`
/// and `params` become the new ones. A failure
/// there is reported as the planner's last outcome (refuse()) and leaves all three as they were.
PlannerFrame apply_planner_frame(PlannerSession& planner, render::FrameRing& frames,
                                 render::VolumeRenderer& volume, ptf::WifiLayers& layers,
                                 ptf::PtfParams& params);

}  // namespace wifixr::app
