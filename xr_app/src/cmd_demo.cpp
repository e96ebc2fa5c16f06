// @brief `wifixr demo`: the README's main job — the bundled default campus, rendered headless.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "assets/scene/scene.hpp"
#include "command.hpp"
#include "common/atomic_file.hpp"
#include "headless_render.hpp"
#include "scene_volume.hpp"
#include "walkthrough.hpp"

namespace wifixr::app {
namespace {

struct DemoArgs {
  std::string scene;
  std::string out = "out";
  bool no_walk = false;
  bool no_volume = false;
};

// A scripted walk for the headless demo, one sample per frame (the simulator's default timing):
// up the avenue into the volume, a look around, then up to ~40 m to see the surfaces from above.
constexpr int kDemoFrames = 121;  // captured every 30: the last capture is from ~40 m up
std::string demo_walk() {
  std::string text = "# wifixr demo walk: t_s head.pos (STAGE, y up) head.yaw_deg, one line per frame\n";
  for (int f = 0; f < kDemoFrames; ++f) {
    const double u = double(f) / (kDemoFrames - 1);                    // 0 → 1 over the walk
    const double z = -std::min(u / 0.5, 1.0) * 12.0;                   // 12 m north in the first half
    const double yaw = std::clamp((u - 0.5) / 0.25, 0.0, 1.0) * 60.0;  // then turn 60° left
    const double y = 1.65 + std::max(0.0, u - 0.75) / 0.25 * 38.0;     // then rise to ~40 m
    char line[128];
    std::snprintf(line, sizeof line, "%.4f head.pos=0,%.3f,%.3f head.yaw_deg=%.2f\n", f / 90.0, y, z, yaw);
    text += line;
  }
  return text;
}

int run_demo(const DemoArgs& a) {
  // Checked before anything is loaded or rendered: a file named as --out once failed only after
  // rendering, with no reason.
  if (a.out.empty()) return report_usage("demo", "--out: no output folder given (empty path)");
  if (Status s = check_output_dir(a.out, "demo output folder (--out)"); !s.ok())
    return report_failure(s.error().message());
  auto manifest =
      scene_or_default(a.scene.empty() ? std::nullopt : std::optional<std::filesystem::path>(a.scene));
  if (!manifest.ok()) return report_failure(manifest.error().message());
  std::cout << "scene: " << manifest->string() << "\n";
  auto scene = assets::load_scene(*manifest);
  if (!scene.ok()) return report_failure(scene.error().message());
  std::cout << "campus '" << scene->manifest.name << "': " << scene->buildings.triangle_count()
            << " building triangles, " << scene->trees.size() << " trees, map " << scene->map.image.width
            << "x" << scene->map.image.height << "\n";

  const std::filesystem::path out = a.out;
  const auto& v = scene->manifest.view;
  std::vector<HeadlessShot> shots;
  HeadlessShot overview;
  overview.eye_enu_m = glm::vec3(v.eye_enu_m);
  overview.look_at_enu_m = glm::vec3(v.look_at_enu_m);
  overview.fov_y_deg = float(v.fov_y_deg);
  overview.width = 1600;
  overview.height = 1000;
  overview.out_png = out / "campus_overview.png";
  shots.push_back(overview);
  HeadlessShot walk = overview;            // a planner standing on the campus, eye height 1.7 m
  walk.eye_enu_m = {8.0f, -300.0f, 1.7f};  // on the campus's north-south avenue
  walk.look_at_enu_m = {8.0f, 100.0f, 8.0f};
  walk.fov_y_deg = 70.0f;
  walk.out_png = out / "campus_walk.png";
  shots.push_back(walk);
  HeadlessShot top = overview;
  top.eye_enu_m = {0.0f, 0.0f, 1400.0f};
  top.look_at_enu_m = {0.0f, 0.0f, 0.0f};
  top.fov_y_deg = 42.0f;
  top.width = top.height = 1200;
  top.out_png = out / "campus_top.png";
  shots.push_back(top);

  // The three images show the WiFi volume the walkthrough shows (the scene's baked layers and PTF
  // settings), unless --no-volume.
  Result<SceneVolume> volume = SceneVolume{};
  if (!a.no_volume) {
    volume = default_scene_volume(*scene);
    if (!volume.ok()) return report_failure(volume.error().message());
    std::cout << "WiFi volume: " << volume->layers.networks.size() << " networks, " << volume->source << "\n";
    for (auto& s : shots) {
      s.layers = &volume->layers;
      s.ptf = volume->params;
    }
  }
  auto status = render_shots(*scene, shots, false);
  if (!status.ok()) return report_failure(status.error().message());
  for (const auto& s : shots) std::cout << "wrote " << s.out_png.string() << std::endl;
  if (a.no_walk) return kExitOk;

  // The walkthrough on the bundled simulator: a window when there is a display, else a
  // headless scripted walk whose stereo captures land in OUT/walk.
  WalkArgs xr;
  xr.scene = manifest->string();
  xr.simulator = true;
  if (std::getenv("DISPLAY")) {
    std::cout << "opening the simulator window (WASD/QE move, mouse looks, Escape quits)\n";
    xr.window = true;
    xr.render_scale = "auto";  // interactive: dynamic resolution (on lavapipe it goes to its floor)
    return run_walkthrough(xr);
  }
  xr.headless = true;
  xr.frames = kDemoFrames;
  xr.capture = (out / "walk").string();
  xr.path = (out / "walk" / "path.txt").string();
  auto written = write_file_atomic(xr.path, demo_walk());
  if (!written.ok()) return report_failure(written.error().message());
  ::setenv("WIFIXR_SIM_PACING", "fast", 0);
  // Small eyes keep the software-rendered demo to about a minute on two cores.
  ::setenv("WIFIXR_SIM_EYE_WIDTH_PX", "480", 0);
  ::setenv("WIFIXR_SIM_EYE_HEIGHT_PX", "512", 0);
  ::setenv("WIFIXR_SIM_CAPTURE_EVERY", "30", 0);
  std::cout << "no display: headless scripted walk on the simulator, stereo captures in " << xr.capture
            << std::endl;
  return run_walkthrough(xr);
}

const CommandRegistrar kDemo{CommandSpec{
    "demo",
    "The main job: the default campus (or --scene) as three images, then the stereo walkthrough on the "
    "simulator",
    [](CLI::App& sub) -> std::function<int()> {
      auto args = std::make_shared<DemoArgs>();
      sub.add_option("--scene", args->scene, "Scene manifest; default: the bundled default campus");
      sub.add_option("--out", args->out, "Output folder for the images")->capture_default_str();
      sub.add_flag("--no-walk", args->no_walk, "Only the three images, no simulator walkthrough");
      sub.add_flag("--no-volume", args->no_volume, "The three images without the WiFi volume");
      return [args] { return run_demo(*args); };
    }}};

}  // namespace
}  // namespace wifixr::app
