// @brief Metric maps and the self-contained HTML report page.
#include "assets/analysis/report.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string_view>

#include "assets/analysis/rssi_scale.hpp"
#include "assets/report_page.hpp"  // generated from report_page.html
#include "common/panic.hpp"
#include "common/read_file.hpp"

namespace wifixr::assets {

namespace {

std::string dbm(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.0f dBm", v);
  return b;
}

MapPlot empty_plot(const BakedLayers& L, std::string title, std::string subtitle) {
  MapPlot p;
  p.title = std::move(title);
  p.subtitle = std::move(subtitle);
  p.cells.assign(L.grid.count(), Rgba{0, 0, 0, 0});
  return p;
}

}  // namespace

MapPlot coverage_plot(const BakedLayers& L, const Metrics& m, const Requirements& r, std::size_t l) {
  const auto& nm = m.networks[l];
  char sub[160];
  std::snprintf(sub, sizeof sub, "covered (≥ %.0f dBm): %.0f m², %.1f %% of the region; largest hole %.0f m²",
                r.covered_dbm(), nm.covered_area_m2, 100.0 * nm.covered_share, nm.largest_hole_area_m2);
  MapPlot p = empty_plot(L, "Coverage: " + nm.key, sub);
  const float t = static_cast<float>(r.covered_dbm());
  const float* v = L.values(l);
  for (std::size_t c = 0; c < p.cells.size(); ++c) {
    if (m.strongest[c] < 0) continue;  // outside the region
    p.cells[c] = v[c] >= t ? Rgba{40, 170, 70, 150} : Rgba{220, 60, 60, 90};
  }
  p.legend = {{"covered ≥ " + dbm(t), {40, 170, 70, 150}}, {"not covered", {220, 60, 60, 90}}};
  return p;
}

MapPlot dead_zone_plot(const BakedLayers& L, const Metrics& m, const Requirements& r) {
  char sub[160];
  std::snprintf(sub, sizeof sub,
                "no network ≥ %.0f dBm: %.0f m² (%.1f %%), largest %.0f m²; %.0f m² of it untrusted",
                r.covered_dbm(), m.dead_zone_area_m2, 100.0 * m.dead_zone_share, m.largest_dead_zone_area_m2,
                m.dead_zone_untrusted_area_m2);
  MapPlot p = empty_plot(L, "Dead zones", sub);
  const GridSpec& g = L.grid;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t c = g.index(i, j);
      if (!m.dead[c]) continue;
      p.cells[c] = m.trusted[c] ? Rgba{200, 0, 0, 170}
                                : ((i + j) % 4 < 2 ? Rgba{120, 120, 120, 170} : Rgba{200, 0, 0, 120});
    }
  }
  p.legend = {{"dead zone", {200, 0, 0, 170}}, {"dead zone, far from samples", {120, 120, 120, 170}}};
  return p;
}

MapPlot overlap_plot(const BakedLayers& L, const Metrics& m, const Requirements& r) {
  double area = 0;
  int worst = 0;
  for (const auto& c : m.channels) area += c.overlap_area_m2, worst = std::max(worst, c.worst_count);
  char sub[160];
  std::snprintf(sub, sizeof sub,
                "networks above %.0f dBm on contending channels: %.0f m² (summed over channels); worst %d",
                r.contention_dbm, area, worst);
  MapPlot p = empty_plot(L, "Co-channel overlap", sub);
  const Rgba k[4] = {{255, 200, 0, 140}, {255, 120, 0, 160}, {220, 40, 0, 180}, {120, 0, 80, 200}};
  for (std::size_t c = 0; c < p.cells.size(); ++c) {
    if (m.overlap[c] >= 2) p.cells[c] = k[std::min(3, m.overlap[c] - 2)];
  }
  p.legend = {{"2 networks", k[0]}, {"3 networks", k[1]}, {"4 networks", k[2]}, {"5 or more", k[3]}};
  return p;
}

Rgba pin_colour(PinCategory c) {
  switch (c) {
    case PinCategory::kDeadZone:
      return {230, 0, 230, 255};
    case PinCategory::kInterference:
      return {255, 150, 0, 255};
    case PinCategory::kApCandidate:
      return {0, 150, 255, 255};
    case PinCategory::kOther:
      return {255, 255, 255, 255};
  }
  return {255, 255, 255, 255};
}

MapPlot pins_plot(const BakedLayers& L, const Metrics& m, const Requirements& r,
                  const std::vector<Pin>& pins) {
  MapPlot p = dead_zone_plot(L, m, r);
  p.title = "Pins";
  const GridSpec& g = L.grid;
  std::size_t outside = 0;
  for (const Pin& pin : pins) {
    const double i = (pin.position_enu_m.x - g.x0_m) / g.cell_m + 0.5,
                 j = (pin.position_enu_m.y - g.y0_m) / g.cell_m + 0.5;
    if (!(i >= 0 && j >= 0 && i <= g.nx && j <= g.ny)) ++outside;
  }
  p.subtitle = std::to_string(pins.size()) + (pins.size() == 1 ? " pin" : " pins") +
               " over the dead zones; numbers as in the Pins table" +
               (outside ? "; " + std::to_string(outside) + " outside this map" : "");
  std::vector<LegendEntry> legend;
  for (PinCategory c : kPinCategories)
    legend.push_back({"pin: " + std::string(pin_category_label(c)), pin_colour(c)});
  legend.insert(legend.end(), p.legend.begin(), p.legend.end());
  p.legend = std::move(legend);
  for (std::size_t i = 0; i < pins.size(); ++i) {
    MapMarker mk;
    mk.position_m = {pins[i].position_enu_m.x, pins[i].position_enu_m.y};
    mk.label = std::to_string(i + 1);
    mk.colour = pin_colour(pins[i].category);
    p.markers.push_back(std::move(mk));
  }
  return p;
}

ReportTable pins_table(const std::vector<Pin>& pins) {
  auto num = [](const char* f, double v) {
    char b[48];
    std::snprintf(b, sizeof b, f, v);
    return std::string(b);
  };
  std::vector<std::string> networks;
  for (const Pin& pin : pins)
    for (const auto& [key, v] : pin.dbm)
      if (std::find(networks.begin(), networks.end(), key) == networks.end()) networks.push_back(key);
  std::sort(networks.begin(), networks.end());
  ReportTable t{{"#", "category", "note", "created (UTC)", "lat °", "lon °", "height m", "east m", "north m"},
                {}};
  for (const auto& n : networks) t.columns.push_back(n + " dBm");
  t.columns.push_back("what-if");
  for (std::size_t i = 0; i < pins.size(); ++i) {
    const Pin& pin = pins[i];
    std::vector<std::string> row = {std::to_string(i + 1),
                                    std::string(pin_category_label(pin.category)),
                                    pin.note,
                                    pin.created_utc,
                                    num("%.6f", pin.position_geo.lat_deg),
                                    num("%.6f", pin.position_geo.lon_deg),
                                    num("%.1f", pin.position_geo.height_m),
                                    num("%.1f", pin.position_enu_m.x),
                                    num("%.1f", pin.position_enu_m.y)};
    for (const auto& n : networks) {
      const auto it = pin.dbm.find(n);
      row.push_back(it == pin.dbm.end() ? "" : num("%.1f", it->second));
    }
    row.push_back(pin.what_if.empty() ? "none" : pin.what_if);
    t.rows.push_back(std::move(row));
  }
  return t;
}

MapPlot strongest_plot(const BakedLayers& L, const Metrics& m, const std::vector<ApEstimate>& aps) {
  MapPlot p = empty_plot(L, "Strongest network",
                         aps.empty() ? "" : "markers: estimated access points (circle: 1 sigma)");
  for (std::size_t c = 0; c < p.cells.size(); ++c) {
    if (m.strongest[c] >= 0) p.cells[c] = category_colour(static_cast<std::size_t>(m.strongest[c]), 150);
  }
  for (std::size_t l = 0; l < L.layers.size(); ++l)
    p.legend.push_back({L.layers[l].key, category_colour(l, 150)});
  for (const auto& a : aps) {
    char label[32];
    std::snprintf(label, sizeof label, "%s ch%d", a.ssid.substr(0, 10).c_str(), a.channel);
    p.markers.push_back({a.position_m, a.uncertainty_m, label});
  }
  return p;
}

MapPlot best_rssi_plot(const BakedLayers& L, const Metrics& m, const Requirements& r) {
  MapPlot p = empty_plot(L, "Strongest signal", "RSSI of the strongest network per cell");
  for (std::size_t c = 0; c < p.cells.size(); ++c) {
    if (m.strongest[c] >= 0) p.cells[c] = rssi_colour(m.best_dbm[c], 170);
  }
  p.colour_bar = ColourBar{kRssiScaleLoDbm, kRssiScaleHiDbm, "dBm", r.covered_dbm(), "coverage"};
  return p;
}

MapPlot confidence_plot(const BakedLayers& L, const Metrics& m, const Requirements& r) {
  char sub[160];
  std::snprintf(sub, sizeof sub, "distance to the nearest sample; %.0f m² beyond %.0f m is untrusted",
                m.untrusted_area_m2, r.max_confidence_distance_m);
  MapPlot p = empty_plot(L, "Confidence", sub);
  const double hi = std::max(10.0, 2.0 * r.max_confidence_distance_m);
  const std::size_t n = L.grid.count();
  for (std::size_t c = 0; c < n; ++c) {
    if (m.strongest[c] < 0) continue;
    float d = 1e30f;
    for (std::size_t l = 0; l < L.layers.size(); ++l)
      d = std::min(d, L.distance_m.empty() ? 0.0f : L.distance_m[l * n + c]);
    p.cells[c] = scale_colour(1.0 - std::min<double>(d, hi) / hi, 160);
  }
  // The bar runs far (dark) → near (bright); label it by distance.
  p.colour_bar = ColourBar{hi, 0.0, "m", r.max_confidence_distance_m, "limit"};
  return p;
}

std::string base64(const std::string& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) |
                       (static_cast<unsigned char>(in[i + 1]) << 8) | static_cast<unsigned char>(in[i + 2]);
    out += k[v >> 18], out += k[(v >> 12) & 63], out += k[(v >> 6) & 63], out += k[v & 63];
  }
  if (i + 1 == in.size()) {
    const unsigned v = static_cast<unsigned char>(in[i]) << 16;
    out += k[v >> 18], out += k[(v >> 12) & 63], out += "==";
  } else if (i + 2 == in.size()) {
    const unsigned v =
        (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8);
    out += k[v >> 18], out += k[(v >> 12) & 63], out += k[(v >> 6) & 63], out += '=';
  }
  return out;
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Fills each {{name}} of `page` with the value `fill` gives for it, in one pass over the page
// (so a value that contains "{{...}}" is not filled again).
template <typename Fill>
std::string fill_template(std::string_view page, Fill&& fill) {
  std::string out;
  for (std::size_t at = 0;;) {
    const std::size_t open = page.find("{{", at);
    if (open == std::string_view::npos) return out.append(page.substr(at));
    const std::size_t close = page.find("}}", open + 2);
    WIFIXR_ASSERT(close != std::string_view::npos);  // the template is ours, checked by the tests
    out.append(page.substr(at, open - at));
    out += fill(page.substr(open + 2, close - open - 2));
    at = close + 2;
  }
}

namespace {

std::string paragraph_html(const ReportParagraph& p) {
  std::string h = "<p>";
  for (const ReportText& run : p)
    h += run.bold ? "<b>" + html_escape(run.text) + "</b>" : html_escape(run.text);
  return h + "</p>\n";
}

std::string table_html(const ReportTable& t) {
  std::string h = "<table><tr>";
  for (const auto& c : t.columns) h += "<th>" + html_escape(c) + "</th>";
  h += "</tr>\n";
  for (const auto& row : t.rows) {
    h += "<tr>";
    for (const auto& cell : row) h += "<td>" + html_escape(cell) + "</td>";
    h += "</tr>\n";
  }
  return h + "</table>\n";
}

}  // namespace

Result<std::string> report_html(const std::string& title, const std::vector<ReportSection>& sections) {
  std::string body;
  std::size_t images = 0;
  for (const auto& s : sections) {
    body += "<section><h2>" + html_escape(s.heading) + "</h2>\n";
    for (const auto& p : s.paragraphs) body += paragraph_html(p);
    for (const auto& t : s.tables) body += table_html(t);
    if (!s.images.empty()) body += s.side_by_side ? "<div class=\"pair\">\n" : "<div class=\"grid\">\n";
    for (const auto& im : s.images) {
      const auto read = read_file(im.png, "report image", kMaxLargeFileBytes);
      if (!read) return fail(im.png.string(), "cannot read report image");
      const std::string& bytes = *read;
      if (bytes.size() < 8) return fail(im.png.string(), "report image is empty");
      body += "<figure><img alt=\"" + html_escape(im.caption) + "\" src=\"data:image/png;base64," +
              base64(bytes) + "\"><figcaption>" + html_escape(im.caption) + "</figcaption></figure>\n";
      ++images;
    }
    if (!s.images.empty()) body += "</div>\n";
    body += "</section>\n";
  }
  return fill_template(kReportPageTemplate, [&](std::string_view name) -> std::string {
    if (name == "title") return html_escape(title);
    if (name == "sections") return body;
    if (name == "image_count") return std::to_string(images);
    WIFIXR_PANIC("report_page.html names an unknown field");
  });
}

}  // namespace wifixr::assets
