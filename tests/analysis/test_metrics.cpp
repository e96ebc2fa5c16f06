// @brief Metrics on analytic layers with exact answers: a coverage disc, two same-channel discs
// (a lens of overlap), channel changes that keep or remove it, regions, and bad requirements.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "assets/analysis/metrics.hpp"
#include "assets/analysis/report.hpp"
#include "assets/analysis/what_if.hpp"
#include "assets/bake/grid.hpp"

using namespace wifixr::assets;

namespace {

constexpr double kPi = std::numbers::pi;

// A layer whose RSSI falls linearly with distance from `centre`: exactly `at_radius_dbm` at
// distance `radius_m`, 1 dB per metre.
void add_disc(BakedLayers& L, const std::string& ssid, int channel, glm::dvec2 centre, double radius_m,
              double at_radius_dbm) {
  LayerInfo li;
  li.ssid = ssid;
  li.channel = channel;
  li.band = channel <= 14 ? Band::k2g4 : Band::k5g;
  li.key = ssid + "/ch" + std::to_string(channel);
  L.layers.push_back(li);
  const GridSpec& g = L.grid;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const double d = std::hypot(g.x_m(i) - centre.x, g.y_m(j) - centre.y);
      L.values_dbm.push_back(static_cast<float>(std::clamp(at_radius_dbm + (radius_m - d), -120.0, 0.0)));
      L.distance_m.push_back(0.0f);
    }
}

BakedLayers empty_grid(double half_m = 150.0, double cell_m = 0.5) {
  BakedLayers L;
  L.origin = {38.9869, -76.9426, 0.0};
  L.grid = grid_covering(-half_m, -half_m, half_m, half_m, cell_m);
  return L;
}

RegionMask everything(const BakedLayers& L) {
  RegionMask r;
  r.inside.assign(L.grid.count(), 1);
  r.cells = L.grid.count();
  return r;
}

double lens_area(double r, double d) {
  return 2 * r * r * std::acos(d / (2 * r)) - 0.5 * d * std::sqrt(4 * r * r - d * d);
}

const PropagationModel kNoWalls({}, {});

}  // namespace

TEST(Metrics, CoverageDiscHasAreaPiR2AndTheRestIsOneHole) {
  BakedLayers L = empty_grid();
  add_disc(L, "net", 6, {10.0, -20.0}, 50.0, -67.0);
  const Requirements req;  // covered at -67 dBm
  const Metrics m = compute_metrics(L, req, everything(L));
  const double disc = kPi * 50.0 * 50.0;
  ASSERT_EQ(m.networks.size(), 1u);
  // Grid discretisation: the disc's edge cells are whole-or-nothing; 0.5 m cells → < 1 %.
  EXPECT_NEAR(m.networks[0].covered_area_m2, disc, 0.01 * disc);
  EXPECT_NEAR(m.networks[0].covered_share, disc / m.region_area_m2, 0.001);
  EXPECT_NEAR(m.networks[0].largest_hole_area_m2, m.region_area_m2 - disc, 0.01 * disc);
  EXPECT_NEAR(m.dead_zone_area_m2, m.region_area_m2 - disc, 0.01 * disc);
  EXPECT_NEAR(m.largest_dead_zone_area_m2, m.dead_zone_area_m2, 1e-6);
  EXPECT_EQ(m.channels.size(), 1u);
  EXPECT_EQ(m.channels[0].overlap_area_m2, 0.0) << "one network cannot contend with itself";
  EXPECT_EQ(m.untrusted_area_m2, 0.0);
}

TEST(Metrics, SnrRequirementRaisesTheThreshold) {
  BakedLayers L = empty_grid();
  add_disc(L, "net", 6, {0.0, 0.0}, 50.0, -67.0);
  Requirements req;
  req.noise_floor_dbm = -85.0;  // SNR 25 dB → needs -60 dBm: 7 dB stronger → radius 43 m
  EXPECT_EQ(req.covered_dbm(), -60.0);
  const Metrics m = compute_metrics(L, req, everything(L));
  EXPECT_NEAR(m.networks[0].covered_area_m2, kPi * 43.0 * 43.0, 0.01 * kPi * 43.0 * 43.0);
}

TEST(Metrics, TwoSameChannelDiscsOverlapInALens) {
  BakedLayers L = empty_grid();
  // Audible (≥ -85 dBm) within 60 m of each centre; centres 70 m apart.
  add_disc(L, "a", 1, {-35.0, 0.0}, 60.0, -85.0);
  add_disc(L, "b", 1, {35.0, 0.0}, 60.0, -85.0);
  const Requirements req;
  const Metrics m = compute_metrics(L, req, everything(L));
  ASSERT_EQ(m.channels.size(), 1u);
  const double lens = lens_area(60.0, 70.0);
  EXPECT_NEAR(m.channels[0].overlap_area_m2, lens, 0.015 * lens);
  EXPECT_EQ(m.channels[0].worst_count, 2);
  EXPECT_EQ(m.channels[0].over_target_area_m2, 0.0) << "two APs per channel is within the default target";
  // Strongest network: the west half is a's, the east half b's.
  const GridSpec& g = L.grid;
  EXPECT_EQ(m.strongest[g.index(g.nx / 4, g.ny / 2)], 0);
  EXPECT_EQ(m.strongest[g.index(3 * g.nx / 4, g.ny / 2)], 1);
  EXPECT_EQ(m.overlap[g.index(g.nx / 2, g.ny / 2)], 2);
}

TEST(WhatIf, ChannelChangeRemovesOrKeepsTheOverlapAsThe24GHzPlanSays) {
  BakedLayers L = empty_grid();
  add_disc(L, "a", 1, {-35.0, 0.0}, 60.0, -85.0);
  add_disc(L, "b", 1, {35.0, 0.0}, 60.0, -85.0);
  const Requirements req;
  const double lens = lens_area(60.0, 70.0);
  auto channel = [&](int c) {
    WhatIf w;
    w.kind = WhatIf::Kind::kSetChannel;
    w.network = "b/ch1";
    w.channel = c;
    auto changed = apply_what_if(L, {}, kNoWalls, {w});
    EXPECT_TRUE(changed.ok()) << changed.error().message();
    return compute_metrics(*changed, req, everything(*changed));
  };
  for (int c : {6, 11}) {  // 25 MHz or more apart: no overlap left
    const Metrics m = channel(c);
    double total = 0;
    for (const auto& ch : m.channels) total += ch.overlap_area_m2;
    EXPECT_EQ(total, 0.0) << "channel " << c;
    EXPECT_EQ(m.channels.size(), 2u);
  }
  {  // channel 4 still overlaps channel 1 (15 MHz apart): the lens shows on both channels
    const Metrics m = channel(4);
    ASSERT_EQ(m.channels.size(), 2u);
    for (const auto& ch : m.channels)
      EXPECT_NEAR(ch.overlap_area_m2, lens, 0.015 * lens) << "ch" << ch.channel;
  }
  // Coverage does not change with the channel.
  const Metrics before = compute_metrics(L, req, everything(L)), after = channel(11);
  EXPECT_EQ(before.networks[1].covered_area_m2, after.networks[1].covered_area_m2);
  EXPECT_EQ(after.networks[1].key, "b/ch11");
}

TEST(WhatIf, DisablingANetworkLeavesItsCoverageDead) {
  BakedLayers L = empty_grid();
  add_disc(L, "a", 1, {-35.0, 0.0}, 30.0, -67.0);
  add_disc(L, "b", 6, {35.0, 0.0}, 30.0, -67.0);
  WhatIf w;
  w.kind = WhatIf::Kind::kDisable;
  w.network = "a/ch1";
  auto changed = apply_what_if(L, {}, kNoWalls, {w});
  ASSERT_TRUE(changed.ok());
  ASSERT_EQ(changed->layers.size(), 1u);
  const Requirements req;
  const Metrics before = compute_metrics(L, req, everything(L)),
                after = compute_metrics(*changed, req, everything(*changed));
  EXPECT_NEAR(after.dead_zone_area_m2 - before.dead_zone_area_m2, kPi * 900.0, 0.02 * kPi * 900.0);
}

TEST(WhatIf, VirtualApMatchesThePropagationModelAndWallsCutIt) {
  BakedLayers L = empty_grid(100.0, 1.0);
  add_disc(L, "a", 1, {0.0, 0.0}, 10.0, -67.0);
  const PropagationModel walls({{{{20.0, -50.0}, {30.0, -50.0}, {30.0, 50.0}, {20.0, 50.0}}, 10.0}}, {});
  auto w = parse_what_if("add Virtual 11 0,0 20");
  ASSERT_TRUE(w.ok()) << w.error().message();
  auto changed = apply_what_if(L, {}, walls, {*w});
  ASSERT_TRUE(changed.ok()) << changed.error().message();
  ASSERT_EQ(changed->layers.size(), 2u);
  EXPECT_EQ(changed->layers[1].key, "Virtual/ch11 (virtual)");
  const GridSpec& g = L.grid;
  const float* v = changed->values(1);
  const Transmitter tx{{0.0, 0.0, w->height_m}, 20.0, 2462};
  const int i_west = static_cast<int>(std::lround((-40.0 - g.x0_m) / g.cell_m)),
            j0 = static_cast<int>(std::lround((0.0 - g.y0_m) / g.cell_m));
  const int i_east = static_cast<int>(std::lround((40.0 - g.x0_m) / g.cell_m));
  EXPECT_NEAR(v[g.index(i_west, j0)], walls.rssi_dbm(tx, g.x_m(i_west), g.y_m(j0)), 1e-3);
  // Same distance east and west, but two walls (5 dB each at 2.4 GHz) and 10 m indoors east.
  EXPECT_NEAR(v[g.index(i_west, j0)] - v[g.index(i_east, j0)], 2 * 5.0 + 10 * 0.15, 0.05);
}

TEST(WhatIf, BadChangesNameWhatIsWrong) {
  BakedLayers L = empty_grid(50.0, 2.0);
  add_disc(L, "a", 1, {0.0, 0.0}, 10.0, -67.0);
  add_disc(L, "a", 6, {0.0, 0.0}, 10.0, -67.0);
  auto expect_error = [&](const std::string& text, const std::string& message) {
    auto w = parse_what_if(text);
    if (!w.ok()) {
      EXPECT_NE(w.error().message().find(message), std::string::npos) << text << " → " << w.error().message();
      return;
    }
    auto r = apply_what_if(L, {}, kNoWalls, {*w});
    ASSERT_FALSE(r.ok()) << text;
    EXPECT_NE(r.error().message().find(message), std::string::npos) << text << " → " << r.error().message();
  };
  expect_error("channel nosuch/ch1 6", "unknown network 'nosuch/ch1' (known: a/ch1, a/ch6)");
  expect_error("disable eduroam", "unknown network 'eduroam'");
  expect_error("channel a/ch1 36", "channel 36 is not a 2.4GHz channel");
  expect_error("channel a/ch1 6", "a network 'a/ch6' already exists");
  expect_error("move 02:a1:b2:00:00:01 10,10", "no access-point estimate for BSSID 02:a1:b2:00:00:01");
  expect_error("move zz 10,10", "expected a BSSID");
  expect_error("add X 6 10", "expected EAST,NORTH");
  expect_error("add X 99 10,10", "channel 99 is not a 2.4 or 5 GHz channel");
  expect_error("add X 6 10,10 90", "power must be a number of dBm");
  expect_error("teleport a/ch1", "expected 'channel KEY N'");
  expect_error("channel a/ch1 six", "channel must be a whole number");
}

// Numbers in a change read like every other number of the tools (common/parse.hpp, from_chars):
// decimal only. The std::stod path (with `throw 0` as its refusal) also took hex floats.
TEST(WhatIf, PowerAndPositionsAreDecimalNumbers) {
  auto w = parse_what_if("add X 6 +10,-2.5e1 +20");
  ASSERT_TRUE(w.ok()) << w.error().message();
  EXPECT_EQ(w->tx_power_dbm, 20.0);
  EXPECT_EQ(w->position_m, glm::dvec2(10.0, -25.0));
  EXPECT_FALSE(parse_what_if("add X 6 10,10 0x10").ok());
  EXPECT_FALSE(parse_what_if("add X 6 0x1p3,10").ok());
  EXPECT_FALSE(parse_what_if("channel a/ch1 0x6").ok());
  auto huge = parse_what_if("add X 6 10,10 1e999");
  ASSERT_FALSE(huge.ok());
  EXPECT_NE(huge.error().message().find("power must be a number of dBm in [-10, 40], got '1e999'"),
            std::string::npos);
}

// The page comes from assets/src/analysis/report_page.html (embedded at build time): each field
// filled once, so a title that spells a field name is shown as it is, escaped.
TEST(ReportPage, TemplateFieldsAreFilledOnceAndEscaped) {
  auto page = report_html("A {{sections}} <b>", {{"S", {{{"x"}}}, {}, {}, false}});
  ASSERT_TRUE(page.ok()) << page.error().message();
  EXPECT_EQ(page->rfind("<!DOCTYPE html>\n", 0), 0u);
  EXPECT_NE(page->find("<title>A {{sections}} &lt;b&gt;</title>"), std::string::npos);
  EXPECT_NE(
      page->find("<h1>A {{sections}} &lt;b&gt;</h1>\n<section><h2>S</h2>\n<p>x</p>\n</section>\n<footer>"),
      std::string::npos);
  EXPECT_NE(page->find("data-expected=\"0\""), std::string::npos);
  EXPECT_EQ(page->find("{{image_count}}"), std::string::npos);
  EXPECT_TRUE(page->ends_with("</body></html>\n"));
}

// Sections are data: text runs and table cells are escaped, so a network or scene name cannot add
// markup; bold runs, the header row and short rows come out as written.
TEST(ReportPage, SectionTextAndTablesAreEscapedData) {
  ReportSection s{"Nets & <APs>", {{{"Scene "}, {"<script>x</script>", true}, {" ok"}}}, {}, {}, false};
  s.tables.push_back({{"network", "covered m²"}, {{"eduroam/ch1", "12"}, {"a&b\"<i>"}}});
  auto page = report_html("T", {s});
  ASSERT_TRUE(page.ok()) << page.error().message();
  EXPECT_NE(page->find("<h2>Nets &amp; &lt;APs&gt;</h2>\n"
                       "<p>Scene <b>&lt;script&gt;x&lt;/script&gt;</b> ok</p>\n"
                       "<table><tr><th>network</th><th>covered m²</th></tr>\n"
                       "<tr><td>eduroam/ch1</td><td>12</td></tr>\n"
                       "<tr><td>a&amp;b&quot;&lt;i&gt;</td></tr>\n</table>\n</section>"),
            std::string::npos)
      << *page;
  EXPECT_EQ(page->find("<script>x"), std::string::npos);
}

TEST(Region, PolygonHalvesTheAreaAndAPolygonOutsideIsRefused) {
  BakedLayers L = empty_grid(100.0, 1.0);
  add_disc(L, "a", 1, {0.0, 0.0}, 10.0, -67.0);
  const EnuFrame frame(L.origin);
  auto geo = [&](double x, double y) {
    const GeoPoint p = frame.to_geo({x, y, 0.0});
    return glm::dvec2(p.lat_deg, p.lon_deg);
  };
  Requirements req;
  req.region = RegionKind::kPolygon;
  req.polygon_lat_lon_deg = {geo(0, -200), geo(200, -200), geo(200, 200), geo(0, 200)};  // the east half
  auto r = region_mask(L, req, kNoWalls);
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_NEAR(static_cast<double>(r->cells) / static_cast<double>(L.grid.count()), 0.5, 0.01);
  const Metrics m = compute_metrics(L, req, *r);
  EXPECT_NEAR(m.networks[0].covered_area_m2, 0.5 * kPi * 100.0, 0.1 * kPi * 100.0);

  req.polygon_lat_lon_deg = {geo(5000, 5000), geo(5100, 5000), geo(5100, 5100)};
  auto outside = region_mask(L, req, kNoWalls);
  ASSERT_FALSE(outside.ok());
  EXPECT_NE(outside.error().message().find("outside the campus"), std::string::npos)
      << outside.error().message();
}

TEST(Region, IndoorsAndOutdoorsFollowTheFootprints) {
  BakedLayers L = empty_grid(50.0, 1.0);
  add_disc(L, "a", 1, {0.0, 0.0}, 10.0, -67.0);
  const PropagationModel walls({{{{-10.0, -10.0}, {10.0, -10.0}, {10.0, 10.0}, {-10.0, 10.0}}, 10.0}}, {});
  Requirements req;
  req.region = RegionKind::kIndoors;
  auto in = region_mask(L, req, walls);
  ASSERT_TRUE(in.ok());
  EXPECT_NEAR(static_cast<double>(in->cells), 400.0, 45.0);
  req.region = RegionKind::kOutdoors;
  auto out = region_mask(L, req, walls);
  ASSERT_TRUE(out.ok());
  EXPECT_EQ(in->cells + out->cells, L.grid.count());
  req.region = RegionKind::kIndoors;
  auto none = region_mask(L, req, kNoWalls);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message().find("no grid cell lies indoors"), std::string::npos);
}

TEST(Metrics, CellsFarFromSamplesAreFlaggedUntrusted) {
  BakedLayers L = empty_grid(50.0, 1.0);
  add_disc(L, "a", 1, {0.0, 0.0}, 10.0, -67.0);
  const GridSpec& g = L.grid;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
      L.distance_m[g.index(i, j)] = static_cast<float>(std::fabs(g.x_m(i)));  // samples on x = 0
  Requirements req;
  req.max_confidence_distance_m = 25.0;
  const Metrics m = compute_metrics(L, req, everything(L));
  // |x| > 25 m: half of the 101 m wide square.
  EXPECT_NEAR(m.untrusted_area_m2 / m.region_area_m2, 50.0 / 101.0, 0.02);
  EXPECT_NEAR(m.dead_zone_untrusted_area_m2, m.untrusted_area_m2, 1e-6) << "all far cells are dead here";
}

TEST(Requirements, ParsedWithUnitsCheckedAndClearErrors) {
  auto ok = parse_requirements("r.json", R"({"coverage_dbm": -70, "min_snr_db": 20, "region": "outdoors",
      "max_aps_per_channel": 3})");
  ASSERT_TRUE(ok.ok()) << ok.error().message();
  EXPECT_EQ(ok->coverage_dbm, -70.0);
  EXPECT_EQ(ok->region, RegionKind::kOutdoors);
  EXPECT_EQ(ok->max_aps_per_channel, 3);
  const std::pair<const char*, const char*> bad[] = {
      {R"({"coverage_dbm": "-67 dBm"})",
       "r.json: coverage_dbm: expected a number of dBm, got string \"-67 dBm\""},
      {R"({"coverage_dbm": 67})", "out of range [-130, 0] dBm (RSSI is negative: wrong units?)"},
      {R"({"coverage_dbm": -6700})", "coverage_dbm: value -6700 out of range"},
      {R"({"min_snr_db": true})", "min_snr_db: expected a number of dB, got boolean"},
      {R"({"max_aps_per_channel": 2.5})", "max_aps_per_channel: expected a whole number"},
      {R"({"coverage": -67})", "coverage: unknown requirement"},
      {R"({"region": "campus"})", "region: expected \"all\", \"outdoors\""},
      {R"({"region": {"polygon": [[38.98, -76.94], [38.99, -76.94]]}})", "needs at least 3"},
      {R"({"region": {"polygon": [[38.98, -76.94], [38.99], [1, 2]]}})",
       "region.polygon[1]: expected [lat_deg, lon_deg]"},
      {R"({"region": {"polygon": [[98.98, -76.94], [38.99, 1], [1, 2]]}})",
       "region.polygon[0]: latitude must lie"},
      {R"([1, 2])", "expected a JSON object"},
      {R"({"coverage_dbm": -67,)", "not valid JSON"},
  };
  for (const auto& [text, message] : bad) {
    auto r = parse_requirements("r.json", text);
    ASSERT_FALSE(r.ok()) << text;
    EXPECT_NE(r.error().message().find(message), std::string::npos) << text << " → " << r.error().message();
  }
  auto missing = load_requirements("/nonexistent/r.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message().find("requirements file does not exist"), std::string::npos);
}

TEST(MetricsOutput, JsonAndCsvCarryEveryMetric) {
  BakedLayers L = empty_grid(50.0, 1.0);
  add_disc(L, "a,b \"x\"", 1, {0.0, 0.0}, 10.0, -67.0);
  const Metrics m = compute_metrics(L, Requirements{}, everything(L));
  const std::string csv = metrics_csv(m);
  EXPECT_NE(csv.find("network,\"a,b \"\"x\"\"/ch1\",covered_area,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("campus,dead_zones,area,"), std::string::npos);
  EXPECT_NE(csv.find("channel,2.4GHz ch1,overlap_area,0,m2"), std::string::npos) << csv;
  const std::string json = metrics_json(m);
  EXPECT_NE(json.find("\"largest_hole_area_m2\""), std::string::npos);
  EXPECT_NE(json.find("\"dead_zones\""), std::string::npos);
}

// Issue 22 (messages): a network key with blanks or commas was listed by the errors but could not
// be typed. It can be quoted now, and the errors list it quoted.
TEST(WhatIf, KeysWithBlanksAndCommasCanBeTypedQuoted) {
  auto w = parse_what_if(R"(channel "Lab, 2nd floor/ch11" 6)");
  ASSERT_TRUE(w.ok()) << w.error().message();
  EXPECT_EQ(w->network, "Lab, 2nd floor/ch11");
  EXPECT_EQ(w->channel, 6);
  auto esc = parse_what_if(R"(disable "Cafe, \"Best\" WiFi/ch1")");
  ASSERT_TRUE(esc.ok()) << esc.error().message();
  EXPECT_EQ(esc->network, "Cafe, \"Best\" WiFi/ch1");
  for (const std::string key :
       {"eduroam/ch6", "Lab, 2nd floor/ch11", "Cafe, \"Best\" WiFi/ch1", "a\\b", ""}) {
    auto back = parse_what_if("disable " + quote_what_if_word(key));
    ASSERT_TRUE(back.ok()) << key << ": " << back.error().message();
    EXPECT_EQ(back->network, key);
  }
  EXPECT_EQ(quote_what_if_word("eduroam/ch6"), "eduroam/ch6");
  auto open = parse_what_if(R"(disable "never closed)");
  ASSERT_FALSE(open.ok());
  EXPECT_NE(open.error().reason.find("never closed"), std::string::npos);
}
