// @brief Map figures: raster overlay on the campus map, legend / colour bar, scale bar, north arrow.
#include "assets/analysis/map_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "analysis/blend.hpp"

namespace wifixr::assets {

namespace {

using analysis_detail::blend;

void fill(Rgba8Image& im, int x0, int y0, int x1, int y1, Rgba c) {
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) blend(im, x, y, c);
}

void frame_rect(Rgba8Image& im, int x0, int y0, int x1, int y1, Rgba c) {
  fill(im, x0, y0, x1, y0 + 1, c);
  fill(im, x0, y1 - 1, x1, y1, c);
  fill(im, x0, y0, x0 + 1, y1, c);
  fill(im, x1 - 1, y0, x1, y1, c);
}

void circle(Rgba8Image& im, double cx, double cy, double r, Rgba c) {
  const int steps = std::max(16, static_cast<int>(r * 6.3));
  for (int s = 0; s < steps; ++s) {
    const double a = 2.0 * M_PI * s / steps;
    blend(im, static_cast<int>(std::lround(cx + r * std::cos(a))),
          static_cast<int>(std::lround(cy + r * std::sin(a))), c);
  }
}

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.0f", v);
  return b;
}

constexpr Rgba kInk{30, 30, 30, 255}, kWhite{255, 255, 255, 255}, kPaper{250, 250, 248, 255};
constexpr int kW = 1000, kH = 740, kMapX = 20, kMapY = 50, kMapSide = 670;

// The map's placement in the figure: the grid's south-west corner and extent (m), pixels per metre.
struct Placement {
  double x_lo, y_lo, w_m, h_m, px_per_m;
};
Placement placement(const GridSpec& g) {
  const double w_m = g.cell_m * g.nx, h_m = g.cell_m * g.ny;
  return {g.x0_m - 0.5 * g.cell_m, g.y0_m - 0.5 * g.cell_m, w_m, h_m,
          std::min(kMapSide / w_m, kMapSide / h_m)};
}

}  // namespace

Rgba scale_colour(double t, std::uint8_t alpha) {
  static constexpr double kStops[5][3] = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  t = std::clamp(t, 0.0, 1.0) * 4.0;
  const int k = std::min(3, static_cast<int>(t));
  const double f = t - k;
  Rgba c{0, 0, 0, alpha};
  for (int i = 0; i < 3; ++i)
    c[static_cast<std::size_t>(i)] =
        static_cast<std::uint8_t>(std::lround(kStops[k][i] + f * (kStops[k + 1][i] - kStops[k][i])));
  return c;
}

Rgba category_colour(std::size_t k, std::uint8_t alpha) {
  static constexpr std::uint8_t kPalette[10][3] = {
      {31, 119, 180}, {255, 127, 14},  {44, 160, 44}, {214, 39, 40},  {148, 103, 189},
      {140, 86, 75},  {227, 119, 194}, {23, 60, 140}, {188, 189, 34}, {23, 190, 207}};
  const auto* p = kPalette[k % 10];
  return {p[0], p[1], p[2], alpha};
}

glm::dvec2 map_plot_pixel(const BakedLayers& grid, glm::dvec2 p) {
  const Placement m = placement(grid.grid);
  return {kMapX + (p.x - m.x_lo) * m.px_per_m, kMapY + (m.y_lo + m.h_m - p.y) * m.px_per_m};
}

double nice_length_m(double about) {
  const double p = std::pow(10.0, std::floor(std::log10(std::max(about, 1e-3))));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= about) return m * p;
  return p;
}

Result<Rgba8Image> render_map_plot(const MapPlot& plot, const BakedLayers& L, const MapBackground& bg) {
  WIFIXR_TRY_ASSIGN(const MapFont font, map_font());
  Rgba8Image im;
  im.width = kW;
  im.height = kH;
  im.pixels.assign(static_cast<std::size_t>(kW) * kH * 4, 0);
  fill(im, 0, 0, kW, kH, kPaper);
  const GridSpec& g = L.grid;
  const auto [x_lo, y_lo, w_m, h_m, px_per_m] = placement(g);
  const int map_w = static_cast<int>(w_m * px_per_m), map_h = static_cast<int>(h_m * px_per_m);

  // Background placement: ENU of the image's west/east and south/north edges.
  double bw = 0, be = 1, bs = 0, bn = 1;
  if (bg.image) {
    const EnuFrame frame(L.origin);
    const auto sw = frame.to_enu({bg.bounds.south_deg, bg.bounds.west_deg, L.origin.height_m});
    const auto ne = frame.to_enu({bg.bounds.north_deg, bg.bounds.east_deg, L.origin.height_m});
    bw = sw.x, bs = sw.y, be = ne.x, bn = ne.y;
  }
  for (int py = 0; py < map_h; ++py) {
    const double y = y_lo + h_m - (py + 0.5) / px_per_m;
    for (int px = 0; px < map_w; ++px) {
      const double x = x_lo + (px + 0.5) / px_per_m;
      Rgba base{236, 236, 230, 255};
      if (bg.image && be > bw && bn > bs) {
        const double u = (x - bw) / (be - bw), v = (bn - y) / (bn - bs);
        if (u >= 0 && u < 1 && v >= 0 && v < 1) {
          const std::size_t ix = static_cast<std::size_t>(u * bg.image->width),
                            iy = static_cast<std::size_t>(v * bg.image->height);
          const std::uint8_t* s = &bg.image->pixels[(iy * bg.image->width + ix) * 4];
          for (int k = 0; k < 3; ++k)
            base[static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(s[k] * 0.65 + 255 * 0.35);
        }
      }
      blend(im, kMapX + px, kMapY + py, base);
      const int i = static_cast<int>(std::floor((x - x_lo) / g.cell_m)),
                j = static_cast<int>(std::floor((y - y_lo) / g.cell_m));
      if (i >= 0 && j >= 0 && i < g.nx && j < g.ny && !plot.cells.empty())
        blend(im, kMapX + px, kMapY + py, plot.cells[g.index(i, j)]);
    }
  }
  for (const auto& mk : plot.markers) {
    const glm::dvec2 c = map_plot_pixel(L, mk.position_m);
    if (mk.radius_m > 0) circle(im, c.x, c.y, mk.radius_m * px_per_m, {20, 20, 20, 200});
    fill(im, static_cast<int>(c.x) - 4, static_cast<int>(c.y) - 4, static_cast<int>(c.x) + 5,
         static_cast<int>(c.y) + 5, kInk);
    fill(im, static_cast<int>(c.x) - 2, static_cast<int>(c.y) - 2, static_cast<int>(c.x) + 3,
         static_cast<int>(c.y) + 3, mk.colour);
    if (!mk.label.empty())
      font.draw(im, static_cast<int>(c.x) + 7, static_cast<int>(c.y) - 4, mk.label, 1, kInk, true);
  }
  frame_rect(im, kMapX - 1, kMapY - 1, kMapX + map_w + 1, kMapY + map_h + 1, kInk);

  // Scale bar (bottom left, on a white box).
  const double bar_m = nice_length_m(0.25 * w_m);
  const int bar_px = static_cast<int>(bar_m * px_per_m);
  const int sx = kMapX + 14, sy = kMapY + map_h - 34;
  fill(im, sx - 6, sy - 6, sx + bar_px + 60, sy + 26, {255, 255, 255, 220});
  fill(im, sx, sy + 12, sx + bar_px, sy + 18, kInk);
  fill(im, sx, sy + 6, sx + 2, sy + 18, kInk);
  fill(im, sx + bar_px - 2, sy + 6, sx + bar_px, sy + 18, kInk);
  font.draw(im, sx + bar_px + 8, sy + 8, fmt(bar_m) + " m", 1, kInk);
  font.draw(im, sx, sy - 5, "0", 1, kInk);

  // North arrow (top right of the map).
  const int ax = kMapX + map_w - 34, ay = kMapY + 14;
  fill(im, ax - 16, ay - 6, ax + 16, ay + 52, {255, 255, 255, 220});
  for (int r = 0; r < 26; ++r) fill(im, ax - r / 2, ay + r, ax + r / 2 + 1, ay + r + 1, kInk);
  fill(im, ax - 1, ay + 26, ax + 2, ay + 34, kInk);
  font.draw(im, ax - font.width("N", 2) / 2, ay + 36, "N", 2, kInk);

  // Title, subtitle.
  font.draw(im, kMapX, 12, plot.title, 2, kInk);
  font.draw(im, kMapX, 32, plot.subtitle, 1, {80, 80, 80, 255});

  // Legend / colour bar on the right.
  const int lx = kMapX + kMapSide + 24;
  int ly = kMapY;
  if (plot.colour_bar) {
    const ColourBar& cb = *plot.colour_bar;
    font.draw(im, lx, ly, cb.unit, 2, kInk);
    ly += 24;
    const int bar_h = 360, bar_w = 28;
    for (int y = 0; y < bar_h; ++y)
      fill(im, lx, ly + y, lx + bar_w, ly + y + 1, scale_colour(1.0 - double(y) / (bar_h - 1)));
    frame_rect(im, lx - 1, ly - 1, lx + bar_w + 1, ly + bar_h + 1, kInk);
    for (int t = 0; t <= 4; ++t) {
      const double v = cb.hi - (cb.hi - cb.lo) * t / 4.0;
      const int y = ly + (bar_h - 1) * t / 4;
      fill(im, lx + bar_w, y, lx + bar_w + 6, y + 1, kInk);
      font.draw(im, lx + bar_w + 10, y - 7, fmt(v), 2, kInk);
    }
    if (cb.mark && cb.hi > cb.lo) {
      const double t = (cb.hi - *cb.mark) / (cb.hi - cb.lo);
      if (t >= 0 && t <= 1) {
        const int y = ly + static_cast<int>(t * (bar_h - 1));
        fill(im, lx - 6, y - 1, lx + bar_w + 6, y + 2, {220, 20, 60, 255});
        font.draw(im, lx + bar_w + 64, y - 3, cb.mark_label, 1, {220, 20, 60, 255});
      }
    }
    ly += bar_h + 24;
  }
  for (const auto& e : plot.legend) {
    if (ly > kH - 24) {
      font.draw(im, lx, ly, "\u2026", 1, kInk);
      break;
    }
    fill(im, lx, ly, lx + 22, ly + 16, kWhite);
    fill(im, lx, ly, lx + 22, ly + 16, e.colour);
    frame_rect(im, lx, ly, lx + 22, ly + 16, kInk);
    font.draw(im, lx + 30, ly + 4, font.fit(e.label, 1, kW - 6 - (lx + 30)), 1, kInk);
    ly += 24;
  }
  return im;
}

}  // namespace wifixr::assets
