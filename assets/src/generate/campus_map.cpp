// @brief Campus plan → ground-class raster → coloured map image (row 0 = north).
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "generate/campus_layout.hpp"
#include "generate/map_palette.hpp"

namespace wifixr::assets::campus {
namespace {

/// Pixel index ranges whose centres fall inside a rectangle, clamped to the raster.
struct PixelSpan {
  int i0, i1, j0, j1;  // inclusive
};

PixelSpan span_of(const Rect& r, int n, double half, double mpp) {
  PixelSpan s;
  s.i0 = std::max(0, int(std::ceil((r.x0 + half) / mpp - 0.5)));
  s.i1 = std::min(n - 1, int(std::floor((r.x1 + half) / mpp - 0.5)));
  s.j0 = std::max(0, int(std::ceil((half - r.y1) / mpp - 0.5)));
  s.j1 = std::min(n - 1, int(std::floor((half - r.y0) / mpp - 0.5)));
  return s;
}

glm::dvec2 centre_of(int i, int j, double half, double mpp) {
  return {-half + (i + 0.5) * mpp, half - (j + 0.5) * mpp};
}

Rect strip_bounds(const Strip& s, double width) {
  return {std::min(s.a.x, s.b.x) - width / 2, std::min(s.a.y, s.b.y) - width / 2,
          std::max(s.a.x, s.b.x) + width / 2, std::max(s.a.y, s.b.y) + width / 2};
}

/// Calls f(i, j) for every pixel whose centre is in the rectangle / within the strip / disc.
template <typename F>
void for_rect(const Rect& r, int n, double half, double mpp, F&& f) {
  const PixelSpan s = span_of(r, n, half, mpp);
  for (int j = s.j0; j <= s.j1; ++j) {
    for (int i = s.i0; i <= s.i1; ++i) f(i, j);
  }
}

template <typename F>
void for_strip(const Strip& st, double width, int n, double half, double mpp, F&& f) {
  for_rect(strip_bounds(st, width), n, half, mpp, [&](int i, int j) {
    if (segment_distance(centre_of(i, j, half, mpp), st.a, st.b) <= width / 2) f(i, j);
  });
}

template <typename F>
void for_disc(const Plaza& p, int n, double half, double mpp, F&& f) {
  const Rect r{p.centre.x - p.radius_m, p.centre.y - p.radius_m, p.centre.x + p.radius_m,
               p.centre.y + p.radius_m};
  for_rect(r, n, half, mpp, [&](int i, int j) {
    if (glm::length(centre_of(i, j, half, mpp) - p.centre) <= p.radius_m) f(i, j);
  });
}

}  // namespace

GroundRaster rasterize(const Layout& L, int n) {
  GroundRaster g;
  g.size = n;
  g.half_m = L.half_m;
  g.m_per_px = 2.0 * L.half_m / n;
  g.cells.assign(std::size_t(n) * std::size_t(n), Ground::kLawn);
  const double half = g.half_m, mpp = g.m_per_px;
  auto set = [&](Ground c) {
    return [&g, c, n](int i, int j) { g.cells[std::size_t(j) * std::size_t(n) + std::size_t(i)] = c; };
  };
  for (const Rect& f : L.fields) {
    for_rect(f, n, half, mpp, set(Ground::kTrack));
    for_rect(f.grown(-8.0), n, half, mpp, set(Ground::kField));
  }
  for (const auto& lot : L.lots) for_rect(lot.rect, n, half, mpp, set(Ground::kParking));
  for (const auto& r : L.roads) for_strip(r, r.width_m + 2 * L.sidewalk_m, n, half, mpp, set(Ground::kPath));
  for (const auto& p : L.paths) for_strip(p, p.width_m, n, half, mpp, set(Ground::kPath));
  for (const auto& p : L.plazas) for_disc(p, n, half, mpp, set(Ground::kPath));
  for (const auto& r : L.roads) for_strip(r, r.width_m, n, half, mpp, set(Ground::kRoad));
  for (const auto& b : L.buildings) {
    for (const auto& part : b.parts) for_rect(part.rect, n, half, mpp, set(Ground::kBuilding));
  }
  return g;
}

Rgba8Image paint_map(const Layout& L, const GroundRaster& g) {
  const int n = g.size;
  const double half = g.half_m, mpp = g.m_per_px;
  Rgba8Image img;
  img.width = std::uint32_t(n);
  img.height = std::uint32_t(n);
  img.pixels.resize(std::size_t(n) * std::size_t(n) * 4);
  auto put = [&](int i, int j, Rgb c) {
    std::uint8_t* p = &img.pixels[(std::size_t(j) * std::size_t(n) + std::size_t(i)) * 4];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
    p[3] = 255;
  };
  auto paint = [&](Rgb c) { return [&put, c](int i, int j) { put(i, j, c); }; };

  const Rgb lawn = kMapLawn, road{72, 73, 77}, path{208, 200, 182}, parking{98, 98, 102}, pitch{88, 156, 72},
            track{168, 84, 62}, building{120, 120, 120};
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      switch (g.cells[std::size_t(j) * std::size_t(n) + std::size_t(i)]) {
        case Ground::kLawn:
          put(i, j, lawn);
          break;
        case Ground::kRoad:
          put(i, j, road);
          break;
        case Ground::kPath:
          put(i, j, path);
          break;
        case Ground::kParking:
          put(i, j, parking);
          break;
        case Ground::kField:
          put(i, j, pitch);
          break;
        case Ground::kTrack:
          put(i, j, track);
          break;
        case Ground::kBuilding:
          put(i, j, building);
          break;
      }
    }
  }

  // Sports field: mowing stripes and white lines.
  const Rgb white{236, 236, 232}, pitch_dark{78, 142, 64};
  for (const Rect& f : L.fields) {
    const Rect pr = f.grown(-8.0);
    for_rect(pr, n, half, mpp, [&](int i, int j) {
      const glm::dvec2 c = centre_of(i, j, half, mpp);
      if (int(std::floor((c.x - pr.x0) / 10.0)) % 2 == 1) put(i, j, pitch_dark);
      const double edge =
          std::min({c.x - pr.x0 - 3.0, pr.x1 - 3.0 - c.x, c.y - pr.y0 - 3.0, pr.y1 - 3.0 - c.y});
      const bool halfway = std::abs(c.x - (pr.x0 + pr.x1) / 2) < 0.3;
      if ((edge >= -0.3 && edge < 0.3) || (halfway && edge > 0)) put(i, j, white);
    });
    for (double lane = 1.2; lane < 8.0; lane += 1.2) {
      const Rect lr = f.grown(-lane);
      for_rect(lr, n, half, mpp, [&](int i, int j) {
        const glm::dvec2 c = centre_of(i, j, half, mpp);
        const double edge = std::min({c.x - lr.x0, lr.x1 - c.x, c.y - lr.y0, lr.y1 - c.y});
        if (edge < mpp * 0.6) put(i, j, white);
      });
    }
  }

  // Parking stalls: back-to-back rows with aisles, 2.7 m wide stalls.
  for (const auto& lot : L.lots) {
    const Rect& r = lot.rect;
    const double depth = lot.rows_along_x ? r.depth() : r.width();
    std::vector<std::pair<double, double>> rows;
    double at = 0.0;
    bool aisle_next = true;
    while (at + 5.5 <= depth + 1e-9) {
      rows.push_back({at, at + 5.5});
      at += 5.5;
      if (aisle_next) at += 7.0;
      aisle_next = !aisle_next;
    }
    for_rect(r, n, half, mpp, [&](int i, int j) {
      const glm::dvec2 c = centre_of(i, j, half, mpp);
      const double across = lot.rows_along_x ? c.y - r.y0 : c.x - r.x0;
      const double along = lot.rows_along_x ? c.x - r.x0 : c.y - r.y0;
      for (const auto& [a0, a1] : rows) {
        if (across < a0 || across > a1) continue;
        const double m = std::fmod(along, 2.7);
        if (m < mpp * 0.5 || m > 2.7 - mpp * 0.5 || std::abs(across - a0) < mpp * 0.5) put(i, j, white);
      }
    });
  }

  // Road centre dashes, left out at crossings.
  const Rgb dash{222, 188, 64};
  for (const auto& rd : L.roads) {
    const glm::dvec2 u = glm::normalize(rd.b - rd.a);
    const double len = glm::length(rd.b - rd.a);
    for (double t = 0.0; t < len; t += 9.0) {
      const glm::dvec2 a = rd.a + u * t, b = rd.a + u * std::min(t + 3.0, len);
      bool crossing = false;
      for (const auto& other : L.roads) {
        if (&other == &rd) continue;
        crossing = crossing ||
                   segment_distance((a + b) * 0.5, other.a, other.b) < other.width_m / 2 + L.sidewalk_m + 3.0;
      }
      if (!crossing) for_strip(Strip{a, b, 0.3}, std::max(0.3, mpp * 1.01), n, half, mpp, paint(dash));
    }
  }

  // Roofs: a dark outline, then each part shaded by its height so steps read on the map.
  const Rgb outline = kMapBuildingOutline;
  for (const auto& b : L.buildings) {
    for (const auto& part : b.parts) for_rect(part.rect.grown(0.8), n, half, mpp, paint(outline));
  }
  for (const auto& b : L.buildings) {
    std::vector<const BuildingPart*> parts;
    for (const auto& p : b.parts) parts.push_back(&p);
    std::stable_sort(parts.begin(), parts.end(), [](auto* x, auto* y) { return x->height_m < y->height_m; });
    for (const BuildingPart* p : parts) {
      const float shade = roof_map_shade(p->height_m);
      const glm::vec3 c = b.roof_rgb * shade;
      for_rect(p->rect, n, half, mpp, paint(Rgb{to_srgb8(c.x), to_srgb8(c.y), to_srgb8(c.z)}));
    }
  }
  return img;
}

}  // namespace wifixr::assets::campus
