/// @brief Top-down map figures: per-cell colours over the campus map image, with a title, a
/// legend or colour bar, a scale bar, a north arrow and optional point markers, lettered in
/// DejaVu Sans (MapFont). CPU only.
///
/// The plotted area is the layers' grid (ENU metres, north up: +y is up in the image, which is
/// true north at the ENU origin). The background is the scene's map image placed by its
/// geographic bounds (scene/manifest.hpp), lightened so the overlay reads.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <glm/vec2.hpp>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "assets/bake/layers.hpp"
#include "assets/scene/manifest.hpp"
#include "assets/scene/map_image.hpp"
#include "common/result.hpp"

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
  Rgba colour{255, 64, 64, 255};  ///< the marker's 5 × 5 px centre (inside a 9 × 9 px dark square)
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

/// Where the maps' typeface is read from: DejaVu Sans, Debian package fonts-dejavu-core.
inline constexpr const char* kMapFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

/// A TrueType font for the maps' labels, drawn antialiased by stb_truetype (Debian libstb).
/// Holds the font file's bytes (shared between copies; read-only, so one font may draw from
/// several threads). All sizes are pixels. `size` 1 is label text (a 12 px em, capitals 9 px
/// tall), 2 headings (a 20 px em, capitals 15 px); size n is a (4 + 8n) px em.
class MapFont {
 public:
  /// Reads a .ttf file. Errors name the file: missing (with the Debian package to install),
  /// unreadable, or not a TrueType font stb_truetype can use.
  static Result<MapFont> load(const std::filesystem::path& ttf);

  /// Draws UTF-8 `text` from x with the top of its capitals at y (the baseline is below by the
  /// capital height), blended over the image and clipped to it. Characters the font lacks, and
  /// bytes that are not UTF-8, are drawn as '?'. With `halo` a 1-pixel light outline goes round
  /// each letter first (for labels over a coloured map). Returns the x after the text.
  int draw(Rgba8Image& image, int x, int y, std::string_view text, int size, Rgba colour,
           bool halo = false) const;
  /// The advance width of `text` (pixels, rounded up): where draw() would end, less x.
  [[nodiscard]] int width(std::string_view text, int size) const;
  /// `text` if it is at most `max_px` wide, else its longest prefix (whole characters) with
  /// "…" that is.
  [[nodiscard]] std::string fit(std::string_view text, int size, int max_px) const;

 private:
  struct Face;
  explicit MapFont(std::shared_ptr<const Face> face) : face_(std::move(face)) {}
  std::shared_ptr<const Face> face_;
};

/// kMapFontPath, loaded once per process on first use (thread-safe); the Error, if it failed,
/// is kept and returned each time.
Result<MapFont> map_font();

/// Draws the figure (1000 × 740 pixels) with map_font(); an Error only when that cannot load.
Result<Rgba8Image> render_map_plot(const MapPlot& plot, const BakedLayers& grid,
                                   const MapBackground& background);

/// Where ENU position `enu_m` falls in render_map_plot's figure of `grid` (pixels from the
/// image's top-left corner; a marker is centred on this pixel).
glm::dvec2 map_plot_pixel(const BakedLayers& grid, glm::dvec2 enu_m);

/// Nice scale-bar length (1, 2 or 5 × 10^k metres) near `about_m`.
double nice_length_m(double about_m);

}  // namespace wifixr::assets
