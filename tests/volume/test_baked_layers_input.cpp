// @brief The bake's layers file → volume input: values, grid and confidence carried over; selection and
// limits.
#include <gtest/gtest.h>

#include <limits>

#include "render/baked_layers_input.hpp"

using namespace wifixr;

namespace {
assets::BakedLayers baked(int layers) {
  assets::BakedLayers b;
  b.grid.x0_m = -10.0;
  b.grid.y0_m = -20.0;
  b.grid.cell_m = 5.0;
  b.grid.nx = 3;
  b.grid.ny = 2;
  b.mask_distance_m = 30.0;
  for (int l = 0; l < layers; ++l) {
    assets::LayerInfo info;
    info.key = "net" + std::to_string(l) + "/ch" + std::to_string(1 + l);
    info.channel = 1 + l;
    b.layers.push_back(info);
    for (std::size_t k = 0; k < b.grid.count(); ++k) {
      b.values_dbm.push_back(-60.0f - float(l) - float(k));
      b.distance_m.push_back(float(k) * 15.0f);  // 0, 15, 30, 45, 60, 75 m
    }
  }
  return b;
}
}  // namespace

TEST(BakedLayersInput, CopiesGridValuesAndConfidence) {
  const auto b = baked(2);
  auto l = render::layers_from_bake(b, {}, "campus.wfl");
  ASSERT_TRUE(l.ok()) << l.error().message();
  EXPECT_EQ(l->nx, 3u);
  EXPECT_EQ(l->ny, 2u);
  EXPECT_EQ(l->cell_m, 5.0f);
  EXPECT_EQ(l->origin_enu_m, glm::vec2(-10.0f, -20.0f));
  ASSERT_EQ(l->networks.size(), 2u);
  EXPECT_EQ(l->networks[1].name, "net1/ch2");
  EXPECT_EQ(l->networks[1].channel, 2);
  EXPECT_EQ(l->networks[1].values_dbm[4], -65.0f);
  // Within the mask distance: 1; at 1.5x: 0.5; at 2x and beyond: 0.
  const auto& c = l->networks[0].confidence;
  ASSERT_EQ(c.size(), 6u);
  EXPECT_EQ(c[0], 1.0f);
  EXPECT_EQ(c[2], 1.0f);
  EXPECT_FLOAT_EQ(c[3], 0.5f);
  EXPECT_EQ(c[4], 0.0f);
  EXPECT_EQ(c[5], 0.0f);
  // Bilinear sampling sees the same node positions as the bake: node (1, 1) at (-5, -15).
  EXPECT_FLOAT_EQ(l->sample(0, {-5.0f, -15.0f}), -64.0f);
}

TEST(BakedLayersInput, SelectionAndTheEightNetworkLimit) {
  const auto b = baked(10);
  auto all = render::layers_from_bake(b, {}, "campus.wfl");
  ASSERT_FALSE(all.ok());
  EXPECT_NE(all.error().message().find("at most 8"), std::string::npos);
  EXPECT_NE(all.error().message().find("net9/ch10"), std::string::npos) << "the message lists the keys";
  auto some = render::layers_from_bake(b, {"net7/ch8", "2"}, "campus.wfl");
  ASSERT_TRUE(some.ok()) << some.error().message();
  ASSERT_EQ(some->networks.size(), 2u);
  EXPECT_EQ(some->networks[0].name, "net7/ch8");
  EXPECT_EQ(some->networks[1].name, "net2/ch3");
  auto missing = render::layers_from_bake(b, {"eduroam"}, "campus.wfl");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().where, "campus.wfl");
}

TEST(BakedLayersInput, NonFiniteValuesAreRefused) {
  auto b = baked(1);
  b.values_dbm[3] = std::numeric_limits<float>::quiet_NaN();
  auto l = render::layers_from_bake(b, {}, "campus.wfl");
  ASSERT_FALSE(l.ok());
  EXPECT_NE(l.error().message().find("not finite"), std::string::npos);
}
