// @brief Radio facts: frequency ↔ channel ↔ band, AuthMode → security class, MAC formatting.
#include "assets/survey/sample.hpp"

#include <algorithm>
#include <array>
#include <cctype>

namespace wifixr::assets {

std::string_view band_name(Band band) {
  switch (band) {
    case Band::k2g4:
      return "2.4GHz";
    case Band::k5g:
      return "5GHz";
    case Band::k6g:
      return "6GHz";
    case Band::kUnknown:
      break;
  }
  return "unknown";
}

std::optional<Band> parse_band(std::string_view text) {
  std::string t;
  for (char c : text) t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (t.size() > 3 && t.substr(t.size() - 3) == "ghz") t.resize(t.size() - 3);
  if (t == "2.4" || t == "2") return Band::k2g4;
  if (t == "5") return Band::k5g;
  if (t == "6") return Band::k6g;
  return std::nullopt;
}

std::optional<ChannelInfo> channel_from_frequency(int f) {
  if (f == 2484) return ChannelInfo{14, Band::k2g4};
  if (f >= 2412 && f <= 2472 && (f - 2407) % 5 == 0) return ChannelInfo{(f - 2407) / 5, Band::k2g4};
  if (f >= 5160 && f <= 5885 && f % 5 == 0) return ChannelInfo{(f - 5000) / 5, Band::k5g};
  if (f == 5935) return ChannelInfo{2, Band::k6g};
  if (f >= 5955 && f <= 7115 && (f - 5950) % 5 == 0) return ChannelInfo{(f - 5950) / 5, Band::k6g};
  return std::nullopt;
}

Band band_from_channel(int channel) {
  if (channel >= 1 && channel <= 14) return Band::k2g4;
  if (channel >= 32 && channel <= 177) return Band::k5g;
  return Band::kUnknown;
}

Security security_from_authmode(std::string_view auth) {
  if (auth.empty()) return Security::kUnknown;
  std::string up;
  for (char c : auth) up += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  auto has = [&](std::string_view s) { return up.find(s) != std::string::npos; };
  if (has("WPA3") || has("SAE")) return Security::kWpa3;
  if (has("WPA2") || has("RSN")) return Security::kWpa2;
  if (has("WPA")) return Security::kWpa;
  if (has("WEP")) return Security::kWep;
  if (has("OWE")) return Security::kOwe;
  return Security::kOpen;
}

std::string_view security_name(Security s) {
  switch (s) {
    case Security::kOpen:
      return "open";
    case Security::kOwe:
      return "OWE";
    case Security::kWep:
      return "WEP";
    case Security::kWpa:
      return "WPA";
    case Security::kWpa2:
      return "WPA2";
    case Security::kWpa3:
      return "WPA3";
    case Security::kUnknown:
      break;
  }
  return "unknown";
}

std::string format_bssid(Bssid bssid) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out(17, ':');
  for (int i = 0; i < 6; ++i) {
    const auto octet = static_cast<unsigned>((bssid >> (8 * (5 - i))) & 0xFF);
    out[static_cast<std::size_t>(3 * i)] = kHex[octet >> 4];
    out[static_cast<std::size_t>(3 * i + 1)] = kHex[octet & 0xF];
  }
  return out;
}

}  // namespace wifixr::assets
