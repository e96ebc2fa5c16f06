// @brief What-if: relabel, drop, or re-predict layers with the simulator's propagation model.
#include "assets/analysis/what_if.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <sstream>

#include "assets/bake/grid.hpp"
#include "assets/survey/wigle_reader.hpp"
#include "common/parallel_for.hpp"
#include "common/parse.hpp"

namespace wifixr::assets {

namespace {

std::string key_of(const std::string& ssid, int channel) {
  return ssid + "/ch" + std::to_string(channel);
}

bool parse_en(const std::string& s, glm::dvec2& out) {
  const auto comma = s.find(',');
  if (comma == std::string::npos) return false;
  const auto x = parse_number<double>(std::string_view(s).substr(0, comma));
  const auto y = parse_number<double>(std::string_view(s).substr(comma + 1));
  if (!x || !y) return false;
  out = {*x, *y};
  return true;
}

// Words separated by blanks; a word in double quotes may hold blanks, commas and `\"` / `\\`
// (network keys such as `Lab, 2nd floor/ch11`). nullopt for a quote that never closes.
std::optional<std::vector<std::string>> split_words(const std::string& text) {
  std::vector<std::string> w;
  std::size_t i = 0;
  while (i < text.size()) {
    if (std::isspace(static_cast<unsigned char>(text[i]))) {
      ++i;
      continue;
    }
    std::string word;
    if (text[i] == '"') {
      bool closed = false;
      for (++i; i < text.size(); ++i) {
        if (text[i] == '\\' && i + 1 < text.size() && (text[i + 1] == '"' || text[i + 1] == '\\')) {
          word += text[++i];
        } else if (text[i] == '"') {
          closed = true;
          ++i;
          break;
        } else {
          word += text[i];
        }
      }
      if (!closed) return std::nullopt;
    } else {
      while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) word += text[i++];
    }
    w.push_back(std::move(word));
  }
  return w;
}

bool parse_int(const std::string& s, int& out) {
  const auto v = parse_number<int>(s);
  if (v) out = *v;
  return v.ok();
}

// Fills layer `l` of `L` with the strongest prediction of `txs`.
void predict_into(BakedLayers& L, std::size_t l, const std::vector<Transmitter>& txs,
                  const PropagationModel& model, int threads) {
  const GridSpec& g = L.grid;
  const std::size_t n = g.count();
  float* v = L.values_dbm.data() + l * n;
  parallel_for(static_cast<std::size_t>(g.ny), threads, [&](std::size_t j0, std::size_t j1) {
    for (std::size_t j = j0; j < j1; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        double best = -1e9;
        for (const auto& t : txs)
          best = std::max(best, model.rssi_dbm(t, g.x_m(i), g.y_m(static_cast<int>(j))));
        v[g.index(i, static_cast<int>(j))] =
            static_cast<float>(std::clamp<double>(best, L.clamp_min_dbm, L.clamp_max_dbm));
      }
    }
  });
  std::fill(L.distance_m.begin() + static_cast<std::ptrdiff_t>(l * n),
            L.distance_m.begin() + static_cast<std::ptrdiff_t>((l + 1) * n), 0.0f);
  const auto [lo, hi] = std::minmax_element(v, v + n);
  L.layers[l].min_dbm = *lo;
  L.layers[l].max_dbm = *hi;
  L.layers[l].method = "what-if-predicted";
  L.layers[l].smoothing_m2 = 0.0;
}

}  // namespace

std::string quote_what_if_word(const std::string& word) {
  const bool plain = !word.empty() && word.find_first_of(" \t\n\r\v\f\",\\") == std::string::npos;
  if (plain) return word;
  std::string out = "\"";
  for (char c : word) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

int channel_frequency_mhz(Band band, int c) {
  switch (band) {
    case Band::k2g4:
      return c == 14 ? 2484 : (c >= 1 && c <= 13 ? 2407 + 5 * c : 0);
    case Band::k5g:  // 20 MHz primary channels: 36–64 and 100–144 by 4, 149–177 by 4
      return ((c >= 36 && c <= 64 && c % 4 == 0) || (c >= 100 && c <= 144 && c % 4 == 0) ||
              (c >= 149 && c <= 177 && c % 4 == 1))
                 ? 5000 + 5 * c
                 : 0;
    case Band::k6g:
      return c >= 1 && c <= 233 && c % 4 == 1 ? 5950 + 5 * c : 0;
    default:
      return 0;
  }
}

Result<WhatIf> parse_what_if(const std::string& text) {
  const std::string where = "what-if '" + text + "'";
  auto words = split_words(text);
  if (!words) return fail(where, "a double quote is never closed");
  const std::vector<std::string>& w = *words;
  const char* usage =
      "expected 'channel KEY N', 'disable KEY', 'move BSSID EAST,NORTH' or 'add SSID CHANNEL EAST,NORTH "
      "[POWER_DBM]'";
  if (w.empty()) return fail(where, usage);
  WhatIf c;
  if (w[0] == "channel" && w.size() == 3) {
    c.kind = WhatIf::Kind::kSetChannel;
    c.network = w[1];
    if (!parse_int(w[2], c.channel)) return fail(where, "channel must be a whole number, got '" + w[2] + "'");
  } else if (w[0] == "disable" && w.size() == 2) {
    c.kind = WhatIf::Kind::kDisable;
    c.network = w[1];
  } else if (w[0] == "move" && w.size() == 3) {
    c.kind = WhatIf::Kind::kMoveAp;
    auto b = parse_bssid(w[1]);
    if (!b) return fail(where, "expected a BSSID such as 02:a1:b2:00:00:01, got '" + w[1] + "'");
    c.bssid = *b;
    if (!parse_en(w[2], c.position_m))
      return fail(where, "expected EAST,NORTH in metres, got '" + w[2] + "'");
  } else if (w[0] == "add" && (w.size() == 4 || w.size() == 5)) {
    c.kind = WhatIf::Kind::kAddAp;
    c.ssid = w[1];
    if (!parse_int(w[2], c.channel)) return fail(where, "channel must be a whole number, got '" + w[2] + "'");
    if (!parse_en(w[3], c.position_m))
      return fail(where, "expected EAST,NORTH in metres, got '" + w[3] + "'");
    if (w.size() == 5) {
      const auto power = parse_number<double>(w[4]);
      if (!power || !(*power >= -10 && *power <= 40)) {
        return fail(where, "power must be a number of dBm in [-10, 40], got '" + w[4] + "'");
      }
      c.tx_power_dbm = *power;
    }
  } else {
    return fail(where, usage);
  }
  return c;
}

std::string describe(const WhatIf& c) {
  char pos[64];
  std::snprintf(pos, sizeof pos, "(%.0f E, %.0f N)", c.position_m.x, c.position_m.y);
  switch (c.kind) {
    case WhatIf::Kind::kSetChannel:
      return c.network + " to channel " + std::to_string(c.channel);
    case WhatIf::Kind::kDisable:
      return c.network + " disabled";
    case WhatIf::Kind::kMoveAp:
      return "AP " + format_bssid(c.bssid) + " moved to " + pos;
    case WhatIf::Kind::kAddAp:
      return "virtual AP '" + c.ssid + "' on channel " + std::to_string(c.channel) + " at " + pos;
  }
  return "?";
}

Result<BakedLayers> apply_what_if(const BakedLayers& base, const std::vector<ApEstimate>& aps,
                                  const PropagationModel& model, const std::vector<WhatIf>& changes,
                                  double ap_h, int threads) {
  BakedLayers L = base;
  if (L.distance_m.size() != L.values_dbm.size()) L.distance_m.assign(L.values_dbm.size(), 0.0f);
  const std::size_t n = L.grid.count();
  auto find_layer = [&](const std::string& key) -> std::ptrdiff_t {
    for (std::size_t l = 0; l < L.layers.size(); ++l)
      if (L.layers[l].key == key) return static_cast<std::ptrdiff_t>(l);
    return -1;
  };
  auto known = [&] {
    std::string s;
    for (const auto& li : L.layers) s += (s.empty() ? "" : ", ") + quote_what_if_word(li.key);
    return s.empty() ? std::string("none") : s;
  };
  auto has_key = [&](const std::string& key) { return find_layer(key) >= 0; };
  auto transmitter = [&](const ApEstimate& a, glm::dvec2 at) {
    const double f = a.frequency_mhz > 0 ? a.frequency_mhz : channel_frequency_mhz(a.band, a.channel);
    return Transmitter{{at.x, at.y, model.params().receiver_height_m + ap_h},
                       a.p1m_dbm + 20.0 * std::log10(f) - 27.55,
                       static_cast<int>(f)};
  };
  for (const WhatIf& c : changes) {
    const std::string where = "what-if (" + describe(c) + ")";
    switch (c.kind) {
      case WhatIf::Kind::kSetChannel: {
        const auto l = find_layer(c.network);
        if (l < 0) return fail(where, "unknown network '" + c.network + "' (known: " + known() + ")");
        LayerInfo& li = L.layers[static_cast<std::size_t>(l)];
        if (channel_frequency_mhz(li.band, c.channel) == 0)
          return fail(where, "channel " + std::to_string(c.channel) + " is not a " +
                                 std::string(band_name(li.band)) + " channel");
        const std::string key = key_of(li.ssid, c.channel);
        if (key != li.key && has_key(key)) return fail(where, "a network '" + key + "' already exists");
        li.channel = c.channel;
        li.key = key;
        break;
      }
      case WhatIf::Kind::kDisable: {
        const auto l = find_layer(c.network);
        if (l < 0) return fail(where, "unknown network '" + c.network + "' (known: " + known() + ")");
        const auto b = static_cast<std::ptrdiff_t>(static_cast<std::size_t>(l) * n);
        L.values_dbm.erase(L.values_dbm.begin() + b,
                           L.values_dbm.begin() + b + static_cast<std::ptrdiff_t>(n));
        L.distance_m.erase(L.distance_m.begin() + b,
                           L.distance_m.begin() + b + static_cast<std::ptrdiff_t>(n));
        L.layers.erase(L.layers.begin() + l);
        break;
      }
      case WhatIf::Kind::kMoveAp: {
        auto ap =
            std::find_if(aps.begin(), aps.end(), [&](const ApEstimate& a) { return a.bssid == c.bssid; });
        if (ap == aps.end())
          return fail(where, "no access-point estimate for BSSID " + format_bssid(c.bssid));
        std::ptrdiff_t l = -1;
        for (std::size_t k = 0; k < L.layers.size() && l < 0; ++k) {
          const auto& b = L.layers[k].bssids;
          if (std::find(b.begin(), b.end(), c.bssid) != b.end()) l = static_cast<std::ptrdiff_t>(k);
        }
        if (l < 0) return fail(where, "BSSID " + format_bssid(c.bssid) + " belongs to no layer");
        std::vector<Transmitter> txs;
        for (Bssid b : L.layers[static_cast<std::size_t>(l)].bssids) {
          auto e = std::find_if(aps.begin(), aps.end(), [&](const ApEstimate& a) { return a.bssid == b; });
          if (e == aps.end()) continue;
          txs.push_back(transmitter(*e, b == c.bssid ? c.position_m : e->position_m));
        }
        predict_into(L, static_cast<std::size_t>(l), txs, model, threads);
        break;
      }
      case WhatIf::Kind::kAddAp: {
        const auto [band, freq] = [&]() -> std::pair<Band, int> {
          for (Band b : {Band::k2g4, Band::k5g})
            if (int f = channel_frequency_mhz(b, c.channel)) return {b, f};
          return {Band::kUnknown, 0};
        }();
        if (freq == 0)
          return fail(where, "channel " + std::to_string(c.channel) + " is not a 2.4 or 5 GHz channel");
        LayerInfo li;
        li.ssid = c.ssid;
        li.channel = c.channel;
        li.band = band;
        li.key = key_of(c.ssid, c.channel) + " (virtual)";
        if (has_key(li.key)) return fail(where, "a network '" + li.key + "' already exists");
        L.layers.push_back(li);
        L.values_dbm.resize(L.values_dbm.size() + n);
        L.distance_m.resize(L.distance_m.size() + n);
        predict_into(L, L.layers.size() - 1,
                     {Transmitter{{c.position_m.x, c.position_m.y, c.height_m}, c.tx_power_dbm, freq}}, model,
                     threads);
        break;
      }
    }
  }
  return L;
}

}  // namespace wifixr::assets
