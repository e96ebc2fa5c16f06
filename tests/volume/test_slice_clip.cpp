// @brief The height slice (render/slice_renderer.hpp) and the volume's clip plane
// (PtfParams::clip_plane_enu) on lavapipe: the slice's pixels are the report's colour scale of the
// volume's own field at that height, it moves with its height, buildings occlude it (golden
// slice_oblique); the clip plane empties the hidden side in every march mode and leaves the rest
// as it was, and the clipped marches agree with the clipped reference march.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <limits>
#include <span>

#include "assets/analysis/rssi_scale.hpp"
#include "golden_image.hpp"
#include "image_metrics.hpp"
#include "ptf/analytic_layers.hpp"
#include "render/slice_renderer.hpp"
#include "test_scenes.hpp"
#include "volume_fixture.hpp"
#include "vulkan_fixture.hpp"

using namespace wifixr;

namespace {

constexpr VkExtent2D kSize{160, 128};
constexpr VkExtent2D kClipSize{96, 80};  // the clip tests' (five marches each: CI time)
// The building: a box whose roof (20 m) hides the slice beneath it.
const glm::vec3 kBoxMin{20.0f, 10.0f, 0.0f}, kBoxMax{35.0f, 30.0f, 20.0f};

ptf::WifiLayers two_domes() {
  std::vector<ptf::AnalyticNetwork> nets = {{"west", 1, {0.9f, 0.4f, 0.1f}, {{{-15.0f, 0.0f}, -25.0f, 2.5f}}},
                                            {"east", 6, {0.1f, 0.5f, 0.9f}, {{{15.0f, 5.0f}, -27.0f, 2.5f}}}};
  return ptf::make_analytic_layers(nets, {-50.0f, -50.0f}, {50.0f, 50.0f}, 2.0f);
}

struct Frame {
  assets::Rgba8Image color;
  std::vector<float> depth;
};

class SliceClip : public test::VulkanTest {
 protected:
  void SetUp() override {
    test::VulkanTest::SetUp();
    assets::Mesh buildings;
    test::append_box(buildings, kBoxMin, kBoxMax, {0.7f, 0.3f, 0.3f});
    scene_ = std::make_unique<render::SceneRenderer>(ctx(), test::make_test_scene(buildings, 60.0f));
    frames_ = std::make_unique<render::FrameRing>(ctx());
    render::VolumeOptions vo;
    vo.variants = render::VolumeOptions::Variants::kOff;  // the generic pipelines only: CI time
    auto v = render::VolumeRenderer::create(ctx(), layers_, vo);
    ASSERT_TRUE(v.ok()) << v.error().message();
    volume_ = std::move(v).value();
    slice_ = std::make_unique<render::SliceRenderer>(ctx());
    params_ = ptf::default_params(layers_);
    params_.iso_dbm = -60.0f;
    params_.iso_width_db = 2.0f;
    params_.box_top_m = 40.0f;
  }
  void TearDown() override {
    frames_.reset();
    slice_.reset();
    volume_.reset();
    scene_.reset();
    test::VulkanTest::TearDown();
  }

  // Scene, then the slice (when on), then the volume in `mode` (unless `volume` is false).
  Frame render(const render::View& view, const ptf::PtfParams& p, const render::SliceSettings& s,
               std::optional<render::MarchMode> mode, VkExtent2D size = kSize) {
    EXPECT_TRUE(volume_->check(p).ok());
    render::OffscreenTarget target(ctx(), size);
    frames_->begin();
    scene_->record(*frames_, view, target.ref());
    slice_->record(*frames_, view, target.ref(), *volume_, p, s);
    if (mode) volume_->record(*frames_, view, target.ref(), p, *mode);
    frames_->submit();
    frames_->wait_all();
    return {target.read_color(), target.read_depth()};
  }

  static render::View view(glm::vec3 eye, glm::vec3 at, VkExtent2D size = kSize) {
    return render::look_at_view(eye, at,
                                render::symmetric_fov(60.0f, float(size.width) / float(size.height)));
  }

  // The ray of pixel (col, row)'s centre (as the volume's march makes it).
  static void pixel_ray(const render::View& v, int col, int row, VkExtent2D size, glm::vec3& dir) {
    const glm::vec2 ndc((float(col) + 0.5f) / float(size.width) * 2.0f - 1.0f,
                        (float(row) + 0.5f) / float(size.height) * 2.0f - 1.0f);
    const glm::vec4 pn = glm::inverse(v.proj * v.T_view_enu) * glm::vec4(ndc, 1.0f, 1.0f);
    dir = glm::normalize(glm::vec3(pn) / pn.w - v.eye_enu_m);
  }

  // The slice's value at `xy` as the report would colour it: the strongest network's layer at
  // the node grid (bilinear) less k · height.
  float slice_dbm(glm::vec2 xy, float height_m) const {
    float best = -std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i < layers_.networks.size(); ++i) best = std::max(best, layers_.sample(i, xy));
    return best - params_.falloff_db_per_m * height_m;
  }

  // Every 8th pixel whose ray meets the slice inside the grid and away from the building: the
  // colour is assets::rssi_colour of the CPU field there (opaque slice, no contour), and the
  // depth is the plane's. Returns the pixels checked.
  int expect_slice_is_the_report_scale(const render::View& v, const Frame& f, float height_m) {
    int checked = 0;
    const glm::mat3 R(v.T_view_enu);
    const glm::vec3 forward = -glm::vec3(R[0][2], R[1][2], R[2][2]);
    for (int row = 4; row < int(kSize.height); row += 8)
      for (int col = 4; col < int(kSize.width); col += 8) {
        glm::vec3 dir;
        pixel_ray(v, col, row, kSize, dir);
        const float t = (params_.ground_z_m + height_m - v.eye_enu_m.z) / dir.z;
        const glm::vec3 p = v.eye_enu_m + t * dir;
        if (!(t > 0.0f) || std::abs(p.x) > 47.0f || std::abs(p.y) > 47.0f) continue;
        if (p.x > kBoxMin.x - 14.0f && p.x < kBoxMax.x + 14.0f && p.y > kBoxMin.y - 14.0f &&
            p.y < kBoxMax.y + 14.0f)
          continue;  // the roof may hide it
        const assets::Rgba want = assets::rssi_colour(slice_dbm(glm::vec2(p), height_m));
        const std::size_t i = (std::size_t(row) * kSize.width + std::size_t(col)) * 4;
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(int(f.color.pixels[i + std::size_t(c)]), int(want[std::size_t(c)]), 3)
              << "pixel " << col << "," << row << " channel " << c << " at E " << p.x << " N " << p.y;
        const float want_depth = v.near_m / (t * glm::dot(dir, forward));
        EXPECT_NEAR(f.depth[std::size_t(row) * kSize.width + std::size_t(col)], want_depth,
                    1e-3f * want_depth)
            << "pixel " << col << "," << row;
        ++checked;
      }
    return checked;
  }

  ptf::WifiLayers layers_ = two_domes();
  ptf::PtfParams params_;
  std::unique_ptr<render::SceneRenderer> scene_;
  std::unique_ptr<render::FrameRing> frames_;
  std::unique_ptr<render::VolumeRenderer> volume_;
  std::unique_ptr<render::SliceRenderer> slice_;
};

render::SliceSettings opaque_slice(float height_m) {
  render::SliceSettings s;
  s.on = true;
  s.height_m = height_m;
  s.opacity = 1.0f;
  s.threshold_dbm = std::numeric_limits<float>::quiet_NaN();
  return s;
}

std::size_t pixels_differing(const assets::Rgba8Image& a, const assets::Rgba8Image& b, int x0, int x1) {
  std::size_t n = 0;
  for (int y = 0; y < int(a.height); ++y)
    for (int x = x0; x < x1; ++x)
      for (int c = 0; c < 3; ++c)
        if (a.pixels[(std::size_t(y) * a.width + std::size_t(x)) * 4 + std::size_t(c)] !=
            b.pixels[(std::size_t(y) * b.width + std::size_t(x)) * 4 + std::size_t(c)]) {
          ++n;
          break;
        }
  return n;
}

}  // namespace

// From above: each checked pixel is the report's colour of the field the volume samples at that
// height (the GPU ramp against the CPU one), at the plane's depth; the roof hides the slice.
TEST_F(SliceClip, SliceShowsTheReportScaleOfTheVolumesField) {
  const render::View v = view({0.0f, -20.0f, 110.0f}, {0.0f, 0.0f, 0.0f});
  const Frame f = render(v, params_, opaque_slice(1.5f), std::nullopt);
  EXPECT_GT(expect_slice_is_the_report_scale(v, f, 1.5f), 80);
  // The roof's centre shows the building, not the slice.
  const glm::vec3 roof(0.5f * (kBoxMin.x + kBoxMax.x), 0.5f * (kBoxMin.y + kBoxMax.y), kBoxMax.z);
  const glm::vec4 c = v.proj * v.T_view_enu * glm::vec4(roof, 1.0f);
  const glm::ivec2 px((c.x / c.w * 0.5f + 0.5f) * float(kSize.width),
                      (c.y / c.w * 0.5f + 0.5f) * float(kSize.height));
  const std::size_t i = (std::size_t(px.y) * kSize.width + std::size_t(px.x)) * 4;
  const assets::Rgba under = assets::rssi_colour(slice_dbm(glm::vec2(roof), 1.5f));
  int diff = 0;
  for (int c2 = 0; c2 < 3; ++c2)
    diff = std::max(diff, std::abs(int(f.color.pixels[i + std::size_t(c2)]) - int(under[std::size_t(c2)])));
  EXPECT_GT(diff, 20) << "the roof does not hide the slice";
}

// A higher slice: nearer the eye (its depth) and weaker (k · Δh less), still the report's scale.
TEST_F(SliceClip, SliceMovesWithItsHeight) {
  const render::View v = view({0.0f, -20.0f, 110.0f}, {0.0f, 0.0f, 0.0f});
  const Frame low = render(v, params_, opaque_slice(1.5f), std::nullopt);
  const Frame high = render(v, params_, opaque_slice(15.0f), std::nullopt);
  EXPECT_GT(expect_slice_is_the_report_scale(v, high, 15.0f), 80);
  const std::size_t centre = std::size_t(kSize.height / 2) * kSize.width + kSize.width / 2;
  EXPECT_GT(high.depth[centre], low.depth[centre] * 1.1f) << "the higher slice is nearer";
  EXPECT_GT(pixels_differing(low.color, high.color, 0, int(kSize.width)),
            std::size_t(kSize.width * kSize.height / 2));
}

// An oblique view: slice (0.85 opacity, the coverage contour) under the volume, the building in
// front of part of it. Tolerance as the volume goldens'.
TEST_F(SliceClip, GoldenObliqueSliceUnderTheVolume) {
  render::SliceSettings s;
  s.on = true;
  const Frame f =
      render(view({-70.0f, -95.0f, 45.0f}, {0.0f, 0.0f, 0.0f}), params_, s, render::MarchMode::kShells);
  EXPECT_TRUE(test::matches_golden(f.color, "slice_oblique", {4, 0.003}));
}

// A plane through the eye facing east: the western half of the picture (every ray heading west)
// is the scene alone and the eastern half is the unclipped picture, in every mode; the west did
// show volume before (so the check means something).
TEST_F(SliceClip, ClipPlaneEmptiesTheHiddenSideInEveryMode) {
  const render::View v = view({0.0f, -120.0f, 25.0f}, {0.0f, 0.0f, 10.0f}, kClipSize);
  const render::SliceSettings off;
  ptf::PtfParams clipped = params_;
  clipped.clip_plane_enu = {1.0f, 0.0f, 0.0f, 0.0f};  // keep x ≥ 0
  const auto scene_only = render(v, params_, off, std::nullopt, kClipSize).color;
  const int half = int(kClipSize.width) / 2;
  for (auto mode : {render::MarchMode::kReference, render::MarchMode::kAccelerated,
                    render::MarchMode::kShells, render::MarchMode::kFloor}) {
    const auto full = render(v, params_, off, mode, kClipSize).color;
    const auto cut = render(v, clipped, off, mode, kClipSize).color;
    const char* name = render::march_mode_name(mode);
    EXPECT_GT(pixels_differing(full, scene_only, 0, half - 1), 100u) << name << ": no volume in the west";
    EXPECT_EQ(pixels_differing(cut, scene_only, 0, half - 1), 0u) << name << ": volume on the hidden side";
    EXPECT_EQ(pixels_differing(cut, full, half + 1, int(kClipSize.width)), 0u)
        << name << ": the kept side changed";
  }
}

// A plane through both domes' centres facing north, seen from the south: the domes open up. The
// accelerated march and the band shells match the reference march at 1/8 of the step (the
// converged image) within the volume goldens' 40 dB, and the cut changes the picture.
TEST_F(SliceClip, ClippedMarchesMatchTheClippedReference) {
  const render::View v = view({0.0f, -120.0f, 25.0f}, {0.0f, 0.0f, 10.0f}, kClipSize);
  const render::SliceSettings off;
  ptf::PtfParams p = params_;
  ptf::apply_mix(p, ptf::PtfMix::kAll);
  const auto whole = render(v, p, off, render::MarchMode::kShells, kClipSize).color;
  p.clip_plane_enu = {0.0f, 1.0f, 0.0f, 2.0f};  // keep y ≥ 2 m
  const auto walked = render(v, p, off, render::MarchMode::kAccelerated, kClipSize).color;
  const auto shells = render(v, p, off, render::MarchMode::kShells, kClipSize).color;
  ptf::PtfParams fine = p;
  fine.step_m /= 8.0f;
  fine.refine_step_m = std::min(fine.refine_step_m, fine.step_m);
  const auto reference = render(v, fine, off, render::MarchMode::kReference, kClipSize).color;
  const double walked_db = test::psnr_rgb(walked.pixels, reference.pixels);
  const double shells_db = test::psnr_rgb(shells.pixels, reference.pixels);
  std::printf("clipped: accelerated %.1f dB, shells %.1f dB (vs 1/8 m reference)\n", walked_db, shells_db);
  EXPECT_GE(walked_db, 40.0);
  EXPECT_GE(shells_db, 40.0);
  EXPECT_LT(test::psnr_rgb(shells.pixels, whole.pixels), 35.0) << "the cut must change the picture";
  if (shells_db < 40.0) {
    const auto dir = std::filesystem::path(WIFIXR_TEST_OUTPUT_DIR) / "images";
    std::filesystem::create_directories(dir);
    (void)assets::write_png(dir / "clip_shells.actual.png", shells);
    (void)assets::write_png(dir / "clip_shells.reference.png", reference);
  }
}

// Both eyes in one multiview pass give the per-view pixels (views from high above so that the
// slice's quad lies wholly inside both: lavapipe mis-renders clipped primitives under multiview,
// see test_multiview.cpp), and the eyes differ.
TEST_F(SliceClip, MultiviewSliceEqualsOnePassPerEye) {
  const glm::vec3 centre(0.0f, -150.0f, 150.0f);
  const auto look = render::look_at_view(centre, {0.0f, 0.0f, 0.0f}, render::symmetric_fov(60.0f, 1.25f));
  const glm::mat3 R_view_enu(look.T_view_enu);
  const glm::vec3 right = glm::transpose(R_view_enu) * glm::vec3(1, 0, 0);
  const glm::quat q = glm::quat_cast(glm::transpose(R_view_enu));
  const std::array<render::View, 2> views = {
      render::make_view(centre - 0.032f * right, q, {-0.70f, 0.60f, 0.55f, -0.60f}),
      render::make_view(centre + 0.032f * right, q, {-0.60f, 0.70f, 0.55f, -0.60f})};
  render::SliceSettings s;
  s.on = true;
  std::array<assets::Rgba8Image, 2> per_view;
  for (std::size_t eye = 0; eye < 2; ++eye) {
    render::OffscreenTarget target(ctx(), kSize);
    frames_->begin();
    scene_->record(*frames_, views[eye], target.ref());
    slice_->record(*frames_, views[eye], target.ref(), *volume_, params_, s);
    frames_->submit();
    frames_->wait_all();
    per_view[eye] = target.read_color();
  }
  render::OffscreenTarget stereo(ctx(), kSize, 2);
  frames_->begin();
  scene_->record(*frames_, std::span<const render::View>(views), stereo.ref());
  slice_->record(*frames_, std::span<const render::View>(views), stereo.ref(), *volume_, params_, s);
  frames_->submit();
  frames_->wait_all();
  for (std::uint32_t eye = 0; eye < 2; ++eye)
    EXPECT_EQ(pixels_differing(stereo.read_color(eye), per_view[eye], 0, int(kSize.width)), 0u)
        << "eye " << eye;
  EXPECT_GT(pixels_differing(per_view[0], per_view[1], 0, int(kSize.width)), std::size_t(kSize.width));
}

// With the volume's confidence mask (hide), the slice leaves out what the volume hides: the
// western half has no confidence, so there the picture is the scene's; the east is the slice.
TEST_F(SliceClip, SliceHidesWhatTheConfidenceMaskHides) {
  ptf::WifiLayers masked = layers_;
  for (auto& n : masked.networks) {
    n.confidence.assign(n.values_dbm.size(), 1.0f);
    for (std::uint32_t j = 0; j < masked.ny; ++j)
      for (std::uint32_t i = 0; i < masked.nx; ++i)
        if (masked.origin_enu_m.x + float(i) * masked.cell_m < 0.0f) n.confidence[j * masked.nx + i] = 0.0f;
  }
  ASSERT_TRUE(volume_->set_layers(*frames_, masked).ok());  // recorded into the next frame's copies
  ptf::PtfParams p = params_;
  p.mask_mode = std::int32_t(ptf::MaskMode::kConfidence);
  p.mask_action = std::int32_t(ptf::MaskAction::kHide);
  p.mask_confidence_min = 0.5f;
  const render::View v = view({0.0f, -20.0f, 110.0f}, {0.0f, 0.0f, 0.0f});
  const auto scene_only = render(v, p, render::SliceSettings{}, std::nullopt).color;
  const auto sliced = render(v, p, opaque_slice(1.5f), std::nullopt).color;
  int west = 0, east = 0;
  for (int row = 4; row < int(kSize.height); row += 8)
    for (int col = 4; col < int(kSize.width); col += 8) {
      glm::vec3 dir;
      pixel_ray(v, col, row, kSize, dir);
      const glm::vec3 hit = v.eye_enu_m + (1.5f - v.eye_enu_m.z) / dir.z * dir;
      if (std::abs(hit.y) > 45.0f || std::abs(hit.x) > 45.0f || std::abs(hit.x) < 4.0f || hit.x > 18.0f)
        continue;
      const std::size_t i = (std::size_t(row) * kSize.width + std::size_t(col)) * 4;
      bool same = true;
      for (int c = 0; c < 3; ++c)
        same = same && sliced.pixels[i + std::size_t(c)] == scene_only.pixels[i + std::size_t(c)];
      if (hit.x < 0.0f) {
        EXPECT_TRUE(same) << "pixel " << col << "," << row << ": the slice shows where the mask hides";
        ++west;
      } else {
        EXPECT_FALSE(same) << "pixel " << col << "," << row;
        ++east;
      }
    }
  EXPECT_GT(west, 20);
  EXPECT_GT(east, 3);
}
