// @brief Hand-built test scenes.
#include "test_scenes.hpp"

#include <array>

namespace wifixr::test {

void append_box(assets::Mesh& mesh, glm::vec3 lo, glm::vec3 hi, glm::vec3 color) {
  struct Face {
    glm::vec3 n;
    std::array<glm::vec3, 4> p;  // CCW seen from outside
  };
  const std::array<Face, 6> faces = {{
      {{1, 0, 0}, {{{hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, hi.y, hi.z}, {hi.x, lo.y, hi.z}}}},
      {{-1, 0, 0}, {{{lo.x, hi.y, lo.z}, {lo.x, lo.y, lo.z}, {lo.x, lo.y, hi.z}, {lo.x, hi.y, hi.z}}}},
      {{0, 1, 0}, {{{hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z}, {lo.x, hi.y, hi.z}, {hi.x, hi.y, hi.z}}}},
      {{0, -1, 0}, {{{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z}, {lo.x, lo.y, hi.z}}}},
      {{0, 0, 1}, {{{lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}}}},
      {{0, 0, -1}, {{{lo.x, hi.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, lo.y, lo.z}, {lo.x, lo.y, lo.z}}}},
  }};
  for (const auto& f : faces) {
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    for (const auto& p : f.p) {
      mesh.vertices.push_back({p, f.n, color});
      mesh.bounds.extend(p);
    }
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + i);
  }
}

assets::Scene make_test_scene(assets::Mesh buildings, float half_size_m) {
  assets::Scene scene;
  scene.manifest.sky.sun_azimuth_deg = 135.0;
  scene.manifest.sky.sun_elevation_deg = 45.0;
  scene.buildings = std::move(buildings);
  const float h = half_size_m;
  scene.map.corners_enu_m = {glm::vec3(-h, -h, 0), glm::vec3(h, -h, 0), glm::vec3(h, h, 0),
                             glm::vec3(-h, h, 0)};
  auto& img = scene.map.image;
  img.width = img.height = 64;
  img.pixels.resize(64 * 64 * 4);
  for (std::uint32_t y = 0; y < 64; ++y)
    for (std::uint32_t x = 0; x < 64; ++x) {
      const bool dark = ((x / 8) + (y / 8)) % 2 == 0;
      std::uint8_t* p = &img.pixels[(y * 64 + x) * 4];
      p[0] = dark ? 60 : 200, p[1] = dark ? 120 : 210, p[2] = dark ? 60 : 190, p[3] = 255;
    }
  return scene;
}

}  // namespace wifixr::test
