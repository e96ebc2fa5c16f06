// @brief Benchmark: ms per stereo frame of the walkthrough's rendering (scene passes + volume, the
// default campus's networks, all PTFs on), multiview vs per view, interior and exterior, at
// 2×(1024×1024) and the simulator's default eye size; and the walkthrough's time to first frame.
//
// Usage: bench_stereo [--frames N] [--quick] [--json OUT.json] [--exe PATH_TO_WIFIXR]
// Frame time: wall time of record + submit + completion of one frame (both eyes), median over N
// frames after a warm-up frame (lavapipe compiles shaders at the first draw). Both paths run
// in one process on the same targets, so their ratio is what to read. --quick: 512² eyes only.
// Time to first frame: `wifixr --simulator --headless --frames 2` with 1024×1024 eyes, from
// process start to the first frame's rendering completed (the app's own "first frame rendered
// N ms" line), median of 3 runs.
// On lavapipe the multiview path mis-renders clipped primitives (render::multiview_reliable),
// so its images are wrong there; its cost is still what a multiview pass costs on this driver.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "assets/generate/default_campus.hpp"
#include "assets/scene/scene.hpp"
#include "bench_campus.hpp"
#include "common/atomic_file.hpp"
#include "ptf/ptf_params.hpp"
#include "render/frame_ring.hpp"
#include "render/render_target.hpp"
#include "render/scene_renderer.hpp"
#include "render/view.hpp"
#include "render/vk_context.hpp"
#include "render/volume_renderer.hpp"
#include "scene_volume.hpp"

using namespace wifixr;
using Clock = std::chrono::steady_clock;

namespace {

// The simulator's default eye FOV (docs/SIMULATOR.md), asymmetric, and a 63 mm IPD.
const render::Fov kLeftFov{-0.855211f, 0.750492f, 0.785398f, -0.907571f};
const render::Fov kRightFov{-0.750492f, 0.855211f, 0.785398f, -0.907571f};
constexpr float kIpdM = 0.063f;

std::array<render::View, 2> eye_views(glm::vec3 centre, glm::vec3 target) {
  const auto look = render::look_at_view(centre, target, kLeftFov);
  const glm::mat3 R_view_enu(look.T_view_enu);
  const glm::vec3 right = glm::transpose(R_view_enu) * glm::vec3(1, 0, 0);
  const glm::quat q = glm::quat_cast(glm::transpose(R_view_enu));
  return {render::make_view(centre - 0.5f * kIpdM * right, q, kLeftFov, 0.05f),
          render::make_view(centre + 0.5f * kIpdM * right, q, kRightFov, 0.05f)};
}

struct Targets {
  std::unique_ptr<render::OffscreenTarget> stereo, left, right;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? -1.0 : v[v.size() / 2];
}

double time_frames(render::FrameRing& ring, render::SceneRenderer& scene, render::VolumeRenderer& volume,
                   const ptf::PtfParams& params, const std::array<render::View, 2>& views, Targets& t,
                   bool multiview, int frames) {
  std::vector<double> ms;
  for (int f = -1; f < frames; ++f) {
    const auto t0 = Clock::now();
    ring.begin();
    if (multiview) {
      scene.record(ring, std::span<const render::View>(views), t.stereo->ref());
      volume.record(ring, std::span<const render::View>(views), t.stereo->ref(), params);
    } else {
      render::OffscreenTarget* eyes[2] = {t.left.get(), t.right.get()};
      for (int e = 0; e < 2; ++e) {
        scene.record(ring, views[e], eyes[e]->ref());
        volume.record(ring, views[e], eyes[e]->ref(), params);
      }
    }
    ring.submit();
    ring.wait_all();
    if (f >= 0) ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  return median(ms);
}

// Runs the walkthrough for one frame on the simulator and reads its time-to-first-frame line.
double first_frame_ms(const std::string& exe) {
  const std::string cmd = "WIFIXR_SIM_EYE_WIDTH_PX=1024 WIFIXR_SIM_EYE_HEIGHT_PX=1024 " + exe +
                          " --simulator --headless --frames 2 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return -1.0;
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  if (pclose(p) != 0) {
    std::fprintf(stderr, "%s failed:\n%s\n", cmd.c_str(), out.c_str());
    return -1.0;
  }
  const auto at = out.find("first frame rendered ");
  return at == std::string::npos ? -1.0 : std::atof(out.c_str() + at + 21);
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 3;
  bool quick = false;
  std::string json_path = "bench_stereo.json";
  std::string exe = WIFIXR_EXE;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--frames") && i + 1 < argc)
      frames = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--quick"))
      quick = true;
    else if (!std::strcmp(argv[i], "--json") && i + 1 < argc)
      json_path = argv[++i];
    else if (!std::strcmp(argv[i], "--exe") && i + 1 < argc)
      exe = argv[++i];
    else {
      std::fprintf(stderr, "usage: bench_stereo [--frames N] [--quick] [--json OUT.json] [--exe WIFIXR]\n");
      return 2;
    }
  }
  auto campus = bench::open_default_campus();
  if (!campus.ok()) return std::fprintf(stderr, "%s\n", campus.error().message().c_str()), 1;
  assets::Scene* scene = &campus->scene;
  render::VulkanContext* ctx = campus->ctx.get();
  auto volume_data = app::default_scene_volume(*scene);
  if (!volume_data.ok()) return std::fprintf(stderr, "%s\n", volume_data.error().message().c_str()), 1;
  render::SceneRenderer scene_renderer(*ctx, *scene);
  auto volume = render::VolumeRenderer::create(*ctx, volume_data->layers);
  if (!volume.ok()) return std::fprintf(stderr, "%s\n", volume.error().message().c_str()), 1;
  ptf::PtfParams params = volume_data->params;
  ptf::apply_mix(params, ptf::PtfMix::kAll);
  render::FrameRing ring(*ctx, 2, 256 * 1024);

  const auto& mv = scene->manifest.view;
  const glm::vec3 look(mv.look_at_enu_m);
  struct Camera {
    const char* name;
    glm::vec3 eye, target;
  };
  // Exterior: the manifest's overview camera; interior: standing at eye height inside the volume.
  const Camera cameras[] = {
      {"exterior", glm::vec3(mv.eye_enu_m), look},
      {"interior", look + glm::vec3(0.0f, 0.0f, 1.65f), look + glm::vec3(0.0f, 60.0f, 6.0f)}};
  std::vector<VkExtent2D> sizes =
      quick ? std::vector<VkExtent2D>{{512, 512}} : std::vector<VkExtent2D>{{1024, 1024}, {2064, 2208}};

  std::printf("stereo frame (scene + volume, %zu networks, all PTFs) on %s, median of %d frames\n",
              volume_data->layers.networks.size(), ctx->properties().deviceName, frames);
  std::printf("%-14s %-9s %14s %14s %10s\n", "eyes", "camera", "per-view ms", "multiview ms", "mv/pv");
  std::ostringstream json;
  json << "{\n  \"device\": \"" << ctx->properties().deviceName
       << "\",\n  \"networks\": " << volume_data->layers.networks.size() << ",\n  \"frames\": " << frames
       << ",\n  \"results\": [\n";
  bool first = true;
  for (const VkExtent2D size : sizes) {
    Targets t;
    t.stereo = std::make_unique<render::OffscreenTarget>(*ctx, size, 2);
    t.left = std::make_unique<render::OffscreenTarget>(*ctx, size);
    t.right = std::make_unique<render::OffscreenTarget>(*ctx, size);
    for (const Camera& cam : cameras) {
      const auto views = eye_views(cam.eye, cam.target);
      const double pv = time_frames(ring, scene_renderer, **volume, params, views, t, false, frames);
      const double mvw = time_frames(ring, scene_renderer, **volume, params, views, t, true, frames);
      const std::string eyes = "2x" + std::to_string(size.width) + "x" + std::to_string(size.height);
      std::printf("%-14s %-9s %14.1f %14.1f %10.2f\n", eyes.c_str(), cam.name, pv, mvw, mvw / pv);
      std::fflush(stdout);
      json << (first ? "" : ",\n") << "    {\"eyes\": \"" << eyes << "\", \"camera\": \"" << cam.name
           << "\", \"per_view_ms\": " << pv << ", \"multiview_ms\": " << mvw
           << ", \"multiview_over_per_view\": " << mvw / pv << "}";
      first = false;
    }
  }
  std::vector<double> ttff;
  for (int i = 0; i < 3; ++i) ttff.push_back(first_frame_ms(exe));
  const double ttff_ms = median(ttff);
  std::printf("time to first frame (wifixr --simulator --headless, default campus, 2x1024x1024): %.0f ms\n",
              ttff_ms);
  json << "\n  ],\n  \"time_to_first_frame_ms\": " << ttff_ms << "\n}\n";
  auto written = write_file_atomic(json_path, json.str());
  if (!written.ok()) return std::fprintf(stderr, "%s\n", written.error().message().c_str()), 1;
  std::printf("wrote %s\n", json_path.c_str());
  return 0;
}
