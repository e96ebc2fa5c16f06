/// @brief CPU triangle meshes in the ENU frame, as the renderer uploads them.
#pragma once

#include <cstdint>
#include <glm/common.hpp>
#include <glm/vec3.hpp>
#include <limits>
#include <vector>

namespace wifixr::assets {

/// Axis-aligned box, metres in whatever frame its owner states. Empty when min > max.
struct Bounds3 {
  glm::vec3 min{std::numeric_limits<float>::max()};
  glm::vec3 max{std::numeric_limits<float>::lowest()};

  [[nodiscard]] bool empty() const { return min.x > max.x; }
  void extend(const glm::vec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
};

/// One vertex: position (ENU metres, or model metres for instanced meshes), unit normal in the
/// same frame, and linear-RGB base colour in [0, 1]. Layout is what render/ uploads as is.
struct MeshVertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
  glm::vec3 color{0.8f};
};

/// An indexed triangle list (counter-clockwise front faces seen from outside).
struct Mesh {
  std::vector<MeshVertex> vertices;
  std::vector<std::uint32_t> indices;  ///< 3 per triangle, each < vertices.size()
  Bounds3 bounds;                      ///< of all vertex positions

  [[nodiscard]] std::size_t triangle_count() const { return indices.size() / 3; }
};

}  // namespace wifixr::assets
