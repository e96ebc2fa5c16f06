// @brief PlannerSession: the walkthrough's planner (assets::Planner) and its what-if state, for
// the panel's Planner tab and the access-point markers.
//
// The planner works on the scene's baked layers and survey samples (AP estimates) when the
// manifest names them, else on the layers the volume shows (the analytic demo networks: no
// estimates, so only channel changes, disabling and virtual APs). It is created on first use
// (ensure(): reads the files and fits the APs, which can take a second or more), not at start,
// so a walkthrough that never opens the Planner tab pays nothing.
//
// Every accepted change is appended to the list of changes, and the base layers with all of
// them applied become the current layer set: its metrics, and up to ptf::kMaxNetworks of its
// networks (every virtual AP's, then the first others, in layer order) as the volume's next
// layers (take_volume_layers(), once per accepted change). A refused change leaves everything
// as it was and says why in message().
//
// Frames: ENU metres of the scene (+z up). Not thread-safe; runs on the frame thread.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "assets/analysis/planner.hpp"
#include "assets/scene/scene.hpp"
#include "ptf/ptf_params.hpp"
#include "ptf/wifi_layers.hpp"

namespace wifixr::app {

/// One access-point marker: an estimated AP (moved where a what-if moved it) or a virtual AP.
struct ApMarker {
  glm::vec3 position_enu_m{0.0f};  ///< antenna position (z: ENU height)
  float uncertainty_m = 0.0f;      ///< 1σ radius of the position (0 for a virtual AP)
  std::string label;               ///< BSSID or "virtual SSID"
  std::string network;             ///< the layer key of its network ("" when it belongs to none)
};

class PlannerSession {
 public:
  /// Observes `scene` (must outlive this); copies `shown`, the volume's layers at start.
  PlannerSession(const assets::Scene& scene, const ptf::WifiLayers& shown);

  /// Creates the planner on the first call; false (and message()) when it cannot be made.
  bool ensure();
  [[nodiscard]] bool ready() const { return planner_.has_value(); }

  /// Tries `change` on top of the accepted ones (see the file comment). False: refused, and
  /// message() says why (unknown network, channel not in the band, more networks than the
  /// volume draws, the last network disabled, ...).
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
  /// Drops every change: back to the base layers.
  void reset();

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
  /// The last outcome: what was applied (with the summary), or why it was refused.
  [[nodiscard]] const std::string& message() const { return message_; }
  [[nodiscard]] bool last_failed() const { return failed_; }
  /// Counts outcomes (accepted, refused, failed to start): a new value means a new message().
  [[nodiscard]] std::uint64_t outcomes() const { return outcomes_; }
  /// CPU time of the last accepted change (apply + metrics + volume layers), ms.
  [[nodiscard]] double last_update_ms() const { return update_ms_; }

  /// The volume's layers after the last accepted change or reset, once (then nothing).
  std::optional<ptf::WifiLayers> take_volume_layers();

 private:
  bool rebuild(std::vector<assets::WhatIf> changes, const std::string& what);

  const assets::Scene& scene_;
  ptf::WifiLayers shown_;
  std::optional<assets::Planner> planner_;
  bool tried_ = false;
  std::vector<assets::WhatIf> changes_;
  std::optional<assets::BakedLayers> current_;  ///< base + changes (empty: the base itself)
  std::optional<assets::Metrics> metrics_;
  std::optional<ptf::WifiLayers> pending_;
  std::string message_;
  bool failed_ = false;
  std::uint64_t outcomes_ = 0;
  double update_ms_ = 0.0;
};

/// The analytic (or any) volume layers as a layer set the planner takes: key and SSID = the
/// network's name, band from its channel, distance 0 (trusted), origin `origin`.
assets::BakedLayers baked_from_volume_layers(const ptf::WifiLayers& layers, const assets::GeoPoint& origin);

/// Binds `params` to `next` layers (ptf::bind_networks) keeping, by network name, what the user
/// set for `previous` ones (shown or not, colour); analytic networks A/B stay in range.
void rebind_networks(ptf::PtfParams& params, const ptf::WifiLayers& previous, const ptf::WifiLayers& next);

}  // namespace wifixr::app
