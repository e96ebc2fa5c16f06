/// @brief What-if changes to a layer set: change a network's channel, disable a network, move an
/// estimated access point, add a virtual one. The result is a new layer set like any other (the
/// metrics, maps and the volume renderer take it as they take baked layers).
///
/// Predicted fields use the survey simulator's deterministic model (survey/propagation.hpp:
/// log-distance path loss + walls + indoor loss, no shadowing). An estimated AP (ap_fit.hpp)
/// transmits P_tx = P1 + FSPL(1 m, f) from `ap_height_above_receiver_m` above the receiver plane.
/// Moving an AP replaces its network's layer by the prediction from all that network's estimated
/// APs (the moved one at its new place); a virtual AP adds a layer "SSID/chN (virtual)".
/// Predicted layers carry distance 0 (they are not extrapolated from samples) and method
/// "what-if-predicted". Channel changes keep the field and relabel the layer.
#pragma once

#include <glm/vec2.hpp>
#include <string>
#include <vector>

#include "assets/analysis/ap_fit.hpp"
#include "assets/bake/layers.hpp"
#include "assets/survey/propagation.hpp"
#include "common/result.hpp"

namespace wifixr::assets {

struct WhatIf {
  enum class Kind { kSetChannel, kDisable, kMoveAp, kAddAp };
  Kind kind = Kind::kSetChannel;
  std::string network;         ///< kSetChannel, kDisable: layer key ("eduroam/ch6")
  int channel = 0;             ///< kSetChannel, kAddAp: new channel (same band for kSetChannel)
  Bssid bssid = 0;             ///< kMoveAp: which estimated AP
  glm::dvec2 position_m{0.0};  ///< kMoveAp, kAddAp: ENU metres
  std::string ssid;            ///< kAddAp
  double tx_power_dbm = 20.0;  ///< kAddAp: effective radiated power
  double height_m = 3.0;       ///< kAddAp: ENU z of the antenna
};

/// Parses one change as typed on the command line:
///   "channel KEY N" | "disable KEY" | "move BSSID EAST,NORTH" | "add SSID CHANNEL EAST,NORTH [POWER_DBM]"
/// (EAST, NORTH in ENU metres). KEY and SSID may be written in double quotes to hold blanks or
/// commas (`channel "Lab, 2nd floor/ch11" 6`; `\"` and `\\` inside). Errors quote the text and
/// say what was expected.
Result<WhatIf> parse_what_if(const std::string& text);

/// `word` as it must be typed in a what-if: as is, or in double quotes (with `"` and `\`
/// escaped) when it is empty or holds blanks, commas, quotes or backslashes. Error messages
/// list network keys this way, so every key they list can be typed back.
std::string quote_what_if_word(const std::string& word);
/// A short human description ("eduroam/ch6 → channel 11").
std::string describe(const WhatIf& change);

/// Centre frequency (MHz) of a 20 MHz channel in a band; 0 when the channel does not exist there.
int channel_frequency_mhz(Band band, int channel);

/// Applies `changes` in order to a copy of `base`. Fails, naming the change, on an unknown
/// network or BSSID, a channel not in the network's band, or a key that would repeat.
Result<BakedLayers> apply_what_if(const BakedLayers& base, const std::vector<ApEstimate>& aps,
                                  const PropagationModel& model, const std::vector<WhatIf>& changes,
                                  double ap_height_above_receiver_m = 2.0, int threads = 2);

}  // namespace wifixr::assets
