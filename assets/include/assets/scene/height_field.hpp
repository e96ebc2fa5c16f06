/// @brief Building heights on a ground grid, for "is this spot inside a building?" queries.
///
/// Rasterises every upward-facing triangle (roofs) of a buildings mesh onto a regular ENU grid
/// and keeps the highest roof per cell. Ground (no building) is 0. Used by teleport (never land
/// inside a building) and by the probe.
#pragma once

#include <cstdint>
#include <glm/vec2.hpp>
#include <vector>

#include "assets/scene/mesh.hpp"

namespace wifixr::assets {

class HeightField {
 public:
  HeightField() = default;
  /// `cell_m`: grid spacing in metres (1 m resolves campus walls well enough).
  HeightField(const Mesh& buildings, float cell_m = 1.0f);

  /// Roof height (ENU z, metres) of the building covering (x, y), or 0 where there is none or
  /// outside the grid.
  [[nodiscard]] float height_at(float x_m, float y_m) const;

  [[nodiscard]] glm::ivec2 size() const { return {nx_, ny_}; }

 private:
  glm::vec2 origin_{0.0f};
  float cell_m_ = 1.0f;
  int nx_ = 0, ny_ = 0;
  std::vector<float> heights_;
};

}  // namespace wifixr::assets
