// @brief World files → geographic bounds; roof triangles → plan map image.
#include "assets/import/map_placement.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <glm/geometric.hpp>
#include <numbers>
#include <sstream>
#include <vector>

#include "assets/import/polygon.hpp"
#include "common/parse.hpp"
#include "generate/map_palette.hpp"
#include "import/import_util.hpp"

namespace wifixr::assets {

Result<WorldFilePlacement> read_world_file(const std::filesystem::path& path, std::uint32_t width,
                                           std::uint32_t height, const Crs& crs) {
  WIFIXR_TRY_ASSIGN(auto text, read_file(path, "file", kMaxLargeFileBytes));
  std::istringstream in(text);
  double v[6];
  std::string line;
  int n = 0;
  for (int lineno = 1; n < 6 && std::getline(in, line); ++lineno) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto x = parse_number<double>(line);
    if (!x) return fail(path.string() + ":" + std::to_string(lineno), "world file value " + x.error().reason);
    v[n++] = *x;
  }
  if (n < 6) return fail(path.string(), "a world file has 6 numbers, found " + std::to_string(n));
  const double a = v[0], d = v[1], b = v[2], e = v[3], c = v[4], f = v[5];
  if (d != 0.0 || b != 0.0)
    return fail(path.string(), "rotated world files are not supported (lines 2 and 3 must be 0)");
  if (!(a > 0.0) || !(e < 0.0))
    return fail(path.string(), "pixel sizes must be positive in x and negative in y");
  const double west = c - a / 2, north = f - e / 2;
  const double east = west + a * width, south = north + e * height;
  glm::dvec2 corner_xy[4] = {{west, south}, {east, south}, {east, north}, {west, north}};
  GeoPoint corner[4];
  for (int k = 0; k < 4; ++k) {
    auto g = crs.to_geodetic(corner_xy[k].x, corner_xy[k].y, 0.0);
    if (!g) return fail(path.string(), "image corner: " + g.error().reason);
    corner[k] = *g;
  }
  WorldFilePlacement p;
  p.bounds.south_deg = std::min(corner[0].lat_deg, corner[1].lat_deg);
  p.bounds.north_deg = std::max(corner[2].lat_deg, corner[3].lat_deg);
  p.bounds.west_deg = std::min(corner[0].lon_deg, corner[3].lon_deg);
  p.bounds.east_deg = std::max(corner[1].lon_deg, corner[2].lon_deg);
  const double box_lat[4] = {p.bounds.south_deg, p.bounds.south_deg, p.bounds.north_deg, p.bounds.north_deg};
  const double box_lon[4] = {p.bounds.west_deg, p.bounds.east_deg, p.bounds.east_deg, p.bounds.west_deg};
  const double m_per_deg = 111320.0, coslat = std::cos(corner[0].lat_deg * std::numbers::pi / 180.0);
  for (int k = 0; k < 4; ++k) {
    const double dn = (corner[k].lat_deg - box_lat[k]) * m_per_deg;
    const double de = (corner[k].lon_deg - box_lon[k]) * m_per_deg * coslat;
    p.corner_error_m = std::max(p.corner_error_m, std::hypot(dn, de));
  }
  return p;
}

GeoBounds geo_bounds_of(const EnuRect& r, const EnuFrame& frame) {
  const glm::dvec2 c = (r.min + r.max) * 0.5;
  GeoBounds b;
  b.south_deg = frame.to_geo({c.x, r.min.y, 0.0}).lat_deg;
  b.north_deg = frame.to_geo({c.x, r.max.y, 0.0}).lat_deg;
  b.west_deg = frame.to_geo({r.min.x, c.y, 0.0}).lon_deg;
  b.east_deg = frame.to_geo({r.max.x, c.y, 0.0}).lon_deg;
  return b;
}

Rgba8Image render_roof_map(const Mesh& mesh, const EnuRect& rect, int long_side_px) {
  const glm::dvec2 size = rect.max - rect.min;
  const double mpp = std::max(size.x, size.y) / long_side_px;
  const int w = std::max(1, int(std::lround(size.x / mpp))), h = std::max(1, int(std::lround(size.y / mpp)));
  std::vector<float> roof(std::size_t(w) * std::size_t(h), -1.0f);  // roof height per pixel, −1 = ground
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const glm::vec3 p0 = mesh.vertices[mesh.indices[t]].position,
                    p1 = mesh.vertices[mesh.indices[t + 1]].position,
                    p2 = mesh.vertices[mesh.indices[t + 2]].position;
    const glm::vec3 n = glm::cross(p1 - p0, p2 - p0);
    const float len = glm::length(n);
    if (!(len > 0.0f) || n.z < 0.5f * len) continue;  // roofs only: facing up
    // Pixel (i, j) has its centre at x = min.x + (i + ½)·mpp, y = max.y − (j + ½)·mpp.
    auto px = [&](glm::vec3 p) {
      return glm::dvec2((p.x - rect.min.x) / mpp - 0.5, (rect.max.y - p.y) / mpp - 0.5);
    };
    const glm::dvec2 a = px(p0), b = px(p1), c = px(p2);
    const int i0 = std::max(0, int(std::ceil(std::min({a.x, b.x, c.x})))),
              i1 = std::min(w - 1, int(std::floor(std::max({a.x, b.x, c.x}))));
    const int j0 = std::max(0, int(std::ceil(std::min({a.y, b.y, c.y})))),
              j1 = std::min(h - 1, int(std::floor(std::max({a.y, b.y, c.y}))));
    const double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (area == 0.0) continue;
    const float z = std::max({p0.z, p1.z, p2.z});
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        const glm::dvec2 q(i, j);
        const double w0 = ((b.x - q.x) * (c.y - q.y) - (b.y - q.y) * (c.x - q.x)) / area;
        const double w1 = ((c.x - q.x) * (a.y - q.y) - (c.y - q.y) * (a.x - q.x)) / area;
        if (w0 < 0 || w1 < 0 || w0 + w1 > 1) continue;
        float& cell = roof[std::size_t(j) * std::size_t(w) + std::size_t(i)];
        cell = std::max(cell, z);
      }
    }
  }
  Rgba8Image img;
  img.width = std::uint32_t(w);
  img.height = std::uint32_t(h);
  img.pixels.resize(std::size_t(w) * std::size_t(h) * 4);
  const ExtrudeColors colors;
  auto at = [&](int i, int j) {
    return (i < 0 || j < 0 || i >= w || j >= h) ? -1.0f
                                                : roof[std::size_t(j) * std::size_t(w) + std::size_t(i)];
  };
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const float z = at(i, j);
      campus::Rgb c = campus::kMapLawn;
      if (z >= 0.0f) {
        const bool edge = std::abs(at(i - 1, j) - z) > 0.5f || std::abs(at(i + 1, j) - z) > 0.5f ||
                          std::abs(at(i, j - 1) - z) > 0.5f || std::abs(at(i, j + 1) - z) > 0.5f;
        const glm::vec3 lin = colors.roof * campus::roof_map_shade(z);
        c = edge ? campus::kMapBuildingOutline
                 : campus::Rgb{campus::to_srgb8(lin.x), campus::to_srgb8(lin.y), campus::to_srgb8(lin.z)};
      }
      std::uint8_t* p = &img.pixels[(std::size_t(j) * std::size_t(w) + std::size_t(i)) * 4];
      p[0] = c.r;
      p[1] = c.g;
      p[2] = c.b;
      p[3] = 255;
    }
  }
  return img;
}

}  // namespace wifixr::assets
