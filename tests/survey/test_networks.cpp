// @brief Network grouping by key, hidden SSIDs, filters, top-N and duplicate merging.
#include <gtest/gtest.h>

#include "assets/survey/networks.hpp"

using namespace wifixr::assets;

namespace {

Sample make(const char* ssid, Bssid bssid, int channel, double rssi, std::int64_t t = 1600000000,
            double lat = 38.98) {
  Sample s;
  s.ssid = ssid;
  s.bssid = bssid;
  s.channel = channel;
  s.band = band_from_channel(channel);
  s.rssi_dbm = rssi;
  s.time_unix_s = t;
  s.time_known = true;
  s.lat_deg = lat;
  s.lon_deg = -76.94;
  return s;
}

std::vector<Sample> campus() {
  std::vector<Sample> v;
  for (int i = 0; i < 5; ++i) v.push_back(make("eduroam", 0x01, 1, -50, 1600000000 + i));
  for (int i = 0; i < 3; ++i) v.push_back(make("eduroam", 0x02, 1, -60, 1600000000 + i));
  for (int i = 0; i < 4; ++i) v.push_back(make("eduroam", 0x03, 6, -70, 1600000000 + i));
  for (int i = 0; i < 2; ++i) v.push_back(make("eduroam-5g", 0x04, 36, -65, 1600000000 + i));
  v.push_back(make("", 0x05, 11, -80));
  v.push_back(make("", 0x06, 11, -81));
  v.push_back(make("guest", 0x07, 11, -75));
  return v;
}

const Network* find(const NetworkSet& s, const std::string& key) {
  for (const auto& n : s.networks) {
    if (n.key == key) return &n;
  }
  return nullptr;
}

}  // namespace

TEST(Networks, SsidChannelIsTheDefaultPairing) {
  const auto samples = campus();
  const auto set = group_networks(samples, NetworkKey::kSsidChannel, {});
  EXPECT_EQ(set.networks.size(), 6u);
  const Network* ch1 = find(set, "eduroam/ch1");
  ASSERT_NE(ch1, nullptr);
  EXPECT_EQ(ch1->sample_count, 8u);
  ASSERT_EQ(ch1->access_points.size(), 2u);
  EXPECT_EQ(ch1->access_points[0].bssid, 0x01u);
  EXPECT_EQ(ch1->access_points[0].samples.size(), 5u);
  EXPECT_EQ(ch1->band, Band::k2g4);
  EXPECT_EQ(set.networks.front().key, "eduroam/ch1");  // most samples first
  ASSERT_NE(find(set, "<hidden> 00:00:00:00:00:05/ch11"), nullptr);
  ASSERT_NE(find(set, "<hidden> 00:00:00:00:00:06/ch11"), nullptr);
}

TEST(Networks, SsidAndBssidKeys) {
  const auto samples = campus();
  const auto by_ssid = group_networks(samples, NetworkKey::kSsid, {});
  EXPECT_EQ(by_ssid.networks.size(), 5u);
  const Network* edu = find(by_ssid, "eduroam");
  ASSERT_NE(edu, nullptr);
  EXPECT_EQ(edu->sample_count, 12u);
  EXPECT_EQ(edu->access_points.size(), 3u);
  EXPECT_EQ(edu->channel, 1);  // majority channel
  const auto by_bssid = group_networks(samples, NetworkKey::kBssid, {});
  EXPECT_EQ(by_bssid.networks.size(), 7u);
  EXPECT_NE(find(by_bssid, "00:00:00:00:00:03"), nullptr);
}

TEST(Networks, Filters) {
  const auto samples = campus();
  NetworkFilter glob;
  glob.ssid_globs = {"edu*"};
  EXPECT_EQ(group_networks(samples, NetworkKey::kSsidChannel, glob).networks.size(), 3u);
  NetworkFilter band;
  band.band = Band::k5g;
  auto five = group_networks(samples, NetworkKey::kSsidChannel, band);
  ASSERT_EQ(five.networks.size(), 1u);
  EXPECT_EQ(five.networks[0].key, "eduroam-5g/ch36");
  NetworkFilter channels;
  channels.channels = {11};
  EXPECT_EQ(group_networks(samples, NetworkKey::kSsidChannel, channels).networks.size(), 3u);
  NetworkFilter min;
  min.min_samples = 3;
  EXPECT_EQ(group_networks(samples, NetworkKey::kSsidChannel, min).networks.size(), 2u);
  NetworkFilter top;
  top.top_n = 2;
  auto t = group_networks(samples, NetworkKey::kSsidChannel, top);
  ASSERT_EQ(t.networks.size(), 2u);
  EXPECT_EQ(t.networks[1].key, "eduroam/ch6");
  EXPECT_EQ(t.networks_before_filters, 6u);
  NetworkFilter none;
  none.ssid_globs = {"nothing-matches"};
  EXPECT_TRUE(group_networks(samples, NetworkKey::kSsidChannel, none).networks.empty());
}

TEST(Networks, DuplicatesAreMergedWithMeanRssi) {
  std::vector<Sample> v = {make("a", 1, 1, -50), make("a", 1, 1, -60), make("a", 1, 1, -70, 1600000001),
                           make("a", 2, 1, -40), make("a", 1, 1, -55, 1600000000, 38.99)};
  EXPECT_EQ(merge_duplicate_samples(v), 1u);
  ASSERT_EQ(v.size(), 4u);
  EXPECT_DOUBLE_EQ(v[0].rssi_dbm, -55.0);
  EXPECT_DOUBLE_EQ(v[1].rssi_dbm, -70.0);
  EXPECT_DOUBLE_EQ(v[2].rssi_dbm, -40.0);
}
