// @brief Building and tree meshes for the synthetic campus.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "generate/campus_layout.hpp"

namespace wifixr::assets::campus {
namespace {

/// Appends a planar quad with its own four vertices (flat normal), wound so that its front face
/// (counter-clockwise) looks along `outward`.
void add_quad(Mesh& mesh, glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 p3, glm::vec3 outward,
              glm::vec3 color) {
  if (glm::dot(glm::cross(p1 - p0, p2 - p0), outward) < 0.0f) std::swap(p1, p3);
  const auto base = std::uint32_t(mesh.vertices.size());
  for (const glm::vec3& p : {p0, p1, p2, p3}) {
    mesh.vertices.push_back(MeshVertex{p, outward, color});
    mesh.bounds.extend(p);
  }
  mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

void add_building(Mesh& mesh, const Building& b) {
  // The footprint on a grid of every part edge: each cell takes the tallest part over it, so L,
  // U and courtyard shapes (and wings of different heights) come out as closed solids without
  // overlapping faces: a roof per filled cell, a wall wherever a cell stands above its neighbour.
  std::vector<double> xs, ys;
  for (const auto& p : b.parts) {
    xs.insert(xs.end(), {p.rect.x0, p.rect.x1});
    ys.insert(ys.end(), {p.rect.y0, p.rect.y1});
  }
  std::sort(xs.begin(), xs.end());
  std::sort(ys.begin(), ys.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  const int nx = int(xs.size()) - 1, ny = int(ys.size()) - 1;
  std::vector<double> h(std::size_t(nx * ny), 0.0);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const glm::dvec2 c{(xs[std::size_t(i)] + xs[std::size_t(i + 1)]) / 2,
                         (ys[std::size_t(j)] + ys[std::size_t(j + 1)]) / 2};
      for (const auto& p : b.parts) {
        if (p.rect.contains(c)) h[std::size_t(j * nx + i)] = std::max(h[std::size_t(j * nx + i)], p.height_m);
      }
    }
  }
  auto height = [&](int i, int j) {
    return (i < 0 || j < 0 || i >= nx || j >= ny) ? 0.0 : h[std::size_t(j * nx + i)];
  };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const float z = float(height(i, j));
      if (z <= 0.0f) continue;
      const float x0 = float(xs[std::size_t(i)]), x1 = float(xs[std::size_t(i + 1)]);
      const float y0 = float(ys[std::size_t(j)]), y1 = float(ys[std::size_t(j + 1)]);
      add_quad(mesh, {x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}, {0, 0, 1}, b.roof_rgb);
      struct Side {
        int di, dj;
        glm::vec3 a, b, n;
      };
      const Side sides[] = {{1, 0, {x1, y0, 0}, {x1, y1, 0}, {1, 0, 0}},
                            {-1, 0, {x0, y1, 0}, {x0, y0, 0}, {-1, 0, 0}},
                            {0, 1, {x1, y1, 0}, {x0, y1, 0}, {0, 1, 0}},
                            {0, -1, {x0, y0, 0}, {x1, y0, 0}, {0, -1, 0}}};
      for (const Side& s : sides) {
        const float zn = float(height(i + s.di, j + s.dj));
        if (zn >= z) continue;
        const glm::vec3 lo(0, 0, zn), hi(0, 0, z);
        add_quad(mesh, s.a + lo, s.b + lo, s.b + hi, s.a + hi, s.n, b.wall_rgb);
      }
    }
  }
}

}  // namespace

Mesh building_mesh(const Layout& layout) {
  Mesh mesh;
  for (const auto& b : layout.buildings) add_building(mesh, b);
  return mesh;
}

Mesh tree_model_mesh() {
  Mesh m;
  constexpr float kPi = std::numbers::pi_v<float>;
  const glm::vec3 bark{0.20f, 0.11f, 0.05f};
  // Trunk: an open 8-sided cylinder, hidden at the top inside the crown.
  constexpr int kTrunkSides = 8;
  constexpr float kTrunkR = 0.04f, kTrunkTop = 0.40f;
  for (int k = 0; k <= kTrunkSides; ++k) {
    const float a = 2.0f * kPi * float(k % kTrunkSides) / kTrunkSides;
    const glm::vec3 n(std::cos(a), std::sin(a), 0.0f);
    for (float z : {0.0f, kTrunkTop}) {
      const glm::vec3 p(kTrunkR * n.x, kTrunkR * n.y, z);
      m.vertices.push_back({p, n, bark});
      m.bounds.extend(p);
    }
  }
  for (std::uint32_t k = 0; k < kTrunkSides; ++k) {
    const std::uint32_t a = 2 * k, b = 2 * k + 2;
    m.indices.insert(m.indices.end(), {a, b, b + 1, a, b + 1, a + 1});
  }
  // Crown: an ellipsoid, horizontal radius 0.5 (unit diameter), from z = 0.24 to z = 1.
  constexpr int kSeg = 12, kRings = 8;  // even, so a ring lies on the equator
  constexpr float kR = 0.5f, kCz = 0.62f, kRz = 0.38f;
  const auto first = std::uint32_t(m.vertices.size());
  for (int r = 0; r <= kRings; ++r) {
    const float phi = kPi * float(r) / kRings;  // 0 at the top
    for (int s = 0; s <= kSeg; ++s) {
      const float th = 2.0f * kPi * float(s % kSeg) / kSeg;
      const glm::vec3 d(std::sin(phi) * std::cos(th), std::sin(phi) * std::sin(th), std::cos(phi));
      const glm::vec3 p(kR * d.x, kR * d.y, kCz + kRz * d.z);
      const glm::vec3 n = glm::normalize(glm::vec3(d.x / kR, d.y / kR, d.z / kRz));
      // Sunlit top slightly lighter than the shaded underside.
      const float t = 0.5f + 0.5f * d.z;
      const glm::vec3 leaf = glm::vec3(0.07f, 0.20f, 0.05f) * (1.0f - t) + glm::vec3(0.13f, 0.32f, 0.08f) * t;
      m.vertices.push_back({p, n, leaf});
      m.bounds.extend(p);
    }
  }
  const std::uint32_t row = kSeg + 1;
  for (std::uint32_t r = 0; r < std::uint32_t(kRings); ++r) {
    for (std::uint32_t s = 0; s < std::uint32_t(kSeg); ++s) {
      const std::uint32_t a = first + r * row + s, b = a + row;
      // Outward (counter-clockwise seen from outside); the pole rows would be degenerate.
      if (r != 0) m.indices.insert(m.indices.end(), {a, b, a + 1});
      if (r + 1 != std::uint32_t(kRings)) m.indices.insert(m.indices.end(), {a + 1, b, b + 1});
    }
  }
  return m;
}

}  // namespace wifixr::assets::campus
