// @brief Benchmark: what a PTF file save costs the render loop — a synchronous library (glslang
// inside the frame) against a background one (glslang on the library's worker thread), side by
// side in one process.
//
// Usage: bench_ptf_reload [--reloads 5] [--size 64] [--json bench_ptf_reload.json]
// Each reload saves the strongest example with a new comment (a new content hash: a cold glslang
// compile, memory cache only), then renders frames — LivePtf::before_frame, one volume pass of
// --size², submit, wait — until the new module is drawn. Per mode it reports the median and the
// worst wall ms of before_frame (the render thread's share: stat, compile when synchronous,
// pipeline creation at the swap), the worst whole frame while waiting for the swap and the swap
// frame itself (its first draw of the new pipeline: lavapipe finishes compiling there), and the
// frames from the save to the swap. Modes alternate per
// reload so both see the same machine load.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "common/atomic_file.hpp"
#include "frame_stats.hpp"
#include "ptf/analytic_layers.hpp"
#include "ptf/ptf_library.hpp"
#include "render/frame_ring.hpp"
#include "render/live_ptf.hpp"
#include "render/render_target.hpp"
#include "render/vk_context.hpp"
#include "render/volume_renderer.hpp"

using namespace wifixr;
using bench::median;
using bench::wall_ms_since;
namespace fs = std::filesystem;

namespace {

struct Stats {
  std::vector<double> before_frame_ms;  ///< every frame of every reload
  double worst_before_frame_ms = 0.0;
  double worst_waiting_frame_ms = 0.0;  ///< whole frames between the save and the swap
  double worst_swap_frame_ms = 0.0;     ///< the frame that swaps (its first draw of the new pipeline)
  std::vector<int> frames_to_swap;
};

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  int reloads = 5;
  std::uint32_t size = 64;
  std::string json_path = "bench_ptf_reload.json";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--reloads") && i + 1 < argc)
      reloads = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--size") && i + 1 < argc)
      size = std::uint32_t(std::max(16, std::atoi(argv[++i])));
    else if (!std::strcmp(argv[i], "--json") && i + 1 < argc)
      json_path = argv[++i];
    else {
      std::fprintf(stderr, "usage: bench_ptf_reload [--reloads N] [--size N] [--json OUT]\n");
      return 2;
    }
  }
  const fs::path dir = fs::temp_directory_path() / ("bench_ptf_reload_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string base;
  {
    std::FILE* f =
        std::fopen((fs::path(WIFIXR_SOURCE_DIR) / "ptf/examples/strongest.ptf.glsl").c_str(), "rb");
    if (!f) return std::fprintf(stderr, "cannot read the strongest example\n"), 1;
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) base.append(buf, n);
    std::fclose(f);
  }

  auto ctx = render::VulkanContext::create_standalone({});
  if (!ctx.ok()) return std::fprintf(stderr, "%s\n", ctx.error().message().c_str()), 1;
  const auto layers = ptf::default_campus_networks();
  render::FrameRing ring(**ctx);
  render::OffscreenTarget target(**ctx, {size, size});
  const auto view = render::look_at_view({-420, -520, 300}, {0, 0, 0}, render::symmetric_fov(55.0f, 1.0f));

  struct Mode {
    const char* name;
    bool background;
    fs::path file;
    std::unique_ptr<ptf::PtfCompiler> compiler;
    std::unique_ptr<ptf::PtfLibrary> library;
    std::unique_ptr<render::LivePtf> live;
    std::unique_ptr<render::VolumeRenderer> volume;
    Stats stats;
  };
  std::vector<Mode> modes;
  for (bool background : {false, true}) {
    Mode m;
    m.name = background ? "background" : "synchronous";
    m.background = background;
    m.file = dir / (std::string(m.name) + ".ptf.glsl");
    if (auto s = write_file_atomic(m.file, base); !s.ok())
      return std::fprintf(stderr, "%s\n", s.error().message().c_str()), 1;
    m.compiler = std::make_unique<ptf::PtfCompiler>(render::volume_ptf_host(), fs::path{});
    ptf::PtfLibraryOptions o;
    o.background = background;
    m.library = std::make_unique<ptf::PtfLibrary>(*m.compiler, fs::path{}, o);
    m.library->add_file(m.file);
    m.live = std::make_unique<render::LivePtf>(*m.library, 1, /*background_pipelines=*/background);
    auto v = render::VolumeRenderer::create(**ctx, layers);
    if (!v.ok()) return std::fprintf(stderr, "%s\n", v.error().message().c_str()), 1;
    m.volume = std::move(v).value();
    modes.push_back(std::move(m));
  }
  ptf::PtfParams params = ptf::default_params(layers);
  // One frame: before_frame (timed alone), a volume pass, submit, wait. Returns whether it swapped.
  const auto frame = [&](Mode& m, bool record) {
    const auto t0 = std::chrono::steady_clock::now();
    ring.begin();
    const auto t1 = std::chrono::steady_clock::now();
    const bool swapped = m.live->before_frame(ring, *m.volume, params);
    const double bf = wall_ms_since(t1);
    m.volume->record(ring, view, target.ref(), params, render::MarchMode::kAccelerated);
    ring.submit();
    ring.wait_all();
    const double total = wall_ms_since(t0);
    if (record) {
      m.stats.before_frame_ms.push_back(bf);
      m.stats.worst_before_frame_ms = std::max(m.stats.worst_before_frame_ms, bf);
      double& worst = swapped ? m.stats.worst_swap_frame_ms : m.stats.worst_waiting_frame_ms;
      worst = std::max(worst, total);
    }
    return swapped;
  };
  // Warm-up: first compile (glslang's start-up), first pipeline and its first draw, in both modes.
  for (auto& m : modes) {
    m.library->poll();
    m.library->wait_for_compiles();
    frame(m, false);
    m.live->wait_for_pipeline();
    for (int i = 0; i < 3; ++i) frame(m, false);
  }

  // Steady frames (no save) for scale: whole-frame wall ms, median of 5 per mode.
  std::vector<double> steady_ms(modes.size());
  for (std::size_t i = 0; i < modes.size(); ++i) {
    std::vector<double> t;
    for (int k = 0; k < 5; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      frame(modes[i], false);
      t.push_back(wall_ms_since(t0));
    }
    steady_ms[i] = median(t);
  }

  for (int r = 0; r < reloads; ++r) {
    for (auto& m : modes) {
      // A longer comment each time: new hash (cold compile) and a new size (seen within one mtime tick).
      const std::string text = base + "\n// reload " + std::string(std::size_t(r + 1), 'x') + "\n";
      if (auto s = write_file_atomic(m.file, text); !s.ok())
        return std::fprintf(stderr, "%s\n", s.error().message().c_str()), 1;
      int n = 0;
      bool swapped = false;
      while (!swapped && n < 10000) {
        ++n;
        swapped = frame(m, true);
      }
      if (!swapped) return std::fprintf(stderr, "%s: no swap after %d frames\n", m.name, n), 1;
      m.stats.frames_to_swap.push_back(n);
      for (int i = 0; i < 2; ++i) frame(m, false);  // frames after the swap
    }
  }

  std::printf(
      "PTF file save -> swap, %d reloads, volume pass %ux%u; bf = before_frame (render thread)\n"
      "%-12s %13s %12s %13s %19s %17s %15s\n",
      reloads, size, size, "mode", "median bf ms", "worst bf ms", "steady frame", "worst frame (wait)",
      "worst swap frame", "frames to swap");
  std::string json = "{\n  \"reloads\": " + std::to_string(reloads) +
                     ",\n  \"size\": " + std::to_string(size) + ",\n  \"modes\": [\n";
  for (std::size_t i = 0; i < modes.size(); ++i) {
    const Stats& s = modes[i].stats;
    std::vector<double> to_swap(s.frames_to_swap.begin(), s.frames_to_swap.end());
    const double med_to_swap = median(to_swap);
    const int max_to_swap = *std::max_element(s.frames_to_swap.begin(), s.frames_to_swap.end());
    std::printf("%-12s %13.2f %12.1f %13.1f %19.1f %17.1f %9.0f (max %d)\n", modes[i].name,
                median(s.before_frame_ms), s.worst_before_frame_ms, steady_ms[i], s.worst_waiting_frame_ms,
                s.worst_swap_frame_ms, med_to_swap, max_to_swap);
    char row[500];
    std::snprintf(
        row, sizeof row,
        "    {\"mode\": \"%s\", \"steady_frame_ms\": %.2f, \"median_before_frame_ms\": %.3f, "
        "\"worst_before_frame_ms\": %.2f, "
        "\"worst_waiting_frame_ms\": %.2f, \"worst_swap_frame_ms\": %.2f, \"median_frames_to_swap\": %.0f, "
        "\"max_frames_to_swap\": %d}%s\n",
        modes[i].name, steady_ms[i], median(s.before_frame_ms), s.worst_before_frame_ms,
        s.worst_waiting_frame_ms, s.worst_swap_frame_ms, med_to_swap, max_to_swap,
        i + 1 < modes.size() ? "," : "");
    json += row;
  }
  json += "  ]\n}\n";
  const double ratio =
      modes[1].stats.worst_before_frame_ms / std::max(1e-6, modes[0].stats.worst_before_frame_ms);
  std::printf("worst before_frame, background / synchronous: %.3f\n", ratio);
  modes.clear();
  fs::remove_all(dir);
  if (auto s = write_file_atomic(json_path, json); !s.ok())
    return std::fprintf(stderr, "%s\n", s.error().message().c_str()), 1;
  std::printf("wrote %s\n", json_path.c_str());
  return 0;
}
