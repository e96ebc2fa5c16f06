/// @brief The planner report's parts: the metric maps as MapPlots, and one self-contained HTML
/// page (images inlined as data: URIs, no scripts or styles from the network).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "assets/analysis/ap_fit.hpp"
#include "assets/analysis/map_plot.hpp"
#include "assets/analysis/metrics.hpp"
#include "assets/analysis/pins.hpp"
#include "assets/bake/layers.hpp"

namespace wifixr::assets {

/// Coverage of layer `l`: covered cells green, the rest of the region a light red.
MapPlot coverage_plot(const BakedLayers& layers, const Metrics& m, const Requirements& r, std::size_t l);
/// Dead zones (no network covers the cell); untrusted dead cells hatched grey.
MapPlot dead_zone_plot(const BakedLayers& layers, const Metrics& m, const Requirements& r);
/// Most contending audible networks per cell (2, 3, 4, 5+).
MapPlot overlap_plot(const BakedLayers& layers, const Metrics& m, const Requirements& r);
/// Which network is strongest, one colour per network; `aps` drawn as markers with their 1σ circle.
MapPlot strongest_plot(const BakedLayers& layers, const Metrics& m, const std::vector<ApEstimate>& aps);
/// The strongest RSSI (dBm) on the colour scale, the coverage threshold marked on the bar.
MapPlot best_rssi_plot(const BakedLayers& layers, const Metrics& m, const Requirements& r);
/// Distance to the nearest sample (m, min over layers) with the confidence limit marked.
MapPlot confidence_plot(const BakedLayers& layers, const Metrics& m, const Requirements& r);

/// A pin category's marker colour on the maps (dead zone magenta, interference orange, AP
/// candidate blue, other white).
Rgba pin_colour(PinCategory c);
/// The pins over the dead zones, each a marker in its category's colour labelled with its
/// number in pins_table (from 1); the legend lists the categories and the dead-zone colours.
MapPlot pins_plot(const BakedLayers& layers, const Metrics& m, const Requirements& r,
                  const std::vector<Pin>& pins);

/// Standard base64 (RFC 4648) of `bytes`.
std::string base64(const std::string& bytes);
/// Escapes &, <, >, " and ' for HTML text and attributes.
std::string html_escape(const std::string& text);

struct ReportImage {
  std::string caption;
  std::filesystem::path png;  ///< read and inlined as a data: URI
};

/// A run of plain text in a paragraph; `bold` runs are set in <b>.
struct ReportText {
  std::string text;
  bool bold = false;
};
using ReportParagraph = std::vector<ReportText>;

/// A table of plain-text cells under a header row (rows may be shorter than the header).
struct ReportTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
};

/// The pins as a table: number (from 1), category, note, created (UTC), latitude, longitude,
/// height, east and north (m, ENU), then one column per network any pin holds a dBm for
/// (sorted by key; empty where a pin has none) and the what-if ("none" when empty).
ReportTable pins_table(const std::vector<Pin>& pins);

/// One section of the page, as data: every string is plain text, escaped when the page is made,
/// so nothing a scene, survey or what-if names can add markup. Shown in this order: paragraphs,
/// tables, images.
struct ReportSection {
  std::string heading;
  std::vector<ReportParagraph> paragraphs;
  std::vector<ReportTable> tables;
  std::vector<ReportImage> images;  ///< shown in a grid
  bool side_by_side = false;        ///< images in two columns (before/after)
};

/// One page; fails naming an image that cannot be read. The page checks on load that every image
/// decoded and shows the count in its footer (element #image-check, attribute data-ok).
Result<std::string> report_html(const std::string& title, const std::vector<ReportSection>& sections);

}  // namespace wifixr::assets
