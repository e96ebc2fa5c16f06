// @brief Benchmark: the simulator runtime's per-frame overhead (wait/begin/acquire/release/end),
// with capture off, every 10th frame and every frame at 2 x (2064 x 2208) (fast pacing), and paced
// at 90 Hz with a capture every 30th frame (excluding the pacing sleep). Prints and writes JSON.
//
// Usage: bench_sim_frame_overhead [output.json] [frames]
// The client renders nothing (the figures are the runtime's cost, not lavapipe's), runs with
// pacing "fast" (no sleeping), without the Vulkan validation layer.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "xr_test_client.hpp"

namespace {

using wifixr::test::XrClient;

struct Stats {
  std::string name;
  int frames = 0;
  double mean_ms = 0, median_ms = 0, p95_ms = 0, max_ms = 0;
};

Stats summarise(const std::string& name, std::vector<double> ms) {
  Stats s;
  s.name = name;
  s.frames = int(ms.size());
  if (ms.empty()) return s;
  std::sort(ms.begin(), ms.end());
  s.mean_ms = std::accumulate(ms.begin(), ms.end(), 0.0) / double(ms.size());
  s.median_ms = ms[ms.size() / 2];
  s.p95_ms = ms[std::min(ms.size() - 1, size_t(double(ms.size()) * 0.95))];
  s.max_ms = ms.back();
  return s;
}

// One frame's runtime calls; returns wall milliseconds spent inside them, and in `wait_ms` the
// part spent in xrWaitFrame (which sleeps when paced by the clock).
double frame(XrClient& c, double& wait_ms) {
  using clock = std::chrono::steady_clock;
  auto t0 = clock::now();
  XrFrameState fs{XR_TYPE_FRAME_STATE};
  if (xrWaitFrame(c.session, nullptr, &fs) != XR_SUCCESS) return -1;
  wait_ms = std::chrono::duration<double, std::milli>(clock::now() - t0).count();
  if (xrBeginFrame(c.session, nullptr) != XR_SUCCESS) return -1;
  XrViewLocateInfo li{XR_TYPE_VIEW_LOCATE_INFO};
  li.viewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  li.displayTime = fs.predictedDisplayTime;
  li.space = c.local_space;
  XrViewState vs{XR_TYPE_VIEW_STATE};
  XrView views[2] = {{XR_TYPE_VIEW}, {XR_TYPE_VIEW}};
  uint32_t n = 0;
  xrLocateViews(c.session, &li, &vs, 2, &n, views);
  XrCompositionLayerProjectionView pv[2] = {{XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW},
                                            {XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW}};
  for (int e = 0; e < 2; ++e) {
    uint32_t idx = 0;
    XrSwapchainImageWaitInfo wi{XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO};
    wi.timeout = XR_INFINITE_DURATION;
    xrAcquireSwapchainImage(c.eyes[e].handle, nullptr, &idx);
    xrWaitSwapchainImage(c.eyes[e].handle, &wi);
    xrReleaseSwapchainImage(c.eyes[e].handle, nullptr);
    pv[e].pose = views[e].pose;
    pv[e].fov = views[e].fov;
    pv[e].subImage.swapchain = c.eyes[e].handle;
    pv[e].subImage.imageRect = {{0, 0}, {int32_t(c.eyes[e].width), int32_t(c.eyes[e].height)}};
  }
  XrCompositionLayerProjection layer{XR_TYPE_COMPOSITION_LAYER_PROJECTION};
  layer.space = c.local_space;
  layer.viewCount = 2;
  layer.views = pv;
  const XrCompositionLayerBaseHeader* layers[] = {reinterpret_cast<XrCompositionLayerBaseHeader*>(&layer)};
  XrFrameEndInfo ei{XR_TYPE_FRAME_END_INFO};
  ei.displayTime = fs.predictedDisplayTime;
  ei.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
  ei.layerCount = fs.shouldRender ? 1 : 0;
  ei.layers = layers;
  if (xrEndFrame(c.session, &ei) != XR_SUCCESS) return -1;
  return std::chrono::duration<double, std::milli>(clock::now() - t0).count();
}

// `paced`: clock pacing at 90 Hz, and the figures exclude xrWaitFrame (its sleep is the pacing).
bool run(const std::string& name, const std::string& capture_every, int frames, bool paced,
         std::vector<Stats>& out) {
  wifixr::test::set_env("WIFIXR_SIM_PACING", paced ? "clock" : "fast");
  wifixr::test::set_env("WIFIXR_SIM_REFRESH_HZ", "90");
  wifixr::test::set_env("WIFIXR_SIM_EYE_WIDTH_PX", "2064");
  wifixr::test::set_env("WIFIXR_SIM_EYE_HEIGHT_PX", "2208");
  std::string dir = std::string(WIFIXR_BENCH_OUTPUT_DIR) + "/sim_capture_" + name;
  std::filesystem::remove_all(dir);
  if (capture_every.empty()) {
    ::unsetenv("WIFIXR_SIM_CAPTURE_DIR");
    ::unsetenv("WIFIXR_SIM_CAPTURE_EVERY");
  } else {
    wifixr::test::set_env("WIFIXR_SIM_CAPTURE_DIR", dir);
    wifixr::test::set_env("WIFIXR_SIM_CAPTURE_EVERY", capture_every);
  }
  XrClient c;
  XrClient::Options o;
  o.vulkan_validation = false;
  if (c.create_instance(o) != XR_SUCCESS || c.create_vulkan() != XR_SUCCESS ||
      c.create_session() != XR_SUCCESS || c.run_until_focused() != XR_SUCCESS) {
    std::fprintf(stderr, "setup failed at %s\n", c.failure.c_str());
    return false;
  }
  double wait_ms = 0;
  for (int i = 0; i < 10; ++i) frame(c, wait_ms);  // warm-up (first acquires transition the images)
  std::vector<double> ms;
  for (int i = 0; i < frames; ++i) {
    double t = frame(c, wait_ms);
    if (t < 0) {
      std::fprintf(stderr, "frame failed\n");
      return false;
    }
    ms.push_back(paced ? t - wait_ms : t);
  }
  out.push_back(summarise(name, ms));
  const Stats& s = out.back();
  std::printf("%-36s frames %4d  mean %8.3f ms  median %8.3f ms  p95 %8.3f ms  max %8.3f ms\n",
              s.name.c_str(), s.frames, s.mean_ms, s.median_ms, s.p95_ms, s.max_ms);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string json_path =
      argc > 1 ? argv[1] : std::string(WIFIXR_BENCH_OUTPUT_DIR) + "/sim_frame_overhead.json";
  int frames = argc > 2 ? std::max(10, std::atoi(argv[2])) : 300;
  std::filesystem::create_directories(WIFIXR_BENCH_OUTPUT_DIR);
  std::printf("simulator per-frame overhead, 2 x (2064 x 2208) R8G8B8A8_SRGB, pacing fast\n");
  std::vector<Stats> stats;
  // Fast pacing: the runtime's whole cost per frame. With capture every frame (or every 10th, at
  // thousands of frames per second) the PNG writer is the bottleneck and xrEndFrame waits for a
  // free slot. Paced at 90 Hz with a capture every 30th frame the writer keeps up, and the
  // figures (excluding xrWaitFrame's sleep) show what a capture costs the app's frame: the copy.
  bool ok = run("capture_off", "", frames, false, stats) &&
            run("capture_every_10", "10", std::max(20, frames / 3), false, stats) &&
            run("capture_every_frame", "1", std::max(10, frames / 10), false, stats) &&
            run("paced90_capture_every_30_excl_wait", "30", std::max(60, frames / 2), true, stats);
  std::ostringstream js;
  js << "{\n  \"benchmark\": \"sim_frame_overhead\",\n  \"eye_width_px\": 2064,\n  \"eye_height_px\": 2208,\n"
     << "  \"target_capture_off_mean_ms\": 1.0,\n  \"runs\": [\n";
  for (size_t i = 0; i < stats.size(); ++i) {
    const Stats& s = stats[i];
    js << "    {\"name\": \"" << s.name << "\", \"frames\": " << s.frames << ", \"mean_ms\": " << s.mean_ms
       << ", \"median_ms\": " << s.median_ms << ", \"p95_ms\": " << s.p95_ms << ", \"max_ms\": " << s.max_ms
       << "}" << (i + 1 < stats.size() ? "," : "") << "\n";
  }
  js << "  ]\n}\n";
  // Atomic: a reader never sees half a file.
  std::string tmp = json_path + ".tmp";
  std::ofstream(tmp) << js.str();
  std::filesystem::rename(tmp, json_path);
  std::printf("wrote %s\n", json_path.c_str());
  return ok ? 0 : 1;
}
