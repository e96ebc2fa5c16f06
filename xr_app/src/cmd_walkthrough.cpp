// @brief `wifixr [--simulator ...]`: the stereo walkthrough through OpenXR (the default action).
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "assets/analysis/pins.hpp"
#include "assets/scene/scene.hpp"
#include "command.hpp"
#include "common/atomic_file.hpp"
#include "frame_budget.hpp"
#include "headless_render.hpp"
#include "ptf/ptf_params.hpp"
#include "ptf/ptf_settings.hpp"
#include "walkthrough.hpp"
#include "xr/xr_check.hpp"
#include "xr/xr_program.hpp"

namespace wifixr::app {
namespace {

// The simulator's manifest: $WIFIXR_SIMULATOR_MANIFEST, else next to this executable's build
// folder (build/xr_app/wifixr → build/simulator/wifixr_simulator.json).
std::filesystem::path simulator_manifest() {
  if (const char* env = std::getenv("WIFIXR_SIMULATOR_MANIFEST"); env && *env) return env;
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return exe.parent_path().parent_path() / "simulator" / "wifixr_simulator.json";
}

}  // namespace

int run_walkthrough(const WalkArgs& a) {
  if (a.headless && a.window) {
    std::cerr << "wifixr: --headless and --window exclude each other\n";
    return kExitUsage;
  }
  if (!a.simulator && (a.headless || a.window || !a.path.empty() || !a.capture.empty())) {
    std::cerr << "wifixr: --headless, --window, --path and --capture need --simulator\n";
    return kExitUsage;
  }
  auto render_scale = parse_render_scale(a.render_scale);
  if (!render_scale.ok()) {
    std::cerr << "wifixr: " << render_scale.error().message() << "\n";
    return kExitUsage;
  }
  if (!a.ptf.empty()) {
    ptf::PtfParams probe{};
    if (auto mix = ptf::apply_ptf_list(probe, a.ptf); !mix.ok()) {
      std::cerr << "wifixr: " << mix.error().message() << "\n";
      return kExitUsage;
    }
  }
  if (a.simulator) {
    const auto manifest = simulator_manifest();
    if (!std::filesystem::exists(manifest))
      return report_failure(manifest.string() +
                            ": simulator runtime manifest not found (build the simulator target)");
    // The loader reads XR_RUNTIME_JSON when the instance is created; the simulator reads its
    // WIFIXR_SIM_* settings then too. An explicit environment setting of the user's wins.
    ::setenv("XR_RUNTIME_JSON", manifest.c_str(), 1);
    const bool windowed = a.window || (!a.headless && std::getenv("DISPLAY") != nullptr);
    ::setenv("WIFIXR_SIM_MODE", windowed ? "window" : "headless", 0);
    if (!a.path.empty()) ::setenv("WIFIXR_SIM_PATH_FILE", std::filesystem::absolute(a.path).c_str(), 1);
    if (a.frames) ::setenv("WIFIXR_SIM_EXIT_AFTER_FRAMES", std::to_string(a.frames).c_str(), 1);
    if (!a.capture.empty()) {
      // The simulator writes the captures; a --capture it cannot write into (a file, say) once
      // failed every write and the run still exited 0. Checked and created here, before the run.
      std::vector<std::filesystem::path> created;
      if (Status s = check_output_dir(a.capture, "capture folder (--capture)"); !s.ok())
        return report_failure(s.error().message());
      if (Status s = create_output_dirs(a.capture, created); !s.ok())
        return report_failure(s.error().message());
      if (::access(a.capture.c_str(), W_OK) != 0)
        return report_failure(a.capture + ": capture folder (--capture) is not writable");
      ::setenv("WIFIXR_SIM_CAPTURE_DIR", std::filesystem::absolute(a.capture).c_str(), 1);
      ::setenv("WIFIXR_SIM_CAPTURE_EVERY", "1", 0);
    }
  }
  auto manifest =
      scene_or_default(a.scene.empty() ? std::nullopt : std::optional<std::filesystem::path>(a.scene));
  if (!manifest.ok()) return report_failure(manifest.error().message());
  auto scene = assets::load_scene(*manifest);
  if (!scene.ok()) return report_failure(scene.error().message());
  // The scene's pins (docs/PLANNER.md, "Pins"): a broken pins.geojson never stops the walkthrough;
  // it is named here, and a PinStore that failed to load refuses to overwrite it.
  if (const auto pins = assets::PinStore::open(assets::pins_path(scene->manifest), scene->frame);
      pins.load_error())
    std::cerr << "wifixr: warning: " << pins.load_error()->message()
              << " (the pins file is left as it is; no pin is saved until it is fixed)\n";

  XrRunOptions options;
  if (a.stereo == "multiview")
    options.stereo = StereoPath::kMultiview;
  else if (a.stereo == "per-view")
    options.stereo = StereoPath::kPerView;
  else if (a.stereo != "auto") {
    std::cerr << "wifixr: --stereo must be auto, multiview or per-view, got '" << a.stereo << "'\n";
    return kExitUsage;
  }
  if (a.spectator == "mirror")
    options.spectator = SpectatorMode::kMirror;
  else if (a.spectator == "auto")
    options.spectator = SpectatorMode::kAuto;
  else if (a.spectator != "off") {
    std::cerr << "wifixr: --spectator must be auto, mirror or off, got '" << a.spectator << "'\n";
    return kExitUsage;
  }
  options.validation = a.validation;
  options.ptf_in_frame = a.ptf_in_frame;
  options.planner_in_frame = a.planner_in_frame;
  options.trace_path = a.trace;
  options.render_scale = *render_scale;
  options.ptf_mix = a.ptf;
  options.volume = !a.no_volume;
  if (a.volume_resolution == "half")
    options.volume_resolution = XrRunOptions::VolumeResolution::kHalf;
  else if (a.volume_resolution == "full")
    options.volume_resolution = XrRunOptions::VolumeResolution::kFull;
  else if (a.volume_resolution != "auto") {
    std::cerr << "wifixr: --volume-resolution must be auto, half or full, got '" << a.volume_resolution
              << "'\n";
    return kExitUsage;
  }
  // The simulator also ends each session after --frames; the app's own count spans sessions
  // recreated after a loss, so --frames holds then too.
  options.max_frames = a.frames;
  auto report = run_xr_walkthrough(*scene, options);
  if (!report.ok()) return report_failure(report.error().message());
  std::cout << "session ended after " << report->frames_rendered << " rendered frames ("
            << report->frames_total << " in all) on " << report->runtime_name << " (" << report->stereo_path
            << " stereo)\nsession states:";
  for (XrSessionState s : report->states) std::cout << " " << xr_session_state_name(s);
  std::cout << "\n";
  if (report->spectator_frames)
    std::cout << "spectator window: " << report->spectator_frames << " frames mirrored\n";
  if (report->validation_errors > 0)
    return report_failure(std::to_string(report->validation_errors) +
                          " Vulkan validation errors (see above)");
  return kExitOk;
}

namespace {

CommandSpec kWalkthrough{
    "", "", [](CLI::App& app) -> std::function<int()> {
      auto args = std::make_shared<WalkArgs>();
      app.add_option("--scene", args->scene, "Scene manifest; default: the bundled default campus");
      app.add_flag("--simulator", args->simulator,
                   "Use the bundled OpenXR simulator instead of the system's active runtime");
      app.add_flag("--headless", args->headless, "Simulator without a window (CI captures)");
      app.add_flag("--window", args->window, "Simulator in a desktop window (keyboard and mouse)");
      app.add_option("--path", args->path, "Simulator: scripted path file replayed frame by frame");
      app.add_option("--frames", args->frames,
                     "End the session after N frames (N >= 1); without it the session runs until the user or "
                     "the runtime ends it")
          ->check(CLI::PositiveNumber);
      app.add_option("--capture", args->capture,
                     "Simulator: write each eye's image and a JSON record per frame here");
      app.add_flag("--validation", args->validation, "Vulkan validation on; any error fails the run");
      app.add_flag("--ptf-in-frame", args->ptf_in_frame,
                   "User PTFs: compile and build pipelines inside the frame instead of in the background "
                   "(frames wait; scripted runs then change PTF at a known frame)");
      app.add_flag("--planner-in-frame", args->planner_in_frame,
                   "Planner tab: fit access points and compute what-ifs inside the frame instead of in the "
                   "background (frames wait; scripted runs then see a what-if at a known frame)");
      app.add_option("--trace", args->trace,
                     "Write one JSON line per frame (user position on the campus) here");
      app.add_option(
          "--stereo", args->stereo,
          "auto (multiview when both eyes share a size), multiview (one pass, VK_KHR_multiview) or "
          "per-view (one pass per eye)");
      app.add_option(
             "--render-scale", args->render_scale,
             "Render this share (per axis, in (0, 1]) of the runtime's recommended per-eye size, or 'auto': "
             "dynamic resolution holding the frame time under the runtime's display period (starts at 0.5, "
             "between 0.3 and 1). Swapchains keep the recommended size; the rendered part is submitted as "
             "each "
             "view's image rect. Default 1 (the simulator's window mode recommends the window's eye size)")
          ->default_str("1");
      app.add_option(
          "--ptf", args->ptf,
          "Built-in PTF switches instead of the scene's: comma-separated base, specular, silhouette, "
          "intersection, all");
      app.add_option(
             "--spectator", args->spectator,
             "A desktop window mirroring the left eye: auto (when DISPLAY is set and the runtime is a "
             "headset's, not the simulator, which has its own window), mirror (whenever a window can "
             "be opened) or off")
          ->default_str("auto");
      app.add_flag("--no-volume", args->no_volume,
                   "Draw the scene passes only, without the WiFi volume (benchmarks)");
      app.add_option("--volume-resolution", args->volume_resolution,
                     "half: the volume's rays are cast for every second pixel per axis and spread over the "
                     "others along the scene depth, marching a pixel itself where that cannot hold (edges); "
                     "full: one ray per pixel; auto: half while an eye is inside the volume's box (walking), "
                     "full above it")
          ->default_str("auto");
      app.footer(
          "Without a subcommand wifixr runs the stereo walkthrough on the active OpenXR runtime (a "
          "headset's), or\n"
          "with --simulator on the bundled simulator. Subcommands render images and prepare data.");
      return [args] { return run_walkthrough(*args); };
    }};
const DefaultCommandRegistrar kDefault{kWalkthrough};

}  // namespace
}  // namespace wifixr::app
