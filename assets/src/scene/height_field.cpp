// @brief HeightField: roof triangles rasterised by cell centres (barycentric test).
#include "assets/scene/height_field.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace wifixr::assets {

HeightField::HeightField(const Mesh& buildings, float cell_m) : cell_m_(cell_m) {
  if (buildings.bounds.empty()) return;
  origin_ = glm::vec2(buildings.bounds.min) - cell_m;
  nx_ = int(std::ceil((buildings.bounds.max.x - origin_.x) / cell_m)) + 2;
  ny_ = int(std::ceil((buildings.bounds.max.y - origin_.y) / cell_m)) + 2;
  heights_.assign(std::size_t(nx_) * ny_, 0.0f);
  for (std::size_t t = 0; t + 2 < buildings.indices.size(); t += 3) {
    const glm::vec3 a = buildings.vertices[buildings.indices[t]].position;
    const glm::vec3 b = buildings.vertices[buildings.indices[t + 1]].position;
    const glm::vec3 c = buildings.vertices[buildings.indices[t + 2]].position;
    const glm::vec3 n = glm::cross(b - a, c - a);
    const float len = glm::length(n);
    if (len <= 0.0f || n.z / len < 0.5f) continue;  // walls and downward faces
    const float x0 = std::min({a.x, b.x, c.x}), x1 = std::max({a.x, b.x, c.x});
    const float y0 = std::min({a.y, b.y, c.y}), y1 = std::max({a.y, b.y, c.y});
    const int i0 = std::max(0, int(std::floor((x0 - origin_.x) / cell_m))),
              i1 = std::min(nx_ - 1, int((x1 - origin_.x) / cell_m));
    const int j0 = std::max(0, int(std::floor((y0 - origin_.y) / cell_m))),
              j1 = std::min(ny_ - 1, int((y1 - origin_.y) / cell_m));
    const float area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const float px = origin_.x + (float(i) + 0.5f) * cell_m, py = origin_.y + (float(j) + 0.5f) * cell_m;
        const float w0 = ((b.x - px) * (c.y - py) - (c.x - px) * (b.y - py)) / area;
        const float w1 = ((c.x - px) * (a.y - py) - (a.x - px) * (c.y - py)) / area;
        const float w2 = 1.0f - w0 - w1;
        if (w0 < 0.0f || w1 < 0.0f || w2 < 0.0f) continue;
        float& h = heights_[std::size_t(j) * nx_ + i];
        h = std::max(h, w0 * a.z + w1 * b.z + w2 * c.z);
      }
  }
}

float HeightField::height_at(float x_m, float y_m) const {
  if (heights_.empty()) return 0.0f;
  const int i = int(std::floor((x_m - origin_.x) / cell_m_)),
            j = int(std::floor((y_m - origin_.y) / cell_m_));
  if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return 0.0f;
  return heights_[std::size_t(j) * nx_ + i];
}

}  // namespace wifixr::assets
