// @brief Golden images of the PTF mixes (paper Table 1 columns, Figs. 5–7 pairs) on the default campus,
// and the accelerated march against the fine reference march on the same configurations.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "assets/scene/scene.hpp"
#include "generated_campus.hpp"
#include "golden_image.hpp"
#include "image_metrics.hpp"
#include "ptf/analytic_layers.hpp"
#include "volume_fixture.hpp"
#include "vulkan_fixture.hpp"

using namespace wifixr;

namespace {

constexpr std::uint32_t kWidth = 384, kHeight = 288;

struct Camera {
  const char* name;
  glm::vec3 eye, target;
};
// Exterior: the scene goldens' oblique overview. Interior: a planner standing on the avenue
// (eye height 1.7 m, inside the volume box).
const Camera kExterior{"ext", {-420, -520, 300}, {0, 0, 0}};
const Camera kInterior{"int", {8, -200, 1.7f}, {-30, -87, 12}};
// Closer exterior view for the with/without pairs.
const Camera kClose{"close", {-150, -330, 110}, {-20, -120, 10}};
// Hard views for the band shells: rays that graze the bands for hundreds of metres at 6 m above
// ground, and a look straight down into the nested domes of neighbouring APs.
const Camera kGrazing{"graze", {-300, -420, 6}, {300, 200, 4}};
const Camera kAbove{"above", {-20, -125, 70}, {-20, -120, 0}};

class VolumeGoldens : public test::VulkanTest {
 protected:
  static void SetUpTestSuite() {
    campus_ = new test::GeneratedCampus("volume-campus");
    scene_ = campus_->scene();
    layers5_ = new ptf::WifiLayers(ptf::default_campus_networks());
  }
  static void TearDownTestSuite() {
    delete campus_;
    campus_ = nullptr;
    scene_ = nullptr;
    delete layers5_;
    layers5_ = nullptr;
  }
  void SetUp() override {
    test::VulkanTest::SetUp();
    ASSERT_NE(scene_, nullptr) << "the default campus did not generate or load";
    scene_renderer_ = std::make_unique<render::SceneRenderer>(ctx(), *scene_);
    // These goldens are the volume's: the trees behind it stay meshes, so that they do not move
    // with the trees' level of detail (which test_scene_goldens.cpp covers).
    scene_renderer_->set_tree_lod({.enabled = false});
    frames_ = std::make_unique<render::FrameRing>(ctx());
    auto v = render::VolumeRenderer::create(ctx(), *layers5_);
    ASSERT_TRUE(v.ok()) << v.error().message();
    volume_ = std::move(v).value();
  }
  void TearDown() override {
    frames_.reset();
    volume_.reset();
    scene_renderer_.reset();
    test::VulkanTest::TearDown();
  }

  // Params for `networks` networks (1: only the first is enabled) and a mix.
  static ptf::PtfParams params(int networks, ptf::PtfMix mix) {
    ptf::PtfParams p = ptf::default_params(*layers5_);
    for (int i = networks; i < p.network_count; ++i) p.networks[i].enabled = 0;
    ptf::apply_mix(p, mix);
    return p;
  }

  assets::Rgba8Image render(const Camera& cam, const ptf::PtfParams& p, render::MarchMode mode,
                            VkExtent2D size = {kWidth, kHeight}) {
    EXPECT_TRUE(volume_->check(p).ok());
    const auto view = render::look_at_view(
        cam.eye, cam.target, render::symmetric_fov(55.0f, float(size.width) / float(size.height)));
    return test::render_volume_frame(ctx(), *frames_, *scene_renderer_, volume_.get(), view, size, p, mode);
  }

  static test::GeneratedCampus* campus_;
  static const assets::Scene* scene_;
  static ptf::WifiLayers* layers5_;
  std::unique_ptr<render::SceneRenderer> scene_renderer_;
  std::unique_ptr<render::FrameRing> frames_;
  std::unique_ptr<render::VolumeRenderer> volume_;
};
test::GeneratedCampus* VolumeGoldens::campus_ = nullptr;
const assets::Scene* VolumeGoldens::scene_ = nullptr;
ptf::WifiLayers* VolumeGoldens::layers5_ = nullptr;

const test::ImageTolerance kTolerance{4, 0.003};

std::string mix_id(ptf::PtfMix mix) {
  std::string s = ptf::mix_name(mix);
  for (char& c : s)
    if (c == '+') c = '_';
  return s;
}

// A march's image and the reference it was compared with, for a look at where they differ.
void write_pair(const std::string& prefix, const Camera& cam, int networks, ptf::PtfMix mix,
                const assets::Rgba8Image& actual, const assets::Rgba8Image& reference) {
  const auto dir = std::filesystem::path(WIFIXR_TEST_OUTPUT_DIR) / "images";
  std::filesystem::create_directories(dir);
  const std::string stem = prefix + cam.name + std::to_string(networks) + "_" + mix_id(mix);
  (void)assets::write_png(dir / (stem + ".actual.png"), actual);
  (void)assets::write_png(dir / (stem + ".reference.png"), reference);
}

}  // namespace

// Table 1: {1, 5} networks × {exterior, interior} × six mixes, accelerated mode.
TEST_F(VolumeGoldens, Table1Mixes) {
  for (const Camera* cam : {&kExterior, &kInterior})
    for (int networks : {5, 1})
      for (const auto mix : ptf::kAllMixes) {
        const std::string name =
            "volume_" + std::string(cam->name) + std::to_string(networks) + "_" + mix_id(mix);
        EXPECT_TRUE(test::matches_golden(render(*cam, params(networks, mix), render::MarchMode::kAccelerated),
                                         name, kTolerance));
      }
}

// With/without pairs at a closer camera: silhouette (Fig. 5), specular (Fig. 6) and
// intersection of any two networks' bands (Fig. 7).
TEST_F(VolumeGoldens, FigurePairs) {
  struct Pair {
    const char* name;
    ptf::PtfMix with;
  };
  for (const Pair& pr :
       {Pair{"fig5_silhouette", ptf::PtfMix::kSilhouette}, Pair{"fig6_specular", ptf::PtfMix::kSpecular},
        Pair{"fig7_intersection", ptf::PtfMix::kIntersection}}) {
    const auto without = render(kClose, params(5, ptf::PtfMix::kBase), render::MarchMode::kAccelerated);
    const auto with = render(kClose, params(5, pr.with), render::MarchMode::kAccelerated);
    EXPECT_TRUE(test::matches_golden(without, std::string("volume_") + pr.name + "_without", kTolerance));
    EXPECT_TRUE(test::matches_golden(with, std::string("volume_") + pr.name + "_with", kTolerance));
    EXPECT_LT(test::psnr_rgb(with.pixels, without.pixels), 40.0)
        << pr.name << ": the PTF must change the picture";
  }
}

// The accelerated march (tile walk), the band shells and the shells at half resolution
// (MarchMode::kShellsHalf) against the reference (uniform) march at 1/8 of the step, which is the
// converged image; the 1 m reference's own figure is bench_volume's.
// The golden cameras and the hard views (inside the slabs, grazing, nested domes from above, rays
// stopped by buildings in the interior view) at half the goldens' size: the fine reference costs
// ~8 uniform marches.
TEST_F(VolumeGoldens, AcceleratedAndShellsMatchReferenceWithin40dB) {
  for (const Camera* cam : {&kExterior, &kInterior, &kGrazing, &kAbove})
    for (int networks : {5, 1})
      for (const auto mix : {ptf::PtfMix::kBase, ptf::PtfMix::kAll}) {
        const bool golden_camera = cam == &kExterior || cam == &kInterior;
        if (!golden_camera && (networks == 5) != (mix == ptf::PtfMix::kAll))
          continue;  // 2 cases per hard view
        auto p = params(networks, mix);
        const VkExtent2D half{kWidth / 2, kHeight / 2};
        const auto walked = render(*cam, p, render::MarchMode::kAccelerated, half);
        const auto shells = render(*cam, p, render::MarchMode::kShells, half);
        const auto upsampled = render(*cam, p, render::MarchMode::kShellsHalf, half);
        p.step_m /= 8.0f;
        p.refine_step_m = std::min(p.refine_step_m, p.step_m);
        const auto fine = render(*cam, p, render::MarchMode::kReference, half);
        const double walked_db = test::psnr_rgb(walked.pixels, fine.pixels);
        const double shells_db = test::psnr_rgb(shells.pixels, fine.pixels);
        const double upsampled_db = test::psnr_rgb(upsampled.pixels, fine.pixels);
        std::printf(
            "%-5s %d networks %-20s accelerated %.1f dB, shells %.1f dB, half resolution %.1f dB (vs 1/8 m "
            "reference)\n",
            cam->name, networks, ptf::mix_name(mix), walked_db, shells_db, upsampled_db);
        EXPECT_GE(walked_db, 40.0) << cam->name << " " << networks << " " << ptf::mix_name(mix);
        EXPECT_GE(shells_db, 40.0) << cam->name << " " << networks << " " << ptf::mix_name(mix)
                                   << " (shells)";
        if (shells_db < 40.0) write_pair("shells_", *cam, networks, mix, shells, fine);
        // From the exterior camera at this size a tree is a pixel or two: the half resolution's
        // bound holds at the goldens' size there (next test).
        if (cam == &kExterior) continue;
        EXPECT_GE(upsampled_db, 40.0)
            << cam->name << " " << networks << " " << ptf::mix_name(mix) << " (half resolution)";
        if (upsampled_db < 40.0) write_pair("half_", *cam, networks, mix, upsampled, fine);
      }
}

// The half resolution from the exterior camera at the goldens' size, all five networks and every
// PTF term (measured 40.8 dB; 38.0 dB at half this size).
TEST_F(VolumeGoldens, HalfResolutionExteriorMatchesReferenceWithin40dB) {
  auto p = params(5, ptf::PtfMix::kAll);
  const auto upsampled = render(kExterior, p, render::MarchMode::kShellsHalf);
  p.step_m /= 8.0f;
  p.refine_step_m = std::min(p.refine_step_m, p.step_m);
  const auto fine = render(kExterior, p, render::MarchMode::kReference);
  const double db = test::psnr_rgb(upsampled.pixels, fine.pixels);
  std::printf("ext 5 networks all, %ux%u: half resolution %.1f dB (vs 1/8 m reference)\n", kWidth, kHeight,
              db);
  EXPECT_GE(db, 40.0);
  if (db < 40.0) write_pair("half_", kExterior, 5, ptf::PtfMix::kAll, upsampled, fine);
}
