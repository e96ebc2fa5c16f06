// @brief The volume's tile table (VolumeRenderer::pack_layers): half-precision bounds that still
// contain every node a bilinear lookup in the tile can touch, so the accelerated walk never skips
// a band crossing, and no looser than half rounding requires.
#include <algorithm>
#include <bit>
#include <cmath>

#include <glm/gtc/packing.hpp>
#include <gtest/gtest.h>

#include "ptf/analytic_layers.hpp"
#include "render/volume_renderer.hpp"

using namespace wifixr;

TEST(TileTable, HalfBoundsContainEveryNodeOfTheTileAndAreTight) {
  std::vector<ptf::AnalyticNetwork> nets;
  for (int i = 0; i < 6; ++i)
    nets.push_back({"n" + std::to_string(i), 1 + i, {1, 1, 1}, {{{-30.0f + 11.0f * float(i), 7.0f * float(i % 3)}, -23.0f - float(i), 2.7f}}});
  const auto layers = ptf::make_analytic_layers(nets, {-50.0f, -40.0f}, {50.0f, 45.0f}, 2.5f);
  constexpr std::uint32_t cells = 3;
  auto packed = render::VolumeRenderer::pack_layers(layers, cells);
  ASSERT_TRUE(packed.ok()) << packed.error().message();
  const auto& p = *packed;
  const std::size_t tplane = std::size_t(p.tiles_x) * p.tiles_y;
  ASSERT_EQ(p.tiles.size(), tplane * 4 * 3);
  int checked = 0;
  for (std::uint32_t ty = 0; ty < p.tiles_y; ++ty)
    for (std::uint32_t tx = 0; tx < p.tiles_x; ++tx) {
      const std::size_t t = std::size_t(ty) * p.tiles_x + tx;
      float gx = 0.0f, gy = 0.0f;
      for (std::size_t i = 0; i < nets.size(); ++i) {
        const auto& v = layers.networks[i].values_dbm;
        float lo = 1e30f, hi = -1e30f;
        for (std::uint32_t j = ty * cells; j <= std::min((ty + 1) * cells, layers.ny - 1); ++j)
          for (std::uint32_t k = tx * cells; k <= std::min((tx + 1) * cells, layers.nx - 1); ++k) {
            const float f = v[std::size_t(j) * layers.nx + k];
            lo = std::min(lo, f);
            hi = std::max(hi, f);
            if (k + 1 < layers.nx && k < (tx + 1) * cells) gx = std::max(gx, std::fabs(v[std::size_t(j) * layers.nx + k + 1] - f));
            if (j + 1 < layers.ny && j < (ty + 1) * cells) gy = std::max(gy, std::fabs(v[std::size_t(j + 1) * layers.nx + k] - f));
          }
        const std::uint32_t bits = p.tiles[tplane * 4 * (i / 4) + t * 4 + i % 4];
        const float plo = glm::unpackHalf1x16(std::uint16_t(bits & 0xffffu));
        const float phi = glm::unpackHalf1x16(std::uint16_t(bits >> 16));
        ASSERT_LE(plo, lo) << "tile " << tx << "," << ty << " network " << i;
        ASSERT_GE(phi, hi) << "tile " << tx << "," << ty << " network " << i;
        // One half ulp at most on each side (0.0625 dB for |F| in [64, 128), less above -64 dBm).
        EXPECT_LE(lo - plo, 0.0625f) << "tile " << tx << "," << ty << " network " << i;
        EXPECT_LE(phi - hi, 0.0625f) << "tile " << tx << "," << ty << " network " << i;
        ++checked;
      }
      const float bound_x = std::bit_cast<float>(p.tiles[tplane * 4 * 2 + t * 4 + 0]);
      const float bound_y = std::bit_cast<float>(p.tiles[tplane * 4 * 2 + t * 4 + 1]);
      EXPECT_GE(bound_x * layers.cell_m, gx * 0.9999f);
      EXPECT_GE(bound_y * layers.cell_m, gy * 0.9999f);
    }
  EXPECT_GT(checked, 1000);
}
