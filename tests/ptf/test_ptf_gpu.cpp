// @brief User PTFs on lavapipe: every example renders, goldens, user silhouette/specular/intersection
// against the built-in pixels, last good PTF after a failed reload, live swap within a bounded
// number of frames, a parameter change reaching the next frame.
#include <gtest/gtest.h>

#include "golden_image.hpp"
#include "image_metrics.hpp"
#include "ptf/analytic_layers.hpp"
#include "ptf/ptf_library.hpp"
#include "ptf_test_files.hpp"
#include "render/live_ptf.hpp"
#include "test_scenes.hpp"
#include "volume_fixture.hpp"
#include "vulkan_fixture.hpp"

using namespace wifixr;

namespace {

constexpr VkExtent2D kSize{256, 192};

// Four networks over a 240 m square: two of them share channel 6 (co-channel), network 0 has a
// confidence falling from 1 (x < 0) to 0 (x = 60 m).
ptf::WifiLayers four_networks() {
  std::vector<ptf::AnalyticNetwork> nets = {
      {"north", 1, {0.9f, 0.35f, 0.1f}, {{{-50.0f, -30.0f}, -25.0f, 2.5f}, {{40.0f, 50.0f}, -27.0f, 2.5f}}},
      {"east6", 6, {0.1f, 0.45f, 0.95f}, {{{25.0f, -40.0f}, -26.0f, 2.5f}}},
      {"west6", 6, {0.2f, 0.8f, 0.3f}, {{{-20.0f, 35.0f}, -26.0f, 2.5f}}},
      {"far11", 11, {0.9f, 0.8f, 0.1f}, {{{65.0f, 5.0f}, -25.0f, 2.5f}}}};
  auto layers = ptf::make_analytic_layers(nets, {-120.0f, -120.0f}, {120.0f, 120.0f}, 2.0f);
  auto& conf = layers.networks[0].confidence;
  conf.assign(std::size_t(layers.nx) * layers.ny, 1.0f);
  for (std::uint32_t j = 0; j < layers.ny; ++j)
    for (std::uint32_t i = 0; i < layers.nx; ++i) {
      const float x = layers.origin_enu_m.x + float(i) * layers.cell_m;
      conf[std::size_t(j) * layers.nx + i] = std::clamp(1.0f - x / 60.0f, 0.0f, 1.0f);
    }
  return layers;
}

ptf::PtfParams base_params(const ptf::WifiLayers& layers) {
  ptf::PtfParams p = ptf::default_params(layers);
  p.iso_dbm = -72.0f;
  p.iso_width_db = 1.5f;
  p.falloff_db_per_m = 0.8f;
  p.box_top_m = 60.0f;
  return p;
}

class PtfGpu : public test::VulkanTest {
 protected:
  void SetUp() override {
    test::VulkanTest::SetUp();
    layers_ = four_networks();
    scene_ = std::make_unique<render::SceneRenderer>(ctx(), test::make_test_scene({}, 120.0f));
    frames_ = std::make_unique<render::FrameRing>(ctx());
    auto v = render::VolumeRenderer::create(ctx(), layers_);
    ASSERT_TRUE(v.ok()) << v.error().message();
    volume_ = std::move(v).value();
    compiler_ = std::make_unique<ptf::PtfCompiler>(render::volume_ptf_host(), std::filesystem::path{});
  }
  void TearDown() override {
    frames_.reset();
    volume_.reset();
    scene_.reset();
    test::VulkanTest::TearDown();
  }

  assets::Rgba8Image frame(const ptf::PtfParams& p, VkExtent2D size = kSize,
                           render::MarchMode mode = render::MarchMode::kAccelerated) {
    const auto view = render::look_at_view(
        {-150, -210, 120}, {0, 0, 10}, render::symmetric_fov(50.0f, float(size.width) / float(size.height)));
    EXPECT_TRUE(volume_->check(p).ok());
    return test::render_volume_frame(ctx(), *frames_, *scene_, volume_.get(), view, size, p, mode);
  }

  // Compiles an example and makes it the renderer's PTF; fills params.user with its defaults.
  void use_example(const std::string& name, ptf::PtfParams& p) {
    auto src = ptf::load_ptf_source((test::examples_dir() / (name + ".ptf.glsl")).string());
    ASSERT_TRUE(src.ok()) << src.error().message();
    auto c = compiler_->compile(*src);
    ASSERT_TRUE(c.ok()) << c.error().message();
    std::vector<ptf::ParamValue> values;
    for (const auto& d : c->source.params) values.push_back(d.default_value);
    ptf::write_user_params(p, c->source.params, values);
    ASSERT_TRUE(volume_->set_user_ptf(*frames_, *c).ok());
  }

  ptf::WifiLayers layers_;
  std::unique_ptr<render::SceneRenderer> scene_;
  std::unique_ptr<render::FrameRing> frames_;
  std::unique_ptr<render::VolumeRenderer> volume_;
  std::unique_ptr<ptf::PtfCompiler> compiler_;
};

int differing_pixels(const assets::Rgba8Image& a, const assets::Rgba8Image& b, int threshold) {
  int n = 0;
  for (std::size_t i = 0; i < a.pixels.size() / 4; ++i) {
    int d = 0;
    for (int c = 0; c < 3; ++c)
      d = std::max(d, std::abs(int(a.pixels[i * 4 + c]) - int(b.pixels[i * 4 + c])));
    if (d > threshold) ++n;
  }
  return n;
}

const test::ImageTolerance kGoldenTolerance{4, 0.003};

}  // namespace

// Every shipped example compiles, renders without a validation message and visibly draws
// something; three have goldens (threshold: every-sample march, co-channel count, difference).
TEST_F(PtfGpu, EveryExampleRendersAndThreeMatchGoldens) {
  const auto base = base_params(layers_);
  volume_->use_builtin_ptf(*frames_);
  ptf::PtfParams none = base;
  for (auto& n : none.networks) n.enabled = 0;
  const auto empty = frame(none);  // the scene with nothing drawn by the volume
  for (const auto& name : test::example_names()) {
    ptf::PtfParams p = base;
    use_example(name, p);
    const auto img = frame(p);
    const int drawn = differing_pixels(img, empty, 8);
    EXPECT_GT(drawn, int(kSize.width * kSize.height / 50)) << name << " draws almost nothing";
    if (name == "threshold" || name == "cochannel" || name == "difference") {
      EXPECT_TRUE(test::matches_golden(img, "ptf_example_" + name, kGoldenTolerance)) << name;
    }
  }
}

// The paper's three PTFs written as user PTFs give the built-in pixels (same maths via the
// library helpers). Tolerance: 2 levels per channel on at most 0.2% of pixels (lavapipe may
// contract the two modules' float ops differently).
TEST_F(PtfGpu, UserSilhouetteSpecularIntersectionMatchBuiltIn) {
  struct Case {
    const char* example;
    ptf::PtfMix mix;
  };
  for (const Case c : {Case{"silhouette", ptf::PtfMix::kSilhouette}, Case{"specular", ptf::PtfMix::kSpecular},
                       Case{"intersection", ptf::PtfMix::kIntersection}}) {
    ptf::PtfParams p = base_params(layers_);
    ptf::apply_mix(p, c.mix);
    volume_->use_builtin_ptf(*frames_);
    const auto builtin = frame(p);
    use_example(c.example, p);
    const auto user = frame(p);
    ptf::PtfParams plain = base_params(layers_);
    volume_->use_builtin_ptf(*frames_);
    const auto base = frame(plain);
    EXPECT_GT(differing_pixels(builtin, base, 8), 200)
        << c.example << ": the mix must change the picture for this to mean anything";
    const int beyond = differing_pixels(user, builtin, 2);
    EXPECT_LE(beyond, int(kSize.width * kSize.height / 500))
        << c.example << ": " << beyond << " pixels differ by > 2";
    EXPECT_GT(test::psnr_rgb(user.pixels, builtin.pixels), 45.0) << c.example;
  }
}

// A live library: the file is edited to something broken; the renderer keeps drawing the last
// good PTF, pixel for pixel, and the error names the user's line.
TEST_F(PtfGpu, FailedReloadKeepsTheLastGoodPtfRendering) {
  test::TempFolder dir("ptf-gpu-reload");
  const auto file = dir.path / "live.ptf.glsl";
  test::write_text(file, test::read_text(test::examples_dir() / "strongest.ptf.glsl"));
  ptf::PtfLibrary lib(*compiler_, {});
  lib.add_file(file);
  render::LivePtf live(lib, 1);
  ptf::PtfParams p = base_params(layers_);
  frames_->begin();
  ASSERT_TRUE(live.before_frame(*frames_, *volume_, p));
  frames_->submit();
  const std::string key = volume_->user_ptf_key();
  ASSERT_FALSE(key.empty());
  const auto good = frame(p);

  std::string text = test::read_text(file);
  text.insert(text.find("return ptf_accum_end(acc);"), "float broken = ;\n  ");
  test::write_text(file, text);
  frames_->begin();
  EXPECT_FALSE(live.before_frame(*frames_, *volume_, p));
  frames_->submit();
  EXPECT_EQ(volume_->user_ptf_key(), key);
  const auto after = frame(p);
  EXPECT_EQ(differing_pixels(after, good, 0), 0) << "the last good PTF must still render";
  EXPECT_NE(lib.last_error().find(file.string() + ":13:"), std::string::npos) << lib.last_error();
}

// Frames rendered continuously while the file changes: the new PTF is drawn within
// poll_every_frames frames of the save, and the old pipeline goes through deferred deletion
// (validation would report a pipeline destroyed while in use).
TEST_F(PtfGpu, FileChangeSwapsThePtfWithinBoundedFrames) {
  constexpr std::uint32_t kPollEvery = 4;
  constexpr VkExtent2D kSmall{96, 72};
  test::TempFolder dir("ptf-gpu-swap");
  const auto file = dir.path / "swap.ptf.glsl";
  test::write_text(file, test::read_text(test::examples_dir() / "strongest.ptf.glsl"));
  ptf::PtfLibrary lib(*compiler_, {});
  lib.add_file(file);
  render::LivePtf live(lib, kPollEvery);
  ptf::PtfParams p = base_params(layers_);
  const auto view =
      render::look_at_view({-150, -210, 120}, {0, 0, 10}, render::symmetric_fov(50.0f, 96.0f / 72.0f));
  render::OffscreenTarget target(ctx(), kSmall);
  const auto one_frame = [&] {
    frames_->begin();
    const bool swapped = live.before_frame(*frames_, *volume_, p);
    scene_->record(*frames_, view, target.ref());
    volume_->record(*frames_, view, target.ref(), p);
    frames_->submit();  // no wait: frames stay in flight as in the walkthrough
    return swapped;
  };
  for (int i = 0; i < 6; ++i) one_frame();
  const std::string before = volume_->user_ptf_key();
  ASSERT_FALSE(before.empty());
  frames_->wait_all();
  const auto old_image = target.read_color();
  test::write_text(file, test::read_text(test::examples_dir() / "not_strongest.ptf.glsl"));
  int frames_until_swap = -1;
  for (int i = 1; i <= int(kPollEvery) + 1 && frames_until_swap < 0; ++i)
    if (one_frame()) frames_until_swap = i;
  ASSERT_GT(frames_until_swap, 0) << "no swap within " << kPollEvery + 1 << " frames";
  EXPECT_LE(frames_until_swap, int(kPollEvery));
  EXPECT_NE(volume_->user_ptf_key(), before);
  frames_->wait_all();
  EXPECT_GT(differing_pixels(target.read_color(), old_image, 8), 20)
      << "the swapped PTF must be what is drawn";
}

// Background compile and background pipeline build (the walkthrough's setting): while the new
// version compiles and its pipeline builds, frames go on drawing the old PTF pixel for pixel; the
// first frame after the build is ready swaps. Frames are recorded while the worker builds, with
// the validation layer watching.
TEST_F(PtfGpu, BackgroundReloadKeepsDrawingTheOldPtfUntilTheNewOneIsReady) {
  constexpr VkExtent2D kSmall{96, 72};
  test::TempFolder dir("ptf-gpu-background");
  const auto file = dir.path / "bg.ptf.glsl";
  test::write_text(file, test::read_text(test::examples_dir() / "strongest.ptf.glsl"));
  ptf::PtfLibraryOptions options;
  options.background = true;
  ptf::PtfLibrary lib(*compiler_, {}, options);
  lib.add_file(file);
  render::LivePtf live(lib, 1, /*background_pipelines=*/true);
  ptf::PtfParams p = base_params(layers_);
  const auto view =
      render::look_at_view({-150, -210, 120}, {0, 0, 10}, render::symmetric_fov(50.0f, 96.0f / 72.0f));
  render::OffscreenTarget target(ctx(), kSmall);
  const auto one_frame = [&] {
    frames_->begin();
    const bool swapped = live.before_frame(*frames_, *volume_, p);
    scene_->record(*frames_, view, target.ref());
    volume_->record(*frames_, view, target.ref(), p);
    frames_->submit();
    return swapped;
  };
  lib.poll();
  lib.wait_for_compiles();
  EXPECT_FALSE(one_frame()) << "the pipeline is built in the background";
  live.wait_for_pipeline();
  ASSERT_TRUE(one_frame());
  const std::string old_key = volume_->user_ptf_key();
  ASSERT_EQ(old_key, lib.current()->good->key);
  frames_->wait_all();
  const auto old_image = target.read_color();

  test::write_text(file, test::read_text(test::examples_dir() / "not_strongest.ptf.glsl"));
  EXPECT_FALSE(one_frame()) << "the save is seen, the compile queued";
  lib.wait_for_compiles();
  EXPECT_FALSE(one_frame()) << "compiled: the pipeline build starts";
  EXPECT_EQ(volume_->user_ptf_key(), old_key);
  frames_->wait_all();
  EXPECT_EQ(differing_pixels(target.read_color(), old_image, 0), 0) << "the old PTF draws until the swap";
  bool swapped = false;
  for (int i = 0; i < 3 && live.building(); ++i) swapped = one_frame() || swapped;  // frames while it builds
  live.wait_for_pipeline();
  swapped = swapped || one_frame();
  EXPECT_TRUE(swapped) << "the first frame after the build swaps";
  EXPECT_EQ(volume_->user_ptf_key(), lib.current()->good->key);
  EXPECT_NE(volume_->user_ptf_key(), old_key);
  frames_->wait_all();
  EXPECT_GT(differing_pixels(target.read_color(), old_image, 8), 20) << "the new PTF is what is drawn";
}

// A parameter value change is a uniform write: the next frame shows it, no swap happens.
TEST_F(PtfGpu, ParameterChangeReachesTheNextFrameWithoutASwap) {
  test::TempFolder dir("ptf-gpu-param");
  const auto file = dir.path / "threshold.ptf.glsl";
  test::write_text(file, test::read_text(test::examples_dir() / "threshold.ptf.glsl"));
  ptf::PtfLibrary lib(*compiler_, {});
  lib.add_file(file);
  render::LivePtf live(lib, 1);
  ptf::PtfParams p = base_params(layers_);
  const auto render_live = [&] {
    frames_->begin();
    const bool swapped = live.before_frame(*frames_, *volume_, p);
    frames_->submit();
    return std::make_pair(swapped, frame(p, {128, 96}));
  };
  const auto [first_swap, a] = render_live();
  EXPECT_TRUE(first_swap);
  ASSERT_TRUE(lib.set_value_text("threshold_dbm", "-60").ok());
  ASSERT_TRUE(lib.set_value_text("highlight", "(0.9, 0.1, 0.9)").ok());
  const auto [second_swap, b] = render_live();
  EXPECT_FALSE(second_swap);
  EXPECT_GT(differing_pixels(a, b, 8), 100);
}

// `@march every_sample`: a PTF drawing the −67 dBm surface (away from the −72 dBm iso band) is
// only fully seen when it declares it; with the default band march, space skipping hides much of it.
TEST_F(PtfGpu, EverySampleDeclarationLetsAPtfDrawAwayFromTheBand) {
  const std::string text = test::read_text(test::examples_dir() / "threshold.ptf.glsl");
  std::string band_only = text;
  band_only.replace(band_only.find("// @march every_sample"), 22, "// @march band");
  ptf::PtfParams p = base_params(layers_);
  ptf::PtfParams none = p;
  for (auto& n : none.networks) n.enabled = 0;
  volume_->use_builtin_ptf(*frames_);
  const auto empty = frame(none, {128, 96});
  int drawn[2] = {0, 0};
  const std::string variants[2] = {text, band_only};
  for (int v = 0; v < 2; ++v) {
    auto src = ptf::parse_ptf_source("threshold.ptf.glsl", variants[v]);
    ASSERT_TRUE(src.ok()) << src.error().message();
    auto c = compiler_->compile(*src);
    ASSERT_TRUE(c.ok()) << c.error().message();
    std::vector<ptf::ParamValue> values;
    for (const auto& d : c->source.params) values.push_back(d.default_value);
    ptf::write_user_params(p, c->source.params, values);
    ASSERT_TRUE(volume_->set_user_ptf(*frames_, *c).ok());
    drawn[v] = differing_pixels(frame(p, {128, 96}), empty, 8);
  }
  EXPECT_GT(drawn[0], 128 * 96 / 20) << "every_sample must draw the threshold surfaces";
  EXPECT_LT(drawn[1] * 2, drawn[0]) << "without the declaration the band march skips much of them ("
                                    << drawn[1] << " vs " << drawn[0] << " pixels)";
}

// A user PTF under multiview stereo (both eyes in one pass) gives each eye the pixels of a
// per-eye pass: the swap also replaces the multiview copy of the pipeline. Volume only (no scene
// passes): lavapipe mis-renders clipped scene primitives in multiview passes (docs/STEREO.md).
TEST_F(PtfGpu, UserPtfUnderMultiviewMatchesPerEyePasses) {
  constexpr VkExtent2D kEye{96, 80};
  const render::ScenePasses kNoScene{false, false, false, false};
  ptf::PtfParams p = base_params(layers_);
  ptf::apply_mix(p, ptf::PtfMix::kSilhouette);
  const auto fov = render::symmetric_fov(50.0f, 96.0f / 80.0f);
  const std::array<render::View, 2> views = {render::look_at_view({-150.032f, -210, 120}, {0, 0, 10}, fov),
                                             render::look_at_view({-149.968f, -210, 120}, {0, 0, 10}, fov)};
  const auto stereo_frame = [&] {
    render::OffscreenTarget stereo(ctx(), kEye, 2);
    frames_->begin();
    scene_->record(*frames_, std::span<const render::View>(views), stereo.ref(), kNoScene);
    volume_->record(*frames_, std::span<const render::View>(views), stereo.ref(), p);
    frames_->submit();
    frames_->wait_all();
    return std::array<assets::Rgba8Image, 2>{stereo.read_color(0), stereo.read_color(1)};
  };
  const auto builtin_stereo = stereo_frame();  // builds the built-in multiview copy first
  use_example("silhouette", p);
  const auto user_stereo = stereo_frame();
  for (int eye = 0; eye < 2; ++eye) {
    const auto per_eye =
        test::render_volume_frame(ctx(), *frames_, *scene_, volume_.get(), views[std::size_t(eye)], kEye, p,
                                  render::MarchMode::kAccelerated, kNoScene);
    EXPECT_EQ(differing_pixels(user_stereo[std::size_t(eye)], per_eye, 0), 0) << "eye " << eye;
    EXPECT_LE(differing_pixels(user_stereo[std::size_t(eye)], builtin_stereo[std::size_t(eye)], 2),
              int(96 * 80 / 500))
        << "eye " << eye << ": the user silhouette matches the built-in one";
  }
}
