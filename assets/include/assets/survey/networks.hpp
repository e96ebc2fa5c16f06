/// @brief Groups survey samples into networks (by SSID, SSID+channel or BSSID) and filters them.
///
/// A *network* is what one baked layer shows. The default key is `ssid+channel` (the paper's
/// "SSID and frequency pair"). Hidden networks (empty SSID) are never lumped together: under
/// the `ssid` and `ssid+channel` keys each hidden BSSID is its own network, keyed "<hidden>
/// aa:bb:...". Within a network every BSSID keeps its own samples: the bake interpolates each
/// access point separately and takes the strongest per cell (design decision, docs/design.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "assets/survey/sample.hpp"
#include "common/result.hpp"

namespace wifixr::assets {

enum class NetworkKey { kSsid, kSsidChannel, kBssid };

/// "ssid", "ssid+channel", "bssid" → key; nullopt otherwise.
std::optional<NetworkKey> parse_network_key(std::string_view text);
std::string_view network_key_name(NetworkKey key);

/// Which networks to keep. Filters apply in this order: SSID globs, band, channels, minimum
/// samples, then top-N by sample count.
struct NetworkFilter {
  std::vector<std::string> ssid_globs;  ///< fnmatch(3) patterns; empty = all. Hidden SSIDs match "".
  std::optional<Band> band;
  std::vector<int> channels;  ///< empty = all
  std::size_t min_samples = 1;
  std::size_t top_n = 0;  ///< 0 = no limit
};

/// One access point (BSSID) of a network and its samples (indices into the sample vector).
struct AccessPointSamples {
  Bssid bssid = 0;
  std::vector<std::uint32_t> samples;
};

struct Network {
  std::string key;  ///< unique: "CampusNet/ch6", "CampusNet", "aa:bb:cc:dd:ee:ff", "<hidden> aa:..."
  std::string ssid;
  Band band = Band::kUnknown;              ///< most common band among the samples
  int channel = 0;                         ///< most common channel (0 unknown)
  Security security = Security::kUnknown;  ///< strongest seen
  std::size_t sample_count = 0;
  std::vector<AccessPointSamples> access_points;  ///< sorted by BSSID
};

struct NetworkSet {
  std::vector<Network> networks;  ///< sorted by sample count (descending), then key
  std::size_t networks_before_filters = 0;
};

/// Removes duplicate samples (same BSSID, time and position): the first is kept with the mean
/// RSSI of the group. Returns the number of samples removed. Order of the rest is preserved.
std::size_t merge_duplicate_samples(std::vector<Sample>& samples);

/// Groups and filters. Does not modify `samples`; networks refer to them by index.
NetworkSet group_networks(const std::vector<Sample>& samples, NetworkKey key, const NetworkFilter& filter);

}  // namespace wifixr::assets
