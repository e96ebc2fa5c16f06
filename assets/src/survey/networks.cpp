// @brief Network grouping, duplicate merging and filters.
#include "assets/survey/networks.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <map>
#include <tuple>
#include <unordered_map>

namespace wifixr::assets {

std::optional<NetworkKey> parse_network_key(std::string_view t) {
  if (t == "ssid") return NetworkKey::kSsid;
  if (t == "ssid+channel") return NetworkKey::kSsidChannel;
  if (t == "bssid") return NetworkKey::kBssid;
  return std::nullopt;
}

std::string_view network_key_name(NetworkKey key) {
  switch (key) {
    case NetworkKey::kSsid:
      return "ssid";
    case NetworkKey::kSsidChannel:
      return "ssid+channel";
    case NetworkKey::kBssid:
      break;
  }
  return "bssid";
}

std::size_t merge_duplicate_samples(std::vector<Sample>& samples) {
  struct Acc {
    std::size_t first;
    double sum;
    int n;
  };
  // Key on exact bit patterns: duplicates are repeated log lines, not nearby fixes.
  using Key = std::tuple<Bssid, std::int64_t, double, double>;
  std::map<Key, Acc> groups;
  std::vector<bool> drop(samples.size(), false);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Sample& s = samples[i];
    if (!s.time_known) continue;  // without a time, equal positions are not evidence of a repeat
    auto [it, inserted] =
        groups.try_emplace(Key{s.bssid, s.time_unix_s, s.lat_deg, s.lon_deg}, Acc{i, s.rssi_dbm, 1});
    if (!inserted) {
      it->second.sum += s.rssi_dbm;
      ++it->second.n;
      drop[i] = true;
    }
  }
  for (const auto& [k, a] : groups) {
    if (a.n > 1) samples[a.first].rssi_dbm = a.sum / a.n;
  }
  std::size_t removed = 0, out = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (drop[i]) {
      ++removed;
      continue;
    }
    if (out != i) samples[out] = std::move(samples[i]);
    ++out;
  }
  samples.resize(out);
  return removed;
}

NetworkSet group_networks(const std::vector<Sample>& samples, NetworkKey key, const NetworkFilter& filter) {
  std::unordered_map<std::string, std::size_t> index;
  std::vector<Network> nets;
  std::vector<std::map<Bssid, std::vector<std::uint32_t>>> aps;
  std::vector<std::map<int, std::size_t>> channel_votes;
  std::vector<std::map<Band, std::size_t>> band_votes;
  for (std::uint32_t i = 0; i < samples.size(); ++i) {
    const Sample& s = samples[i];
    std::string k;
    if (key == NetworkKey::kBssid) {
      k = format_bssid(s.bssid);
    } else if (s.ssid.empty()) {
      k = "<hidden> " + format_bssid(s.bssid);
    } else {
      k = s.ssid;
    }
    if (key == NetworkKey::kSsidChannel) k += "/ch" + std::to_string(s.channel);
    auto [it, inserted] = index.try_emplace(k, nets.size());
    if (inserted) {
      Network n;
      n.key = k;
      n.ssid = s.ssid;
      nets.push_back(std::move(n));
      aps.emplace_back();
      channel_votes.emplace_back();
      band_votes.emplace_back();
    }
    const std::size_t ni = it->second;
    Network& n = nets[ni];
    ++n.sample_count;
    n.security = std::max(n.security, s.security);
    aps[ni][s.bssid].push_back(i);
    ++channel_votes[ni][s.channel];
    ++band_votes[ni][s.band];
  }
  for (std::size_t ni = 0; ni < nets.size(); ++ni) {
    for (auto& [b, idx] : aps[ni]) nets[ni].access_points.push_back({b, std::move(idx)});
    auto best = [](const auto& votes) {
      return std::max_element(votes.begin(), votes.end(),
                              [](auto& a, auto& b) { return a.second < b.second; })
          ->first;
    };
    nets[ni].channel = best(channel_votes[ni]);
    nets[ni].band = best(band_votes[ni]);
  }

  NetworkSet out;
  out.networks_before_filters = nets.size();
  for (auto& n : nets) {
    if (!filter.ssid_globs.empty()) {
      bool match = false;
      for (const auto& g : filter.ssid_globs) match = match || fnmatch(g.c_str(), n.ssid.c_str(), 0) == 0;
      if (!match) continue;
    }
    if (filter.band && n.band != *filter.band) continue;
    if (!filter.channels.empty() &&
        std::find(filter.channels.begin(), filter.channels.end(), n.channel) == filter.channels.end()) {
      continue;
    }
    if (n.sample_count < filter.min_samples) continue;
    out.networks.push_back(std::move(n));
  }
  std::sort(out.networks.begin(), out.networks.end(), [](const Network& a, const Network& b) {
    return a.sample_count != b.sample_count ? a.sample_count > b.sample_count : a.key < b.key;
  });
  if (filter.top_n > 0 && out.networks.size() > filter.top_n) out.networks.resize(filter.top_n);
  return out;
}

}  // namespace wifixr::assets
