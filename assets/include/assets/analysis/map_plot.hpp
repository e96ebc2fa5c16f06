/// @brief Top-down map figures: per-cell colours over the campus map image, with a title, a
/// legend or colour bar, a scale bar, a north arrow and optional point markers. CPU only.
///
/// The plotted area is the layers' grid (ENU metres, north up: +y is up in the image, which is
/// true north at the ENU origin). The background is the scene's map image placed by its
/// geographic bounds (scene/manifest.hpp), lightened so the overlay reads.
#pragma once

#include <array>
#include <cstdint>
#include <glm/vec2.hpp>
#include <optional>
#include <string>
#include <vector>

#include "assets/bake/layers.hpp"
#include "assets/scene/manifest.hpp"
#include "assets/scene/map_image.hpp"

namespace wifixr::assets {

using Rgba = std::array<std::uint8_t, 4>;  ///< sRGB + alpha (0 = transparent)

struct LegendEntry {
  std::string label;
  Rgba colour;
};

/// A continuous colour scale: value lo → colour_at(0), hi → colour_at(1).
struct ColourBar {
  double lo = 0.0, hi = 1.0;
  std::string unit;            ///< "dBm", "m"
  std::optional<double> mark;  ///< a value drawn as a line across the bar (a threshold)
  std::string mark_label;
};

struct MapMarker {
  glm::dvec2 position_m{0.0};  ///< ENU
  double radius_m = 0.0;       ///< drawn as a circle when > 0 (an uncertainty)
  std::string label;
};

struct MapPlot {
  std::string title;
  std::string subtitle;
  std::vector<Rgba> cells;  ///< one per grid node, row-major like the layers (row 0 south)
  std::vector<LegendEntry> legend;
  std::optional<ColourBar> colour_bar;
  std::vector<MapMarker> markers;
};

/// The colour scale used by colour bars (perceptually ordered, dark blue → yellow), t in [0, 1].
Rgba scale_colour(double t, std::uint8_t alpha = 255);
/// A qualitative palette for categories (networks), k ≥ 0.
Rgba category_colour(std::size_t k, std::uint8_t alpha = 255);

struct MapBackground {
  const Rgba8Image* image = nullptr;  ///< may be null: plain light ground
  GeoBounds bounds;                   ///< where the image lies
};

/// Draws the figure (about 1000 × 740 pixels).
Rgba8Image render_map_plot(const MapPlot& plot, const BakedLayers& grid, const MapBackground& background);

/// Draws `text` with the built-in 5×7 font at (x, y) (top-left), `scale` pixels per font pixel.
/// Characters outside the font are drawn as '?'. Returns the x after the text.
int draw_text(Rgba8Image& image, int x, int y, const std::string& text, int scale, Rgba colour);

/// Nice scale-bar length (1, 2 or 5 × 10^k metres) near `about_m`.
double nice_length_m(double about_m);

}  // namespace wifixr::assets
