/// @brief One WiFi observation (a survey sample) and the radio facts derived from it.
///
/// Values are as the receiver logged them: geodetic WGS84 position (degrees, metres), RSSI in
/// dBm, time in Unix seconds UTC. Positions are converted to the local ENU frame only when the
/// samples are grouped and baked (survey/networks.hpp, bake/).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace wifixr::assets {

/// WiFi band derived from frequency (preferred) or channel number.
enum class Band : std::uint8_t { kUnknown = 0, k2g4 = 1, k5g = 2, k6g = 3 };

/// "2.4GHz", "5GHz", "6GHz" or "unknown".
std::string_view band_name(Band band);
/// Parses "2.4", "2.4GHz", "5", "5GHz", "6", "6GHz" (case-insensitive); nullopt otherwise.
std::optional<Band> parse_band(std::string_view text);

/// Channel and band of a WiFi centre frequency in MHz (IEEE 802.11: 2412 + 5(ch−1) and 2484
/// for ch 14; 5000 + 5ch for 5 GHz; 5950 + 5ch for 6 GHz, plus 5935 = ch 2). nullopt when the
/// frequency is not a WiFi channel centre.
struct ChannelInfo {
  int channel = 0;
  Band band = Band::kUnknown;
};
std::optional<ChannelInfo> channel_from_frequency(int frequency_mhz);
/// Band of a bare channel number when no frequency is known: 1–14 → 2.4 GHz, 32–177 → 5 GHz,
/// anything else unknown (6 GHz channel numbers overlap the others and need the frequency).
Band band_from_channel(int channel);

/// Coarse security class, ordered weakest to strongest.
enum class Security : std::uint8_t { kUnknown = 0, kOpen, kOwe, kWep, kWpa, kWpa2, kWpa3 };

/// Security class from a WiGLE AuthMode string such as "[WPA2-PSK-CCMP][ESS]": the strongest
/// scheme named wins (WPA3/SAE, WPA2/RSN, WPA, WEP, OWE); kOpen when none is named (e.g.
/// "[ESS]" or "[]"); kUnknown when the field is empty or absent.
Security security_from_authmode(std::string_view auth_mode);
/// "WPA3", "WPA2", "WPA", "WEP", "OWE", "open", "unknown".
std::string_view security_name(Security security);

/// A 48-bit MAC address packed in the low bits (first octet most significant).
using Bssid = std::uint64_t;
/// "aa:bb:cc:dd:ee:ff" (lower case).
std::string format_bssid(Bssid bssid);

/// One kept WiFi sample (112 bytes; SSIDs up to 15 bytes need no heap).
struct Sample {
  Bssid bssid = 0;
  std::string ssid;              ///< decoded bytes (Kismet octal escapes resolved); empty = hidden
  std::int64_t time_unix_s = 0;  ///< FirstSeen as Unix seconds UTC; 0 when unknown (see time_known)
  double rssi_dbm = 0.0;
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double altitude_m = 0.0;       ///< as logged (usually above sea level); 0 when absent
  double accuracy_m = -1.0;      ///< GPS accuracy radius as logged; < 0 when absent
  int channel = 0;               ///< 0 when unknown
  int frequency_mhz = 0;         ///< 0 when unknown
  std::uint32_t file_index = 0;  ///< which input file (index into the reader's file list)
  std::uint32_t line = 0;        ///< 1-based line in that file
  Security security = Security::kUnknown;
  Band band = Band::kUnknown;
  bool time_known = false;  ///< false for empty or pre-2000 (e.g. 1970) timestamps
};

}  // namespace wifixr::assets
