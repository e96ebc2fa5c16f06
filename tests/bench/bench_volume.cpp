// @brief Benchmark: the paper's Table 1 on this machine — volume pass ms/frame per PTF mix, march mode,
// network count and camera, with PSNR of the 1 m reference and the accelerated march against a
// ground truth at 1/8 of the step.
//
// Usage: bench_volume [--sizes 1024,512] [--psnr-size 256] [--json OUT.json] [--quick] [--filter S]
//                     [--alt-refine M]
// --alt-refine M: also time the accelerated march with refine_step_m = M (and its PSNR), side by
// side with the default refinement, as extra columns.
// Times are process CPU time (all lavapipe threads) of submit + completion of a command buffer holding only
// the volume pass (the scene passes are drawn once beforehand into the same target), after a warm-up frame
// (lavapipe compiles the shader at the first draw). Fast modes: median of up to 5 frames or 1 s;
// slow modes: one frame. PSNR is measured once per case (with the last size's row) on images
// of --psnr-size (0: skip), because the ground truth costs ~8 reference frames.
// --quick: 512 only, 5-network cases only. CPU time is used because the cores are shared: wall
// time then depends on other jobs, the work done does not (much).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "assets/generate/default_campus.hpp"
#include "assets/scene/scene.hpp"
#include "bench_campus.hpp"
#include "common/atomic_file.hpp"
#include "frame_stats.hpp"
#include "image_metrics.hpp"
#include "ptf/analytic_layers.hpp"
#include "render/frame_ring.hpp"
#include "render/render_target.hpp"
#include "render/scene_renderer.hpp"
#include "render/vk_context.hpp"
#include "render/volume_renderer.hpp"
#include "volume_pass_timing.hpp"

using namespace wifixr;
using Clock = std::chrono::steady_clock;

namespace {

struct Camera {
  const char* name;
  glm::vec3 eye, target;
};
// Exterior overview, a planner on the avenue (inside the volume), and rays grazing the bands at 6 m.
const Camera kCameras[] = {{"exterior", {-420, -520, 300}, {0, 0, 0}},
                           {"interior", {8, -200, 1.7f}, {-30, -87, 12}},
                           {"grazing", {-300, -420, 6}, {300, 200, 4}}};

// One ring and one target per size for the whole run: SceneRenderer caches descriptor sets by
// the ring's uniform buffer handle, so rings must not come and go under it.
struct Bench {
  render::VulkanContext& ctx;
  render::SceneRenderer& scene;
  render::VolumeRenderer& volume;
  render::FrameRing& ring;
  std::map<std::uint32_t, std::unique_ptr<render::OffscreenTarget>> targets;
  render::OffscreenTarget& target(std::uint32_t size) {
    auto& t = targets[size];
    if (!t) t = std::make_unique<render::OffscreenTarget>(ctx, VkExtent2D{size, size});
    return *t;
  }
};

render::View make_view(const Camera& c, std::uint32_t size) {
  (void)size;
  return render::look_at_view(c.eye, c.target, render::symmetric_fov(55.0f, 1.0f));
}

// Process CPU ms per volume pass (all lavapipe threads: the work done, stable when other jobs
// share the cores; wall time is printed at the end for the last case): the median of 3 to 5 frames
// (more only while under a second), or one frame for `slow` modes.
double time_volume(Bench& b, const Camera& cam, std::uint32_t size, const ptf::PtfParams& p,
                   render::MarchMode mode, bool slow) {
  auto& target = b.target(size);
  auto& ring = b.ring;
  const auto view = make_view(cam, size);
  ring.begin();
  b.scene.record(ring, view, target.ref());
  ring.submit();
  ring.wait_all();
  std::vector<double> times;
  const auto start = Clock::now();
  const int max_frames = slow ? 1 : 5;
  for (int f = 0; f < max_frames; ++f) {
    times.push_back(bench::volume_pass_cpu_ms(ring, b.volume, view, target.ref(), p, mode));
    if (f >= 2 && std::chrono::duration<double>(Clock::now() - start).count() > 1.0) break;
  }
  return bench::median(std::move(times));
}

std::vector<std::uint8_t> image(Bench& b, const Camera& cam, std::uint32_t size, const ptf::PtfParams& p,
                                render::MarchMode mode) {
  auto& target = b.target(size);
  auto& ring = b.ring;
  const auto view = make_view(cam, size);
  ring.begin();
  b.scene.record(ring, view, target.ref());
  b.volume.record(ring, view, target.ref(), p, mode);
  ring.submit();
  ring.wait_all();
  return target.read_color().pixels;
}

// JSON has no infinity: identical images are written as 999 dB.
double finite_db(double db) {
  return std::isfinite(db) ? db : 999.0;
}

std::vector<std::uint32_t> parse_sizes(const std::string& s) {
  std::vector<std::uint32_t> out;
  std::stringstream in(s);
  std::string part;
  while (std::getline(in, part, ',')) out.push_back(std::uint32_t(std::max(16, std::atoi(part.c_str()))));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::uint32_t> sizes = {1024, 512};
  std::uint32_t psnr_size = 256;
  bool quick = false;
  bool compare = false;  // only the fragment-vs-compute table
  std::string filter;    // substring of "SIZE/NETWORKS/CAMERA/MIX": run only matching cases
  std::string json_path = "bench_volume.json";
  float alt_refine = 0.0f;  // 0: no alternative refinement column
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--sizes") && i + 1 < argc)
      sizes = parse_sizes(argv[++i]);
    else if (!std::strcmp(argv[i], "--psnr-size") && i + 1 < argc)
      psnr_size = std::uint32_t(std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--json") && i + 1 < argc)
      json_path = argv[++i];
    else if (!std::strcmp(argv[i], "--quick"))
      quick = true;
    else if (!std::strcmp(argv[i], "--compute-compare"))
      compare = true;
    else if (!std::strcmp(argv[i], "--filter") && i + 1 < argc)
      filter = argv[++i];
    else if (!std::strcmp(argv[i], "--alt-refine") && i + 1 < argc) {
      const char* text = argv[++i];
      char* end = nullptr;
      alt_refine = std::strtof(text, &end);
      if (end == text || *end != '\0' || !(alt_refine > 0.0f))
        return std::fprintf(stderr, "--alt-refine: expected a refinement step in metres > 0, got '%s'\n",
                            text),
               2;
    } else {
      std::fprintf(stderr,
                   "usage: bench_volume [--sizes 1024,512] [--psnr-size 256] [--json OUT.json] [--quick] "
                   "[--filter S] [--compute-compare] [--alt-refine M]\n");
      return 2;
    }
  }
  if (quick) sizes = {512};
  auto campus = bench::open_default_campus();
  if (!campus.ok()) return std::fprintf(stderr, "%s\n", campus.error().message().c_str()), 1;
  assets::Scene* scene = &campus->scene;
  render::VulkanContext* ctx = campus->ctx.get();
  const auto layers = ptf::default_campus_networks();
  render::SceneRenderer scene_renderer(*ctx, *scene);
  // Feature variants built in the frame that first needs them (the warm-up frames below), so no
  // timed frame builds one; `generic` (no variants) is the baseline of that specialisation.
  render::VolumeOptions vopt;
  vopt.variants = render::VolumeOptions::Variants::kInFrame;
  // Every (mix, shown set, mode) of a run stays built: a dropped variant would be rebuilt inside a
  // timed frame (a full run uses ~36, near the default cap of 48).
  vopt.max_variants = 1024;
  auto volume = render::VolumeRenderer::create(*ctx, layers, vopt);
  if (!volume.ok()) return std::fprintf(stderr, "%s\n", volume.error().message().c_str()), 1;
  render::VolumeOptions gopt;
  gopt.variants = render::VolumeOptions::Variants::kOff;
  auto generic = render::VolumeRenderer::create(*ctx, layers, gopt);
  if (!generic.ok()) return std::fprintf(stderr, "%s\n", generic.error().message().c_str()), 1;
  render::FrameRing ring(*ctx, 2, 256 * 1024);
  Bench b{*ctx, scene_renderer, **volume, ring, {}};
  Bench bg{*ctx, scene_renderer, **generic, ring, {}};

  {  // warm-up: each mode's pipeline is built, and its shader compiled, at its first draw
    auto p = ptf::default_params(layers);
    for (auto mode :
         {render::MarchMode::kAccelerated, render::MarchMode::kReference, render::MarchMode::kFloor})
      (void)time_volume(b, kCameras[0], 64, p, mode, true);
  }
  if (compare) {
    // Fragment pass vs compute pass (8x8 workgroups + blend) for the same march, 5 networks, base mix.
    render::VolumeOptions copt;
    copt.compute = true;
    auto compute = render::VolumeRenderer::create(*ctx, layers, copt);
    if (!compute.ok()) return std::fprintf(stderr, "%s\n", compute.error().message().c_str()), 1;
    Bench bc{*ctx, scene_renderer, **compute, ring, {}};
    auto p = ptf::default_params(layers);
    (void)time_volume(bc, kCameras[0], 64, p, render::MarchMode::kAccelerated, true);  // compile
    std::printf("fragment vs compute pass on %s (process CPU ms per frame, 5 networks, base)\n",
                ctx->properties().deviceName);
    std::printf("%-5s %-9s %-12s %12s %12s %8s\n", "size", "camera", "mode", "fragment ms", "compute ms",
                "c/f");
    std::string cj =
        "{\n  \"device\": \"" + std::string(ctx->properties().deviceName) + "\",\n  \"compare\": [\n";
    bool first_row = true;
    for (std::uint32_t size : sizes)
      for (const Camera& cam : kCameras)
        for (const auto mode :
             {render::MarchMode::kFloor, render::MarchMode::kAccelerated, render::MarchMode::kReference}) {
          if (mode == render::MarchMode::kReference && size > 512) continue;
          const bool slow = mode == render::MarchMode::kReference;
          const double f = time_volume(b, cam, size, p, mode, slow);
          const double c = time_volume(bc, cam, size, p, mode, slow);
          std::printf("%-5u %-9s %-12s %12.1f %12.1f %7.2fx\n", size, cam.name, render::march_mode_name(mode),
                      f, c, c / f);
          std::fflush(stdout);
          char line[256];
          std::snprintf(line, sizeof line,
                        "%s    {\"size\": %u, \"camera\": \"%s\", \"mode\": \"%s\", \"fragment_ms\": %.2f, "
                        "\"compute_ms\": %.2f}",
                        first_row ? "" : ",\n", size, cam.name, render::march_mode_name(mode), f, c);
          cj += line;
          first_row = false;
        }
    cj += "\n  ]\n}\n";
    auto w = write_file_atomic(json_path, cj);
    if (!w.ok()) return std::fprintf(stderr, "%s\n", w.error().message().c_str()), 1;
    std::printf("wrote %s\n", json_path.c_str());
    return 0;
  }
  std::printf("volume pass on %s; default campus, analytic 2.4 GHz networks (ch 1,4,6,9,11), iso %.0f dBm\n",
              ctx->properties().deviceName, double(ptf::default_params(layers).iso_dbm));
  std::printf("%-5s %-3s %-9s %-20s %9s %9s %9s %7s %7s %9s %9s %8s %8s %8s %8s", "size", "net", "camera",
              "mix", "floor ms", "ref ms", "accel ms", "ref/acc", "acc/flr", "generic", "shells ms",
              "shl/flr", "gt ms", "ref dB", "acc dB");
  std::printf(" %8s %9s %8s %8s", "shl dB", "half ms", "hlf/flr", "half dB");
  if (alt_refine > 0.0f) std::printf("  refine %.3g m: %9s %8s", double(alt_refine), "accel ms", "acc dB");
  std::printf("\n");
  std::string json = "{\n  \"device\": \"" + std::string(ctx->properties().deviceName) +
                     "\",\n  \"psnr_size\": " + std::to_string(psnr_size) + ",\n  \"results\": [\n";
  bool first = true;
  for (std::uint32_t size : sizes)
    for (int networks : {1, 5}) {
      if (quick && networks == 1) continue;
      for (const Camera& cam : kCameras)
        for (const auto mix : ptf::kAllMixes) {
          const std::string id = std::to_string(size) + "/" + std::to_string(networks) + "/" + cam.name +
                                 "/" + ptf::mix_name(mix);
          if (!filter.empty() && id.find(filter) == std::string::npos) continue;
          auto p = ptf::default_params(layers);
          for (int i = networks; i < p.network_count; ++i) p.networks[i].enabled = 0;
          ptf::apply_mix(p, mix);
          for (auto mode :
               {render::MarchMode::kAccelerated, render::MarchMode::kReference, render::MarchMode::kFloor,
                render::MarchMode::kShells, render::MarchMode::kShellsHalf})
            (void)time_volume(b, cam, 64, p, mode, true);  // builds this mix's variants, compiles them
          (void)time_volume(bg, cam, 64, p, render::MarchMode::kAccelerated, true);
          const double generic_ms = time_volume(bg, cam, size, p, render::MarchMode::kAccelerated, false);
          const double floor_ms = time_volume(b, cam, size, p, render::MarchMode::kFloor, false);
          const double acc_ms = time_volume(b, cam, size, p, render::MarchMode::kAccelerated, false);
          const double shells_ms = time_volume(b, cam, size, p, render::MarchMode::kShells, false);
          const double half_ms = time_volume(b, cam, size, p, render::MarchMode::kShellsHalf, false);
          const double ref_ms = time_volume(b, cam, size, p, render::MarchMode::kReference, true);
          auto alt = p;
          alt.refine_step_m = std::min(alt_refine, p.step_m);
          const double alt_ms = alt_refine > 0.0f
                                    ? time_volume(b, cam, size, alt, render::MarchMode::kAccelerated, false)
                                    : -1.0;
          double gt_ms = -1, ref_db = -1, acc_db = -1, alt_db = -1, shells_db = -1, half_db = -1;
          if (size == sizes.back() && psnr_size > 0) {
            auto gt = p;
            gt.step_m = p.step_m / 8.0f;
            gt.refine_step_m = std::min(p.refine_step_m, gt.step_m);
            const auto t0 = Clock::now();
            const auto truth = image(b, cam, psnr_size, gt, render::MarchMode::kReference);
            gt_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
            ref_db = test::psnr_rgb(image(b, cam, psnr_size, p, render::MarchMode::kReference), truth);
            acc_db = test::psnr_rgb(image(b, cam, psnr_size, p, render::MarchMode::kAccelerated), truth);
            shells_db = test::psnr_rgb(image(b, cam, psnr_size, p, render::MarchMode::kShells), truth);
            half_db = test::psnr_rgb(image(b, cam, psnr_size, p, render::MarchMode::kShellsHalf), truth);
            if (alt_refine > 0.0f)
              alt_db = test::psnr_rgb(image(b, cam, psnr_size, alt, render::MarchMode::kAccelerated), truth);
          }
          std::printf(
              "%-5u %-3d %-9s %-20s %9.1f %9.1f %9.1f %6.1fx %6.1fx %9.1f %9.1f %7.2fx %8.0f %8.1f %8.1f "
              "%8.1f %9.1f %7.2fx %8.1f",
              size, networks, cam.name, ptf::mix_name(mix), floor_ms, ref_ms, acc_ms, ref_ms / acc_ms,
              acc_ms / floor_ms, generic_ms, shells_ms, shells_ms / floor_ms, gt_ms, ref_db, acc_db,
              shells_db, half_ms, half_ms / floor_ms, half_db);
          if (alt_refine > 0.0f) std::printf("  %*s %9.1f %8.1f", 15, "", alt_ms, alt_db);
          std::printf("\n");
          std::fflush(stdout);
          char line[768];
          std::snprintf(
              line, sizeof line,
              "%s    {\"size\": %u, \"networks\": %d, \"camera\": \"%s\", \"mix\": \"%s\", \"floor_ms\": "
              "%.2f, "
              "\"reference_ms\": %.2f, \"accelerated_ms\": %.2f, \"accelerated_generic_ms\": %.2f, "
              "\"ground_truth_ms\": %.1f, "
              "\"reference_psnr_db\": %.2f, \"accelerated_psnr_db\": %.2f, \"refine_step_m\": %.3f, "
              "\"alt_refine_step_m\": %.3f, \"alt_accelerated_ms\": %.2f, \"alt_accelerated_psnr_db\": %.2f, "
              "\"shells_ms\": %.2f, \"shells_psnr_db\": %.2f, \"half_ms\": %.2f, \"half_psnr_db\": %.2f}",
              first ? "" : ",\n", size, networks, cam.name, ptf::mix_name(mix), floor_ms, ref_ms, acc_ms,
              generic_ms, gt_ms, finite_db(ref_db), finite_db(acc_db), double(p.refine_step_m),
              double(alt_refine > 0.0f ? alt.refine_step_m : 0.0f), alt_ms, finite_db(alt_db), shells_ms,
              finite_db(shells_db), half_ms, finite_db(half_db));
          json += line;
          first = false;
        }
    }
  json +=
      "\n  ],\n  \"notes\": \"ms: process CPU time of submit+completion of the volume pass alone; PSNR (RGB, "
      "dB) at psnr_size against "
      "the uniform march at 1/8 step, -1 where not measured, 999 for identical images\"\n}\n";
  auto written = write_file_atomic(json_path, json);
  if (!written.ok()) return std::fprintf(stderr, "%s\n", written.error().message().c_str()), 1;
  std::printf("wrote %s\n", json_path.c_str());
  return 0;
}
