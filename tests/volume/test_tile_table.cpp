// @brief The volume's lookup tables (VolumeRenderer::pack_layers): the tile table's half-precision
// bounds still contain every node a bilinear lookup in the tile can touch (so the accelerated walk
// never skips a band crossing) and are no looser than half rounding requires, and its all-network
// bounds (per tile and per 4x4-tile block) are the extremes of the per-network ones; the gradient
// table returns the shader's former four-lookup gradient.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <glm/gtc/packing.hpp>

#include "ptf/analytic_layers.hpp"
#include "render/volume_renderer.hpp"

using namespace wifixr;

TEST(TileTable, HalfBoundsContainEveryNodeOfTheTileAndAreTight) {
  std::vector<ptf::AnalyticNetwork> nets;
  for (int i = 0; i < 6; ++i)
    nets.push_back({"n" + std::to_string(i),
                    1 + i,
                    {1, 1, 1},
                    {{{-30.0f + 11.0f * float(i), 7.0f * float(i % 3)}, -23.0f - float(i), 2.7f}}});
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
      float min_lo = 1e30f, max_hi = -1e30f;  // extremes of the per-network half bounds
      for (std::size_t i = 0; i < nets.size(); ++i) {
        const auto& v = layers.networks[i].values_dbm;
        float lo = 1e30f, hi = -1e30f;
        for (std::uint32_t j = ty * cells; j <= std::min((ty + 1) * cells, layers.ny - 1); ++j)
          for (std::uint32_t k = tx * cells; k <= std::min((tx + 1) * cells, layers.nx - 1); ++k) {
            const float f = v[std::size_t(j) * layers.nx + k];
            lo = std::min(lo, f);
            hi = std::max(hi, f);
            if (k + 1 < layers.nx && k < (tx + 1) * cells)
              gx = std::max(gx, std::fabs(v[std::size_t(j) * layers.nx + k + 1] - f));
            if (j + 1 < layers.ny && j < (ty + 1) * cells)
              gy = std::max(gy, std::fabs(v[std::size_t(j + 1) * layers.nx + k] - f));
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
        min_lo = std::min(min_lo, plo);
        max_hi = std::max(max_hi, phi);
      }
      // The all-network bounds a variant with every network shown walks with: exactly the extremes
      // of the per-network halves, so it walks like the generic pipeline.
      const std::uint32_t all = p.tiles[tplane * 4 * 2 + t * 4 + 2];
      EXPECT_EQ(glm::unpackHalf1x16(std::uint16_t(all & 0xffffu)), min_lo) << "tile " << tx << "," << ty;
      EXPECT_EQ(glm::unpackHalf1x16(std::uint16_t(all >> 16)), max_hi) << "tile " << tx << "," << ty;
      const float bound_x = std::bit_cast<float>(p.tiles[tplane * 4 * 2 + t * 4 + 0]);
      const float bound_y = std::bit_cast<float>(p.tiles[tplane * 4 * 2 + t * 4 + 1]);
      EXPECT_GE(bound_x * layers.cell_m, gx * 0.9999f);
      EXPECT_GE(bound_y * layers.cell_m, gy * 0.9999f);
    }
  EXPECT_GT(checked, 1000);
  // Component w: the bounds of the 4x4-tile block, the extremes of its tiles' all-network bounds,
  // which the walk's block skip relies on.
  const auto half = [](std::uint32_t bits) { return glm::unpackHalf1x16(std::uint16_t(bits)); };
  int blocks = 0;
  for (std::uint32_t by = 0; by < p.tiles_y; by += 4)
    for (std::uint32_t bx = 0; bx < p.tiles_x; bx += 4) {
      float lo = 1e30f, hi = -1e30f;
      for (std::uint32_t ty = by; ty < std::min(by + 4, p.tiles_y); ++ty)
        for (std::uint32_t tx = bx; tx < std::min(bx + 4, p.tiles_x); ++tx) {
          const std::uint32_t all = p.tiles[tplane * 4 * 2 + (std::size_t(ty) * p.tiles_x + tx) * 4 + 2];
          lo = std::min(lo, half(all & 0xffffu));
          hi = std::max(hi, half(all >> 16));
        }
      for (std::uint32_t ty = by; ty < std::min(by + 4, p.tiles_y); ++ty)
        for (std::uint32_t tx = bx; tx < std::min(bx + 4, p.tiles_x); ++tx) {
          const std::uint32_t block = p.tiles[tplane * 4 * 2 + (std::size_t(ty) * p.tiles_x + tx) * 4 + 3];
          ASSERT_EQ(half(block & 0xffffu), lo) << "tile " << tx << "," << ty;
          ASSERT_EQ(half(block >> 16), hi) << "tile " << tx << "," << ty;
        }
      ++blocks;
    }
  EXPECT_GT(blocks, 4);
}

// The gradient table (one linear fetch per two networks in the shader) returns, anywhere in the
// grid, the central difference at ±half a cell of the bilinear field that it replaces — exact
// because that difference is bilinear between half-cell nodes — up to its half precision.
TEST(GradientTable, BilinearLookupEqualsTheHalfCellCentralDifferenceEverywhere) {
  std::vector<ptf::AnalyticNetwork> nets = {{"a", 1, {1, 1, 1}, {{{-12.0f, 4.0f}, -24.0f, 2.6f}}},
                                            {"b", 6, {1, 1, 1}, {{{18.0f, -9.0f}, -27.0f, 2.9f}}},
                                            {"c", 11, {1, 1, 1}, {{{3.0f, 20.0f}, -22.0f, 2.4f}}}};
  const auto layers = ptf::make_analytic_layers(nets, {-40.0f, -30.0f}, {40.0f, 35.0f}, 2.0f);
  auto packed = render::VolumeRenderer::pack_layers(layers, 2);
  ASSERT_TRUE(packed.ok()) << packed.error().message();
  const auto& p = *packed;
  const std::uint32_t nx = layers.nx, ny = layers.ny, gx_n = 2 * nx - 1, gy_n = 2 * ny - 1;
  ASSERT_EQ(p.gradient_layers, 2u);
  ASSERT_EQ(p.gradient.size(), std::size_t(gx_n) * gy_n * 4 * 2);
  const auto field = [&](std::size_t i, float x, float y) {  // node units
    return double(layers.sample(i, layers.origin_enu_m + layers.cell_m * glm::vec2(x, y)));
  };
  const auto table = [&](std::size_t i, int c, float x, float y) {  // bilinear on the half-cell grid
    const float u = 2.0f * x, w = 2.0f * y;
    const auto a0 = std::min(std::uint32_t(u), gx_n - 2), b0 = std::min(std::uint32_t(w), gy_n - 2);
    const float fu = u - float(a0), fw = w - float(b0);
    const std::size_t plane = std::size_t(gx_n) * gy_n * 4 * (i / 2);
    const auto at = [&](std::uint32_t a, std::uint32_t b) {
      return double(
          glm::unpackHalf1x16(p.gradient[plane + (std::size_t(b) * gx_n + a) * 4 + 2 * (i % 2) + c]));
    };
    return (1 - fw) * ((1 - fu) * at(a0, b0) + fu * at(a0 + 1, b0)) +
           fw * ((1 - fu) * at(a0, b0 + 1) + fu * at(a0 + 1, b0 + 1));
  };
  std::uint32_t state = 7u;
  const auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return float(state >> 8) / float(1u << 24);
  };
  double worst = 0.0, largest = 0.0;
  for (int s = 0; s < 4000; ++s) {
    const float x = next() * float(nx - 1), y = next() * float(ny - 1);
    for (std::size_t i = 0; i < nets.size(); ++i) {
      const double gx = (field(i, x + 0.5f, y) - field(i, x - 0.5f, y)) / layers.cell_m;
      const double gy = (field(i, x, y + 0.5f) - field(i, x, y - 0.5f)) / layers.cell_m;
      largest = std::max({largest, std::fabs(gx), std::fabs(gy)});
      const double err = std::max(std::fabs(table(i, 0, x, y) - gx), std::fabs(table(i, 1, x, y) - gy));
      worst = std::max(worst, err / std::max(1.0, std::max(std::fabs(gx), std::fabs(gy))));
    }
  }
  EXPECT_GT(largest, 1.0) << "the fields must be steep enough somewhere to test anything";
  EXPECT_LT(worst, 2e-3) << "relative to max(1 dB/m, |gradient|)";
}
