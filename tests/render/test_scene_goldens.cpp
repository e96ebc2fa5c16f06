// @brief Golden images of the scene passes (paper Fig. 1 a–d) on the generated default campus.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "assets/scene/scene.hpp"
#include "generated_campus.hpp"
#include "golden_image.hpp"
#include "render/frame_ring.hpp"
#include "render/render_target.hpp"
#include "render/scene_renderer.hpp"
#include "vulkan_fixture.hpp"

using namespace wifixr;

namespace {

class SceneGoldens : public test::VulkanTest {
 protected:
  static void SetUpTestSuite() {
    campus_ = new test::GeneratedCampus("golden-campus");
    scene_ = campus_->scene();
  }
  static void TearDownTestSuite() {
    delete campus_;
    campus_ = nullptr;
    scene_ = nullptr;
  }
  void SetUp() override {
    test::VulkanTest::SetUp();
    ASSERT_NE(scene_, nullptr) << "the default campus did not generate or load";
  }

  // A fixed oblique overview from the south-west, 300 m up, over the campus centre.
  assets::Rgba8Image render(const render::ScenePasses& passes, glm::vec3 eye = {-420, -520, 300},
                            glm::vec3 target_enu = {0, 0, 0}, bool cull_trees = true,
                            render::SceneStats* stats = nullptr) {
    render::SceneRenderer renderer(ctx(), *scene_);
    renderer.set_tree_culling(cull_trees);
    render::OffscreenTarget target(ctx(), {kWidth, kHeight});
    render::FrameRing frames(ctx());
    const auto view =
        render::look_at_view(eye, target_enu, render::symmetric_fov(55.0f, float(kWidth) / float(kHeight)));
    render::render_once(frames, renderer, view, target.ref(), passes);
    if (stats) *stats = renderer.last_stats();
    return target.read_color();
  }

  static constexpr std::uint32_t kWidth = 384, kHeight = 288;
  static test::GeneratedCampus* campus_;
  static const assets::Scene* scene_;
};
test::GeneratedCampus* SceneGoldens::campus_ = nullptr;
const assets::Scene* SceneGoldens::scene_ = nullptr;

// Lavapipe is deterministic for a given build; the tolerance absorbs LLVM codegen differences
// between Mesa point releases (rounding of the last bit in lighting, mip selection).
const test::ImageTolerance kTolerance{4, 0.003};

}  // namespace

// The sky from the ground, facing the sun (azimuth and elevation from the manifest) with the
// horizon in view: gradient, sun disc and glow.
TEST_F(SceneGoldens, SkyOnly) {
  const double az = glm::radians(scene_->manifest.sky.sun_azimuth_deg);
  const double el = glm::radians(scene_->manifest.sky.sun_elevation_deg - 15.0);
  const glm::vec3 eye(0, 0, 2);
  const glm::vec3 ahead =
      eye + 100.0f * glm::vec3(std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), std::sin(el));
  EXPECT_TRUE(test::matches_golden(render({true, false, false, false}, eye, ahead), "scene_sky", kTolerance));
}
TEST_F(SceneGoldens, BuildingsOnly) {
  EXPECT_TRUE(test::matches_golden(render({false, true, false, false}), "scene_buildings", kTolerance));
}
TEST_F(SceneGoldens, MapOnly) {
  EXPECT_TRUE(test::matches_golden(render({false, false, true, false}), "scene_map", kTolerance));
}
TEST_F(SceneGoldens, TreesOnly) {
  EXPECT_TRUE(test::matches_golden(render({false, false, false, true}), "scene_trees", kTolerance));
}
TEST_F(SceneGoldens, AllFourPasses) {
  EXPECT_TRUE(test::matches_golden(render({}), "scene_all", kTolerance));
}

// The sky is drawn last, only where the other passes left the depth empty: every pixel is the
// sky's where no geometry was drawn and the geometry's elsewhere, exactly as with the sky first.
TEST_F(SceneGoldens, SkyFillsExactlyThePixelsNoGeometryCovers) {
  const auto all = render({});
  const auto geometry = render({false, true, true, true});
  const auto sky = render({true, false, false, false});
  std::size_t sky_pixels = 0, mismatched = 0;
  for (std::size_t i = 0; i < std::size_t{kWidth} * kHeight; ++i) {
    const std::uint8_t* g = &geometry.pixels[i * 4];
    const bool empty = g[0] == 0 && g[1] == 0 && g[2] == 0;  // the clear colour
    const auto& want = empty ? sky : geometry;
    sky_pixels += empty ? 1 : 0;
    for (int c = 0; c < 4; ++c) mismatched += all.pixels[i * 4 + c] != want.pixels[i * 4 + c] ? 1 : 0;
  }
  EXPECT_GT(sky_pixels, std::size_t{kWidth} * kHeight / 20) << "the overview should show some sky";
  EXPECT_EQ(mismatched, 0u);
}

// Trees outside every view are not drawn, and culling changes no pixel: a planner's eye on the
// avenue has most of the campus's trees behind or beside it.
TEST_F(SceneGoldens, TreesOutsideTheViewAreCulledWithoutChangingAPixel) {
  const glm::vec3 eye(8, -200, 1.7f), ahead(-30, -87, 12);
  render::SceneStats culled{}, every{};
  const auto with_culling = render({false, false, false, true}, eye, ahead, true, &culled);
  const auto without = render({false, false, false, true}, eye, ahead, false, &every);
  EXPECT_EQ(every.tree_instances, scene_->trees.size());
  EXPECT_GT(culled.tree_instances, 0u);
  EXPECT_LT(culled.tree_instances, scene_->trees.size() / 2);
  EXPECT_EQ(with_culling.pixels, without.pixels);
  // Looking straight up from 100 m above the avenue no tree is in view.
  const glm::vec3 high(8, -200, 100);
  render::SceneStats up{};
  (void)render({false, false, false, true}, high, high + glm::vec3(0.01f, 0.0f, 100.0f), true, &up);
  EXPECT_EQ(up.tree_instances, 0u);
}

namespace {

// How two renders of one tree differ: over the pixels either covers (not the black clear colour),
// the share whose worst channel differs by more than `channel`, and the mean absolute difference.
// The card-against-mesh tolerance: at most 7% of the tree's pixels (the silhouette's steps)
// differ by more than 32 levels in a channel, and the mean difference over the tree stays under 7
// levels of 255.
constexpr int kTreeCardChannel = 32;
constexpr double kTreeCardShare = 0.07, kTreeCardMean = 7.0;

struct TreeDifference {
  std::size_t covered = 0, beyond = 0;
  double mean_abs = 0.0;
};
TreeDifference tree_difference(const assets::Rgba8Image& a, const assets::Rgba8Image& b, int channel) {
  TreeDifference d;
  double sum = 0.0;
  for (std::size_t i = 0; i + 3 < a.pixels.size(); i += 4) {
    const bool in_a = a.pixels[i] | a.pixels[i + 1] | a.pixels[i + 2];
    const bool in_b = b.pixels[i] | b.pixels[i + 1] | b.pixels[i + 2];
    if (!in_a && !in_b) continue;
    ++d.covered;
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int diff = std::abs(int(a.pixels[i + c]) - int(b.pixels[i + c]));
      worst = std::max(worst, diff);
      sum += diff / 3.0;
    }
    d.beyond += worst > channel ? 1 : 0;
  }
  d.mean_abs = d.covered ? sum / double(d.covered) : 0.0;
  return d;
}

}  // namespace

// No popping: one tree rendered as the mesh and as its card at the switch (just nearer and just
// farther), from eye level to nearly overhead and between two captures' elevations, differs only
// at a few silhouette pixels. Two focal lengths: 277 px (this suite's 55° over 288 rows, the
// shortest of the project's views at a real size: the walkthrough's eyes have ~316 px), where the
// size on screen decides (the tree is TreeLod::switch_px tall there), and 84 px (the stereo walk
// test's 192² eyes), where the distance in heights does (the tree is ~14 px tall there).
TEST_F(SceneGoldens, TreeCardMatchesTheMeshAtTheSwitch) {
  constexpr std::uint32_t kSize = 96;
  assets::Scene one = *scene_;
  const render::TreeLod lod;
  int compared = 0;
  for (const float focal_px : {277.0f, 84.0f})
    for (const float elevation_deg : {1.0f, 11.25f, 26.0f, 48.75f, 75.0f}) {
      for (const std::size_t index : {std::size_t{0}, scene_->trees.size() / 2}) {
        const float fov_deg = glm::degrees(2.0f * std::atan(0.5f * float(kSize) / focal_px));
        const assets::TreeInstance tree = scene_->trees[index];
        one.trees = {tree};
        const glm::vec3 centre = tree.base_enu_m + glm::vec3(0.0f, 0.0f, 0.5f * tree.height_m);
        // The switch: where the size on screen reaches switch_px or the distance min_distance_heights.
        const float dist = tree.height_m * std::max(focal_px / lod.switch_px, lod.min_distance_heights);
        const float el = glm::radians(elevation_deg), az = glm::radians(35.0f);
        const glm::vec3 eye =
            centre + dist * glm::vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
        render::SceneRenderer renderer(ctx(), one);
        render::OffscreenTarget target(ctx(), {kSize, kSize});
        render::FrameRing frames(ctx());
        const auto view = render::look_at_view(eye, centre, render::symmetric_fov(fov_deg, 1.0f));
        auto draw = [&](float scale) {  // scale < 1: the mesh, > 1: the card, at the same distance
          renderer.set_tree_lod({true, scale * lod.switch_px, lod.min_distance_heights / scale});
          render::render_once(frames, renderer, view, target.ref(), {false, false, false, true});
          return target.read_color();
        };
        // Just nearer and just farther than the switch: the tree's size on screen hardly changes.
        const auto mesh = draw(0.99f);
        ASSERT_EQ(renderer.last_stats().tree_meshes, 1u);
        const auto card = draw(1.01f);
        ASSERT_EQ(renderer.last_stats().tree_cards, 1u);
        const auto d = tree_difference(card, mesh, kTreeCardChannel);
        const double share = double(d.beyond) / double(std::max<std::size_t>(d.covered, 1));
        char name[64];
        std::snprintf(name, sizeof name, "tree_card_f%d_el%02d_tree%zu", int(focal_px), int(elevation_deg),
                      index);
        EXPECT_GT(d.covered, 50u) << name << ": the tree should be in view";
        EXPECT_LE(share, kTreeCardShare) << name << ": " << d.beyond << " of " << d.covered
                                         << " pixels differ by more than " << kTreeCardChannel;
        EXPECT_LE(d.mean_abs, kTreeCardMean) << name;
        if (share > kTreeCardShare || d.mean_abs > kTreeCardMean)
          (void)test::matches_image(card, mesh, name, {});
        ++compared;
      }
    }
  EXPECT_EQ(compared, 20);
}

// On the avenue, the trees nearer than the switch are meshes and the rest cards; with the LOD off
// every drawn tree is the mesh. Each tree is drawn once in this one view.
TEST_F(SceneGoldens, DistantTreesAreCardsAndNearOnesMeshes) {
  const glm::vec3 eye(8, -200, 1.7f), ahead(-30, -87, 12);
  render::SceneRenderer renderer(ctx(), *scene_);
  render::OffscreenTarget target(ctx(), {kWidth, kHeight});
  render::FrameRing frames(ctx());
  const auto view =
      render::look_at_view(eye, ahead, render::symmetric_fov(55.0f, float(kWidth) / float(kHeight)));
  render::render_once(frames, renderer, view, target.ref(), {false, false, false, true});
  const render::SceneStats with_lod = renderer.last_stats();
  EXPECT_GT(with_lod.tree_meshes, 0u);
  EXPECT_GT(with_lod.tree_cards, 4 * with_lod.tree_meshes);
  EXPECT_EQ(with_lod.tree_meshes + with_lod.tree_cards, with_lod.tree_instances);
  renderer.set_tree_lod({false, render::TreeLod{}.switch_px});
  render::render_once(frames, renderer, view, target.ref(), {false, false, false, true});
  const render::SceneStats without = renderer.last_stats();
  EXPECT_EQ(without.tree_cards, 0u);
  EXPECT_EQ(without.tree_meshes, with_lod.tree_instances);
}

// Each view chooses mesh or card for itself, and a multiview pass gives the pixels of one pass per
// view. The two views look north along one line, 40 m apart (farther than any eye separation, so
// that trees are a mesh in the nearer view and a card in the farther one), at 48 of the campus's
// trees set out in a grid in front of them, every one wholly inside both views (lavapipe
// mis-renders clipped primitives under multiview: docs/STEREO.md).
TEST_F(SceneGoldens, EachViewChoosesItsTreesLevelOfDetailAndMultiviewMatchesPerView) {
  assets::Scene grid = *scene_;
  grid.trees.clear();
  for (int row = 0; row < 8; ++row)
    for (int col = -3; col < 3; ++col) {
      assets::TreeInstance t = scene_->trees[grid.trees.size() * 37 % scene_->trees.size()];
      const float y = 40.0f + 22.0f * float(row);
      t.base_enu_m = {(float(col) + 0.5f) * 0.12f * y, y, 0.0f};
      grid.trees.push_back(t);
    }
  const auto fov = render::symmetric_fov(55.0f, float(kWidth) / float(kHeight));
  const std::array<render::View, 2> views = {render::look_at_view({0, 0, 5}, {0, 100, 5}, fov),
                                             render::look_at_view({0, -40, 5}, {0, 100, 5}, fov)};
  render::SceneRenderer renderer(ctx(), grid);
  render::FrameRing frames(ctx());
  std::array<assets::Rgba8Image, 2> per_view;
  std::array<render::SceneStats, 2> per_view_stats;
  for (int v = 0; v < 2; ++v) {
    render::OffscreenTarget target(ctx(), {kWidth, kHeight});
    render::render_once(frames, renderer, views[v], target.ref(), {false, false, false, true});
    per_view[v] = target.read_color();
    per_view_stats[v] = renderer.last_stats();
    EXPECT_EQ(per_view_stats[v].tree_instances, grid.trees.size()) << "view " << v << ": a tree out of view";
  }
  render::OffscreenTarget stereo(ctx(), {kWidth, kHeight}, 2);
  frames.begin();
  renderer.record(frames, std::span<const render::View>(views), stereo.ref(), {false, false, false, true});
  frames.submit();
  frames.wait_all();
  const render::SceneStats both = renderer.last_stats();
  // Trees drawn as a mesh in one view and as a card in the other are in both lists.
  EXPECT_GT(per_view_stats[0].tree_meshes, per_view_stats[1].tree_meshes + 4);
  EXPECT_EQ(both.tree_meshes, per_view_stats[0].tree_meshes);
  EXPECT_EQ(both.tree_cards, per_view_stats[1].tree_cards);
  EXPECT_GT(both.tree_meshes + both.tree_cards, both.tree_instances + 4);
  for (std::uint32_t v = 0; v < 2; ++v)
    EXPECT_TRUE(test::matches_image(stereo.read_color(v), per_view[v],
                                    "tree_lod_multiview_view" + std::to_string(v), {0, 0.0}))
        << "view " << v;
}

// A scene that names a sky cubemap draws it (the sky pipeline's specialization constant), not the
// gradient: six faces of one colour give that colour on every pixel of the sky.
TEST_F(SceneGoldens, SkyCubemapReplacesTheGradient) {
  assets::Scene cubed = *scene_;
  const std::array<std::uint8_t, 4> rgba = {200, 40, 90, 255};
  std::array<assets::Rgba8Image, 6> faces;
  for (auto& f : faces) {
    f.width = f.height = 4;
    for (int i = 0; i < 16; ++i) f.pixels.insert(f.pixels.end(), rgba.begin(), rgba.end());
  }
  cubed.sky_cubemap = faces;
  render::SceneRenderer renderer(ctx(), cubed);
  render::OffscreenTarget target(ctx(), {kWidth, kHeight});
  render::FrameRing frames(ctx());
  const auto view = render::look_at_view({0, 0, 2}, {100, 40, 30}, render::symmetric_fov(55.0f, 4.0f / 3.0f));
  render::render_once(frames, renderer, view, target.ref(), {true, false, false, false});
  const auto image = target.read_color();
  std::size_t off = 0;
  for (std::size_t i = 0; i < image.pixels.size(); i += 4)
    for (int c = 0; c < 3; ++c) off += std::abs(int(image.pixels[i + c]) - int(rgba[c])) > 2 ? 1 : 0;
  EXPECT_EQ(off, 0u) << "sky pixels not the cubemap's colour";
}
