// @brief GPU volume pass on lavapipe: matches the CPU reference march, occlusion by buildings, accelerated ≈
// reference.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>

#include "assets/scene/map_image.hpp"
#include "image_metrics.hpp"
#include "ptf/analytic_layers.hpp"
#include "test_scenes.hpp"
#include "volume_fixture.hpp"
#include "vulkan_fixture.hpp"

using namespace wifixr;

namespace {

// Two networks, one AP each, on a 100 m square: two domes that overlap in the middle.
ptf::WifiLayers two_domes() {
  std::vector<ptf::AnalyticNetwork> nets = {{"west", 1, {0.9f, 0.4f, 0.1f}, {{{-15.0f, 0.0f}, -25.0f, 2.5f}}},
                                            {"east", 6, {0.1f, 0.5f, 0.9f}, {{{15.0f, 5.0f}, -27.0f, 2.5f}}}};
  return ptf::make_analytic_layers(nets, {-50.0f, -50.0f}, {50.0f, 50.0f}, 2.0f);
}

// Three overlapping domes, two of them on channel 1.
ptf::WifiLayers three_domes() {
  std::vector<ptf::AnalyticNetwork> nets = {
      {"west", 1, {0.9f, 0.4f, 0.1f}, {{{-10.0f, 0.0f}, -25.0f, 2.5f}}},
      {"east", 1, {0.1f, 0.5f, 0.9f}, {{{10.0f, 5.0f}, -26.0f, 2.5f}}},
      {"north", 6, {0.2f, 0.8f, 0.3f}, {{{0.0f, 15.0f}, -25.0f, 2.5f}}}};
  return ptf::make_analytic_layers(nets, {-50.0f, -50.0f}, {50.0f, 50.0f}, 2.0f);
}

// A renderer of `layers` whose feature variants are built `when` (off: the generic pipeline only).
Result<std::unique_ptr<render::VolumeRenderer>> volume_with_variants(render::VulkanContext& ctx,
                                                                     const ptf::WifiLayers& layers,
                                                                     render::VolumeOptions::Variants when) {
  render::VolumeOptions opt;
  opt.variants = when;
  return render::VolumeRenderer::create(ctx, layers, opt);
}

ptf::PtfParams dome_params(const ptf::WifiLayers& l) {
  ptf::PtfParams p = ptf::default_params(l);
  p.iso_dbm = -60.0f;
  p.iso_width_db = 2.0f;
  p.box_top_m = 40.0f;
  p.step_m = 0.5f;
  return p;
}

void write_debug(const assets::Rgba8Image& img, const std::string& name) {
  const auto path = std::filesystem::path(WIFIXR_TEST_OUTPUT_DIR) / (name + ".png");
  (void)assets::write_png(path, img);
}

class VolumeGpu : public test::VulkanTest {};

}  // namespace

TEST_F(VolumeGpu, ReferenceModeMatchesCpuReferenceMarch) {
  const auto layers = two_domes();
  auto vol = render::VolumeRenderer::create(ctx(), layers);
  ASSERT_TRUE(vol.ok()) << vol.error().message();
  render::SceneRenderer scene(ctx(), test::make_test_scene({}, 60.0f));
  render::FrameRing frames(ctx());
  constexpr std::uint32_t W = 64, H = 64;
  const auto view = render::look_at_view({0, -90, 40}, {0, 0, 8}, render::symmetric_fov(50.0f, 1.0f));
  for (const auto mix : {ptf::PtfMix::kBase, ptf::PtfMix::kAll}) {
    ptf::PtfParams p = dome_params(layers);
    ptf::apply_mix(p, mix);
    ASSERT_TRUE((*vol)->check(p).ok()) << (*vol)->check(p).error().message();
    const auto gpu = test::render_volume_frame(ctx(), frames, scene, vol->get(), view, {W, H}, p,
                                               render::MarchMode::kReference, {false, false, false, false});
    const auto cpu = ptf::cpu_reference_march(p, layers, test::cpu_view(view), W, H);
    write_debug(gpu, std::string("volume_vs_cpu_gpu_") + ptf::mix_name(mix));
    int worst = 0, beyond = 0, lit = 0;
    assets::Rgba8Image cpu_img{W, H, std::vector<std::uint8_t>(W * H * 4, 255)};
    for (std::uint32_t i = 0; i < W * H; ++i) {
      for (int c = 0; c < 3; ++c) {
        const int expect = test::to_srgb8(cpu[i][c]);
        cpu_img.pixels[i * 4 + c] = std::uint8_t(expect);
        const int d = std::abs(int(gpu.pixels[i * 4 + c]) - expect);
        worst = std::max(worst, d);
        if (d > 4) ++beyond;
      }
      if (cpu[i].a > 0.05f) ++lit;
    }
    write_debug(cpu_img, std::string("volume_vs_cpu_cpu_") + ptf::mix_name(mix));
    // The surfaces must actually be in the picture, or the comparison proves nothing.
    EXPECT_GT(lit, int(W * H / 10)) << ptf::mix_name(mix);
    // Tolerance: lavapipe filters with 8-bit sub-texel weights, so a sample right at a band
    // edge can fall on the other side; allow 4 levels everywhere but 1% of channel values.
    EXPECT_LE(beyond, int(W * H * 3 / 100)) << ptf::mix_name(mix) << " worst difference " << worst;
    EXPECT_GT(test::psnr_rgb(gpu.pixels, cpu_img.pixels), 38.0) << ptf::mix_name(mix);
  }
}

// A tall building in front of the domes: wherever it is in the picture the volume behind it
// must not show, while the same pixels without the building do show the volume.
TEST_F(VolumeGpu, BuildingsOccludeTheVolume) {
  const auto layers = two_domes();
  auto vol = render::VolumeRenderer::create(ctx(), layers);
  ASSERT_TRUE(vol.ok()) << vol.error().message();
  assets::Mesh building;
  test::append_box(building, {-8, -48, 0}, {8, -44, 45}, {0.8f, 0.8f, 0.75f});
  render::SceneRenderer with_building(ctx(), test::make_test_scene(building, 60.0f));
  render::SceneRenderer without_building(ctx(), test::make_test_scene({}, 60.0f));
  render::FrameRing frames(ctx());
  constexpr VkExtent2D kSize{128, 128};
  const auto view = render::look_at_view({0, -90, 25}, {0, 0, 12}, render::symmetric_fov(50.0f, 1.0f));
  const auto p = dome_params(layers);
  using render::MarchMode;
  const auto scene_a = test::render_volume_frame(ctx(), frames, with_building, nullptr, view, kSize, p,
                                                 MarchMode::kAccelerated);
  const auto vol_a = test::render_volume_frame(ctx(), frames, with_building, vol->get(), view, kSize, p,
                                               MarchMode::kAccelerated);
  const auto scene_b = test::render_volume_frame(ctx(), frames, without_building, nullptr, view, kSize, p,
                                                 MarchMode::kAccelerated);
  const auto vol_b = test::render_volume_frame(ctx(), frames, without_building, vol->get(), view, kSize, p,
                                               MarchMode::kAccelerated);
  const auto vol_ref = test::render_volume_frame(ctx(), frames, with_building, vol->get(), view, kSize, p,
                                                 MarchMode::kReference);
  write_debug(vol_a, "volume_occlusion_with_building");
  write_debug(vol_b, "volume_occlusion_without_building");
  const auto diff = [](const assets::Rgba8Image& x, const assets::Rgba8Image& y, std::size_t i) {
    int d = 0;
    for (int c = 0; c < 3; ++c)
      d = std::max(d, std::abs(int(x.pixels[i * 4 + c]) - int(y.pixels[i * 4 + c])));
    return d;
  };
  int behind = 0, leaked = 0, leaked_ref = 0;
  for (std::size_t i = 0; i < std::size_t(kSize.width) * kSize.height; ++i) {
    const bool building_pixel = diff(scene_a, scene_b, i) > 8;
    const bool volume_there = diff(vol_b, scene_b, i) > 8;
    if (!building_pixel || !volume_there) continue;
    ++behind;
    if (diff(vol_a, scene_a, i) > 2) ++leaked;
    if (diff(vol_ref, scene_a, i) > 2) ++leaked_ref;
  }
  EXPECT_GT(behind, 300) << "the building must hide a good part of the volume for this test to mean anything";
  EXPECT_EQ(leaked, 0) << "volume drawn over the building (accelerated)";
  EXPECT_EQ(leaked_ref, 0) << "volume drawn over the building (reference)";
}

// The compute variant (kept for the fragment-vs-compute measurement) draws the same picture.
TEST_F(VolumeGpu, ComputePassMatchesFragmentPass) {
  const auto layers = two_domes();
  auto frag = render::VolumeRenderer::create(ctx(), layers);
  render::VolumeOptions copt;
  copt.compute = true;
  auto comp = render::VolumeRenderer::create(ctx(), layers, copt);
  ASSERT_TRUE(frag.ok() && comp.ok());
  render::SceneRenderer scene(ctx(), test::make_test_scene({}, 60.0f));
  render::FrameRing frames(ctx());
  const auto view = render::look_at_view({0, -90, 40}, {0, 0, 8}, render::symmetric_fov(50.0f, 1.0f));
  auto p = dome_params(layers);
  ptf::apply_mix(p, ptf::PtfMix::kAll);
  for (const auto mode : {render::MarchMode::kAccelerated, render::MarchMode::kReference}) {
    const auto a = test::render_volume_frame(ctx(), frames, scene, frag->get(), view, {96, 80}, p, mode);
    const auto b = test::render_volume_frame(ctx(), frames, scene, comp->get(), view, {96, 80}, p, mode);
    // RGBA16F keeps the volume colour to ~11 bits before the blend: allow one level.
    int worst = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
      worst = std::max(worst, std::abs(int(a.pixels[i]) - int(b.pixels[i])));
    EXPECT_LE(worst, 1) << render::march_mode_name(mode);
  }
}

// The built-in PTF's feature variants (switches fixed as a specialization constant) draw the
// generic pipeline's pixels for every mix, analytic PTF and mask; built in the background, the
// variant appears without a frame waiting for it and then draws the same picture.
TEST_F(VolumeGpu, FeatureVariantsDrawTheGenericPipelinesPixels) {
  const auto layers = two_domes();
  auto generic = volume_with_variants(ctx(), layers, render::VolumeOptions::Variants::kOff);
  auto variant = volume_with_variants(ctx(), layers, render::VolumeOptions::Variants::kInFrame);
  auto background = volume_with_variants(ctx(), layers, render::VolumeOptions::Variants::kBackground);
  ASSERT_TRUE(generic.ok() && variant.ok() && background.ok());
  render::SceneRenderer scene(ctx(), test::make_test_scene({}, 60.0f));
  render::FrameRing frames(ctx());
  const auto view = render::look_at_view({0, -90, 40}, {0, 0, 8}, render::symmetric_fov(50.0f, 1.0f));
  std::vector<std::pair<std::string, ptf::PtfParams>> cases;
  for (const auto mix : ptf::kAllMixes) {
    auto p = dome_params(layers);
    ptf::apply_mix(p, mix);
    cases.emplace_back(ptf::mix_name(mix), p);
  }
  for (const auto mode : {ptf::AnalyticMode::kThreshold, ptf::AnalyticMode::kStrongest,
                          ptf::AnalyticMode::kNotStrongest, ptf::AnalyticMode::kDifference}) {
    auto p = dome_params(layers);
    p.analytic_mode = std::int32_t(mode);
    p.threshold_dbm = -60.0f;
    cases.emplace_back("analytic " + std::to_string(int(mode)), p);
  }
  {
    auto p = dome_params(layers);
    p.mask_mode = std::int32_t(ptf::MaskMode::kPolygon);
    p.mask_vertex_count = 3;
    p.mask_polygon_enu_m[0] = {-40.0f, -40.0f, 40.0f, -40.0f};
    p.mask_polygon_enu_m[1] = {0.0f, 40.0f, 0.0f, 0.0f};
    cases.emplace_back("polygon mask", p);
  }
  const auto differing_pixels = [](const assets::Rgba8Image& x, const assets::Rgba8Image& y) {
    std::size_t n = 0;
    for (std::size_t i = 0; i + 3 < x.pixels.size(); i += 4)
      n += x.pixels[i] != y.pixels[i] || x.pixels[i + 1] != y.pixels[i + 1] ||
           x.pixels[i + 2] != y.pixels[i + 2];
    return n;
  };
  int differing = 0;
  for (const auto& [name, p] : cases) {
    ASSERT_TRUE((*generic)->check(p).ok()) << name;
    const auto want = test::render_volume_frame(ctx(), frames, scene, generic->get(), view, {96, 80}, p,
                                                render::MarchMode::kAccelerated);
    const auto got = test::render_volume_frame(ctx(), frames, scene, variant->get(), view, {96, 80}, p,
                                               render::MarchMode::kAccelerated);
    EXPECT_TRUE((*variant)->feature_variant_ready(p, render::MarchMode::kAccelerated)) << name;
    EXPECT_EQ(differing_pixels(want, got), 0u) << name;
    if (name != "base" && name != "all")
      continue;  // the background path for two of them (builds cost ~0.5 s)
    const auto early = test::render_volume_frame(ctx(), frames, scene, background->get(), view, {96, 80}, p,
                                                 render::MarchMode::kAccelerated);
    (*background)->wait_for_variants();
    EXPECT_TRUE((*background)->feature_variant_ready(p, render::MarchMode::kAccelerated)) << name;
    const auto late = test::render_volume_frame(ctx(), frames, scene, background->get(), view, {96, 80}, p,
                                                render::MarchMode::kAccelerated);
    EXPECT_EQ(differing_pixels(want, early), 0u) << name;
    EXPECT_EQ(differing_pixels(want, late), 0u) << name;
  }
  for (const auto& [name, p] : cases) {
    const auto want = test::render_volume_frame(ctx(), frames, scene, generic->get(), view, {96, 80}, p,
                                                render::MarchMode::kAccelerated);
    differing += differing_pixels(want, test::render_volume_frame(ctx(), frames, scene, generic->get(), view,
                                                                  {96, 80}, cases.front().second,
                                                                  render::MarchMode::kAccelerated)) > 0;
  }
  EXPECT_GE(differing, int(cases.size()) - 1) << "the cases must draw different pictures to test anything";
}

// With three overlapping networks (two on channel 1), a variant's intersection (one pass for
// the best pair, or the same-channel pair loop; loops over the 3 slots only) draws the generic
// pipeline's pixels, and the two options draw different pictures.
TEST_F(VolumeGpu, FeatureVariantIntersectionsOfThreeNetworksDrawTheGenericPixels) {
  const auto layers = three_domes();
  auto generic = volume_with_variants(ctx(), layers, render::VolumeOptions::Variants::kOff);
  auto variant = volume_with_variants(ctx(), layers, render::VolumeOptions::Variants::kInFrame);
  ASSERT_TRUE(generic.ok() && variant.ok());
  render::SceneRenderer scene(ctx(), test::make_test_scene({}, 60.0f));
  render::FrameRing frames(ctx());
  const auto view = render::look_at_view({0, -90, 40}, {0, 0, 8}, render::symmetric_fov(50.0f, 1.0f));
  std::vector<assets::Rgba8Image> intersections;
  for (const bool same_channel : {false, true}) {
    for (const auto mix : {ptf::PtfMix::kIntersection, ptf::PtfMix::kAll}) {
      auto p = dome_params(layers);
      ptf::apply_mix(p, mix);
      p.intersection_same_channel = same_channel ? 1 : 0;
      const std::string name = std::string(ptf::mix_name(mix)) + (same_channel ? " same-channel" : "");
      const auto want = test::render_volume_frame(ctx(), frames, scene, generic->get(), view, {96, 80}, p,
                                                  render::MarchMode::kAccelerated);
      const auto got = test::render_volume_frame(ctx(), frames, scene, variant->get(), view, {96, 80}, p,
                                                 render::MarchMode::kAccelerated);
      ASSERT_TRUE((*variant)->feature_variant_ready(p, render::MarchMode::kAccelerated)) << name;
      EXPECT_EQ(want.pixels, got.pixels) << name;
      if (mix == ptf::PtfMix::kIntersection) intersections.push_back(got);
    }
  }
  EXPECT_NE(intersections[0].pixels, intersections[1].pixels) << "any pair vs same-channel pairs only";
}

// Variants fix which networks are shown (ptf::feature_key bits 13-20): with every network shown the
// walk reads the tile table's all-network bounds, otherwise only the shown networks' bounds. Each
// shown set, by the enable flags or by a channel switched off, draws exactly the generic pixels,
// and hiding a network changes the picture.
TEST_F(VolumeGpu, FeatureVariantsOfEachShownSetDrawTheGenericPixels) {
  const auto layers = three_domes();
  auto generic = volume_with_variants(ctx(), layers, render::VolumeOptions::Variants::kOff);
  auto variant = volume_with_variants(ctx(), layers, render::VolumeOptions::Variants::kInFrame);
  ASSERT_TRUE(generic.ok() && variant.ok());
  render::SceneRenderer scene(ctx(), test::make_test_scene({}, 60.0f));
  render::FrameRing frames(ctx());
  const auto view = render::look_at_view({0, -90, 40}, {0, 0, 8}, render::symmetric_fov(50.0f, 1.0f));
  struct Shown {
    const char* name;
    std::array<int, 3> enabled;
    std::uint32_t channel_mask;
  };
  const Shown sets[] = {{"all", {1, 1, 1}, ~0u},
                        {"west", {1, 0, 0}, ~0u},
                        {"east+north", {0, 1, 1}, ~0u},
                        {"west+north", {1, 0, 1}, ~0u},
                        {"channel 6 off", {1, 1, 1}, ~(1u << 6)}};
  std::vector<std::vector<std::uint8_t>> pictures;
  for (const Shown& set : sets) {
    auto p = dome_params(layers);
    ptf::apply_mix(p, ptf::PtfMix::kAll);
    for (int i = 0; i < 3; ++i) p.networks[i].enabled = set.enabled[i];
    p.channel_enable_mask = set.channel_mask;
    const auto want = test::render_volume_frame(ctx(), frames, scene, generic->get(), view, {96, 80}, p,
                                                render::MarchMode::kAccelerated);
    const auto got = test::render_volume_frame(ctx(), frames, scene, variant->get(), view, {96, 80}, p,
                                               render::MarchMode::kAccelerated);
    ASSERT_TRUE((*variant)->feature_variant_ready(p, render::MarchMode::kAccelerated)) << set.name;
    EXPECT_EQ(want.pixels, got.pixels) << set.name;
    pictures.push_back(got.pixels);
  }
  for (std::size_t i = 1; i < pictures.size(); ++i) EXPECT_NE(pictures[0], pictures[i]) << sets[i].name;
}

// The variant cache keeps at most VolumeOptions::max_variants built pipelines: drawing a fourth
// switch setting with room for two drops the least recently drawn, and a dropped setting is built
// again when drawn again, with the same pixels.
TEST_F(VolumeGpu, VariantCacheKeepsAtMostMaxVariantsAndRebuildsDroppedOnes) {
  const auto layers = two_domes();
  render::VolumeOptions opt;
  opt.variants = render::VolumeOptions::Variants::kInFrame;
  opt.max_variants = 2;
  auto volume = render::VolumeRenderer::create(ctx(), layers, opt);
  ASSERT_TRUE(volume.ok());
  render::SceneRenderer scene(ctx(), test::make_test_scene({}, 60.0f));
  render::FrameRing frames(ctx());
  const auto view = render::look_at_view({0, -90, 40}, {0, 0, 8}, render::symmetric_fov(50.0f, 1.0f));
  const auto params_for = [&](ptf::PtfMix mix) {
    auto p = dome_params(layers);
    ptf::apply_mix(p, mix);
    return p;
  };
  const auto draw = [&](ptf::PtfMix mix) {
    return test::render_volume_frame(ctx(), frames, scene, volume->get(), view, {64, 48}, params_for(mix),
                                     render::MarchMode::kAccelerated);
  };
  const auto base = draw(ptf::PtfMix::kBase);
  draw(ptf::PtfMix::kSpecular);
  EXPECT_EQ((*volume)->variant_count(), 2u);
  draw(ptf::PtfMix::kBase);  // most recent: specular goes next
  draw(ptf::PtfMix::kSilhouette);
  EXPECT_EQ((*volume)->variant_count(), 2u);
  EXPECT_TRUE(
      (*volume)->feature_variant_ready(params_for(ptf::PtfMix::kBase), render::MarchMode::kAccelerated));
  EXPECT_FALSE(
      (*volume)->feature_variant_ready(params_for(ptf::PtfMix::kSpecular), render::MarchMode::kAccelerated));
  draw(ptf::PtfMix::kIntersection);
  EXPECT_FALSE(
      (*volume)->feature_variant_ready(params_for(ptf::PtfMix::kBase), render::MarchMode::kAccelerated));
  const auto again = draw(ptf::PtfMix::kBase);
  EXPECT_TRUE(
      (*volume)->feature_variant_ready(params_for(ptf::PtfMix::kBase), render::MarchMode::kAccelerated));
  EXPECT_EQ((*volume)->variant_count(), 2u);
  EXPECT_EQ(base.pixels, again.pixels);
}

// refine_step_m (the panel's step refinement) spaces the PTF samples across a crossing: a finer
// spacing draws a different picture, closer to the converged (1/8-step uniform) march.
TEST_F(VolumeGpu, FinerRefinementIsCloserToTheConvergedMarch) {
  const auto layers = two_domes();
  auto volume = render::VolumeRenderer::create(ctx(), layers);
  ASSERT_TRUE(volume.ok());
  render::SceneRenderer scene(ctx(), test::make_test_scene({}, 60.0f));
  render::FrameRing frames(ctx());
  const auto view = render::look_at_view({0, -90, 40}, {0, 0, 8}, render::symmetric_fov(50.0f, 1.0f));
  auto p = dome_params(layers);
  p.step_m = 2.0f;
  ptf::apply_mix(p, ptf::PtfMix::kAll);
  auto converged = p;
  converged.step_m = p.step_m / 8.0f;
  converged.refine_step_m = converged.step_m;
  const auto truth = test::render_volume_frame(ctx(), frames, scene, volume->get(), view, {96, 80}, converged,
                                               render::MarchMode::kReference);
  auto coarse = p, fine = p;
  coarse.refine_step_m = 2.0f;
  fine.refine_step_m = 0.25f;
  const auto a = test::render_volume_frame(ctx(), frames, scene, volume->get(), view, {96, 80}, coarse,
                                           render::MarchMode::kAccelerated);
  const auto b = test::render_volume_frame(ctx(), frames, scene, volume->get(), view, {96, 80}, fine,
                                           render::MarchMode::kAccelerated);
  const double coarse_db = test::psnr_rgb(a.pixels, truth.pixels),
               fine_db = test::psnr_rgb(b.pixels, truth.pixels);
  std::printf("refine 2 m: %.1f dB, 0.25 m: %.1f dB against the converged march\n", coarse_db, fine_db);
  EXPECT_NE(a.pixels, b.pixels) << "the refinement must change the picture";
  EXPECT_GT(fine_db, coarse_db);
}

// Layers packed ahead (VolumeRenderer::pack_layers, as the planner's worker does), or packed for
// another tile size, draw after set_layers exactly what a renderer created with them draws; bad
// layers are refused by pack_layers with the reason.
TEST_F(VolumeGpu, LayersPackedAheadDrawLikeARendererMadeWithThem) {
  const auto first = two_domes();
  std::vector<ptf::AnalyticNetwork> nets = {
      {"north", 11, {0.2f, 0.9f, 0.3f}, {{{0.0f, 12.0f}, -24.0f, 2.4f}}}};
  const auto next = ptf::make_analytic_layers(nets, {-50.0f, -50.0f}, {50.0f, 50.0f}, 2.5f);
  render::SceneRenderer scene(ctx(), test::make_test_scene({}, 60.0f));
  render::FrameRing frames(ctx());
  const auto view = render::look_at_view({0, -90, 40}, {0, 0, 8}, render::symmetric_fov(50.0f, 1.0f));
  const auto p = dome_params(next);
  auto fresh = render::VolumeRenderer::create(ctx(), next);
  ASSERT_TRUE(fresh.ok());
  const auto want = test::render_volume_frame(ctx(), frames, scene, fresh->get(), view, {96, 80}, p,
                                              render::MarchMode::kAccelerated);
  for (std::uint32_t cells : {render::VolumeOptions{}.tile_cells, render::VolumeOptions{}.tile_cells + 3}) {
    auto swapped = render::VolumeRenderer::create(ctx(), first);
    ASSERT_TRUE(swapped.ok());
    auto packed = render::VolumeRenderer::pack_layers(next, cells);
    ASSERT_TRUE(packed.ok()) << packed.error().message();
    EXPECT_EQ(packed->tile_cells, cells);
    frames.begin();
    ASSERT_TRUE((*swapped)->set_layers(frames, std::move(packed).value()).ok());
    frames.submit();
    frames.wait_all();
    EXPECT_EQ((*swapped)->layers().networks.at(0).name, "north");
    const auto got = test::render_volume_frame(ctx(), frames, scene, swapped->get(), view, {96, 80}, p,
                                               render::MarchMode::kAccelerated);
    ASSERT_EQ(got.pixels.size(), want.pixels.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < got.pixels.size(); ++i) differing += got.pixels[i] != want.pixels[i];
    EXPECT_EQ(differing, 0u) << "bytes differing, packed with " << cells << "-cell tiles";
  }
  auto zero = render::VolumeRenderer::pack_layers(next, 0);
  ASSERT_FALSE(zero.ok());
  EXPECT_NE(zero.error().message().find("at least one cell"), std::string::npos) << zero.error().message();
  ptf::WifiLayers broken = next;
  broken.networks[0].values_dbm.pop_back();
  EXPECT_FALSE(render::VolumeRenderer::pack_layers(broken, 2).ok());
}
