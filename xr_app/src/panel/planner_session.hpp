// @brief PlannerSession: the walkthrough's planner (assets::Planner) and its what-if state, for
// the panel's Planner tab and the access-point markers.
//
// The planner works on the scene's baked layers and survey samples (AP estimates) when the
// manifest names them, else on the layers the volume shows (the analytic demo networks: no
// estimates, so only channel changes, disabling and virtual APs). It is created on first use
// (ensure(): reads the files and fits the APs, seconds on the default campus), not at start,
// so a walkthrough that never opens the Planner tab pays nothing.
//
// Every accepted change is appended to the list of changes, and the base layers with all of
// them applied become the current layer set: its metrics, and up to ptf::kMaxNetworks of its
// networks (every virtual AP's, then the first others, in layer order) as the volume's next
// layers (take_volume_layers(), once per accepted change). A refused change leaves everything
// as it was and says why in message().
//
// Jobs. The fit (ensure()) and every what-if (apply(), reset()) are jobs. With
// PlannerSessionOptions::background (the walkthrough) a job runs on the session's own
// BackgroundWorker: the call returns at once, computing() is true, and everything the getters
// show (layers, metrics, markers, message) stays the last accepted state until the frame thread
// calls poll() after the job ended, which applies its outcome in one step. One job at a time: a
// change asked for while one computes is refused ("still computing ...") and changes nothing (the
// Planner tab disables its buttons meanwhile). Without `background` (tests, scripted captures,
// benchmarks) a job runs inside the call and its outcome is applied before the call returns.
//
// Exit: the destructor drops nothing that was accepted (there is nothing to save) and joins the
// worker: it waits for a running job (the fit can take seconds; a what-if under a second), then
// discards its outcome. Jobs read only the scene, the planner made by an earlier job (const, and
// thread-safe for const calls) and copies of their inputs.
//
// Frames: ENU metres of the scene (+z up). Apart from the worker, everything runs on one thread
// (the frame thread).
#pragma once

#include <cstdint>
#include <functional>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "assets/analysis/planner.hpp"
#include "assets/scene/scene.hpp"
#include "common/background_worker.hpp"
#include "ptf/ptf_params.hpp"
#include "ptf/wifi_layers.hpp"
#include "render/volume_renderer.hpp"

namespace wifixr::app {

/// One access-point marker: an estimated AP (moved where a what-if moved it) or a virtual AP.
struct ApMarker {
  glm::vec3 position_enu_m{0.0f};  ///< antenna position (z: ENU height)
  float uncertainty_m = 0.0f;      ///< 1σ radius of the position (0 for a virtual AP)
  std::string label;               ///< BSSID or "virtual SSID"
  std::string network;             ///< the layer key of its network ("" when it belongs to none)
};

struct PlannerSessionOptions {
  /// Run the fit and the what-ifs on a worker thread (see the file comment); false: inside the
  /// call that asks for them.
  bool background = false;
  /// Test hook, run on the thread that runs each job, before the job's work; it gets the
  /// worker's stop token (requested when the session is destroyed; never, without `background`).
  std::function<void(std::stop_token)> before_job;
  /// The volume renderer's VolumeOptions::tile_cells: jobs pack the volume's next layers for it
  /// (VolumeRenderer::pack_layers), so the frame that swaps them in only copies.
  std::uint32_t volume_tile_cells = render::VolumeOptions{}.tile_cells;
  /// Threads of the planner's own fit, metrics and predictions (assets::Planner::create).
  int threads = 2;
};

/// The volume's next layers, and the same packed for the renderer (VolumeRenderer::set_layers).
struct VolumeUpdate {
  ptf::WifiLayers layers;
  render::PackedLayers packed;
};

class PlannerSession {
 public:
  /// Observes `scene` (must outlive this); copies `shown`, the volume's layers at start.
  PlannerSession(const assets::Scene& scene, const ptf::WifiLayers& shown,
                 PlannerSessionOptions options = {});
  ~PlannerSession();
  PlannerSession(const PlannerSession&) = delete;
  PlannerSession& operator=(const PlannerSession&) = delete;

  /// Starts creating the planner on the first call (a job). True once it is ready; false while
  /// the fit computes (computing()) or when it could not be made (message() says why).
  bool ensure();
  [[nodiscard]] bool ready() const { return planner_.has_value(); }

  /// Tries `change` on top of the accepted ones (see the file comment), as a job. Without
  /// `background`: true when accepted; false when refused, and message() says why (unknown
  /// network, channel not in the band, more networks than the volume draws, the last network
  /// disabled, ...). In the background: true when the job started (its outcome, accepted or
  /// refused, comes with a later poll()); false when refused at once (no planner yet, or a job
  /// still computing).
  bool apply(const assets::WhatIf& change);
  /// The same from text as `wifixr report --what-if` takes it ("disable KEY", ...).
  bool apply_text(const std::string& text);
  /// Records a change the caller refused before trying it (e.g. no probe point yet) as the
  /// last outcome, so the panel shows why.
  void refuse(const std::string& why) {
    failed_ = true;
    message_ = why;
    ++outcomes_;
  }
  /// Drops every change: back to the base layers (a job, like apply()).
  void reset();

  /// Whether a job was started and its outcome is not applied yet.
  [[nodiscard]] bool computing() const { return computing_; }
  /// What the running job does ("fitting access points", "disable alpha/ch6", ...); "" when idle.
  [[nodiscard]] const std::string& computing_what() const { return computing_what_; }
  /// Frame thread, once per frame (a frame boundary): applies the outcome of a job that has
  /// ended, if any. True when it applied one. Never waits.
  bool poll();
  /// Blocks until the running job has ended (its outcome still waits for poll()). For tests and
  /// benchmarks; returns at once without `background`.
  void wait_for_job();

  /// The current layer set (base + changes) and its metrics; null before ensure() succeeded.
  [[nodiscard]] const assets::BakedLayers* layers() const;
  [[nodiscard]] const assets::Metrics* metrics() const { return metrics_ ? &*metrics_ : nullptr; }
  [[nodiscard]] const std::vector<assets::WhatIf>& changes() const { return changes_; }
  /// The estimated APs (empty without survey samples).
  [[nodiscard]] const std::vector<assets::ApEstimate>& access_points() const;
  /// Markers of the current state: estimated APs (moves applied) and virtual APs.
  [[nodiscard]] std::vector<ApMarker> markers() const;

  /// "covered 63.2 % | dead zones 1234 m2 (36.8 %) | co-channel 567 m2" for the current
  /// metrics (coverage: cells some network covers; co-channel: overlap area over all channels).
  [[nodiscard]] std::string summary() const;
  /// The last outcome: what was applied (with the summary), or why it was refused; while the fit
  /// computes, what it does.
  [[nodiscard]] const std::string& message() const { return message_; }
  [[nodiscard]] bool last_failed() const { return failed_; }
  /// Counts outcomes (accepted, refused, failed to start): a new value means a new message().
  [[nodiscard]] std::uint64_t outcomes() const { return outcomes_; }
  /// Wall time of the last accepted change's job (apply + metrics + volume layers), ms.
  [[nodiscard]] double last_update_ms() const { return update_ms_; }

  /// The volume's layers after the last accepted change or reset, once (then nothing).
  std::optional<VolumeUpdate> take_volume_update();
  /// The same, the layers alone.
  std::optional<ptf::WifiLayers> take_volume_layers();

 private:
  struct Outcome;
  void start(std::string what, std::function<Outcome(std::stop_token)> job);
  void accept(Outcome outcome);
  Outcome fit() const;
  Outcome rebuild(std::vector<assets::WhatIf> changes, const std::string& what) const;
  bool ask(std::vector<assets::WhatIf> changes, const std::string& what);

  const assets::Scene& scene_;
  const ptf::WifiLayers shown_;
  PlannerSessionOptions options_;
  std::optional<assets::Planner> planner_;  ///< set once, by the fit's outcome; const for jobs after
  bool tried_ = false;
  bool computing_ = false;
  std::string computing_what_;
  std::vector<assets::WhatIf> changes_;
  std::optional<assets::BakedLayers> current_;  ///< base + changes (empty: the base itself)
  std::optional<assets::Metrics> metrics_;
  std::optional<VolumeUpdate> pending_;
  std::string message_;
  bool failed_ = false;
  std::uint64_t outcomes_ = 0;
  double update_ms_ = 0.0;
  std::mutex done_mutex_;
  std::unique_ptr<Outcome> done_;             ///< a finished job's outcome, applied by poll()
  std::unique_ptr<BackgroundWorker> worker_;  ///< background only; last: joined before the rest goes
};

/// The analytic (or any) volume layers as a layer set the planner takes: key and SSID = the
/// network's name, band from its channel, distance 0 (trusted), origin `origin`.
assets::BakedLayers baked_from_volume_layers(const ptf::WifiLayers& layers, const assets::GeoPoint& origin);

/// Binds `params` to `next` layers (ptf::bind_networks) keeping, by network name, what the user
/// set for `previous` ones (shown or not, colour); analytic networks A/B stay in range.
void rebind_networks(ptf::PtfParams& params, const ptf::WifiLayers& previous, const ptf::WifiLayers& next);

}  // namespace wifixr::app
