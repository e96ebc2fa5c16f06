// @brief `wifixr demo`: the README's main job — the bundled default campus, rendered headless.
#include <iostream>

#include "assets/scene/scene.hpp"
#include "command.hpp"
#include "headless_render.hpp"

namespace wifixr::app {
namespace {

struct DemoArgs {
  std::string scene;
  std::string out = "out";
};

int run_demo(const DemoArgs& a) {
  auto manifest = scene_or_default(a.scene.empty() ? std::nullopt : std::optional<std::filesystem::path>(a.scene));
  if (!manifest.ok()) return report_failure(manifest.error().message());
  std::cout << "scene: " << manifest->string() << "\n";
  auto scene = assets::load_scene(*manifest);
  if (!scene.ok()) return report_failure(scene.error().message());
  std::cout << "campus '" << scene->manifest.name << "': " << scene->buildings.triangle_count()
            << " building triangles, " << scene->trees.size() << " trees, map " << scene->map.image.width << "x"
            << scene->map.image.height << "\n";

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
  HeadlessShot walk = overview;  // a planner standing on the campus, eye height 1.7 m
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

  auto status = render_shots(*scene, shots, false);
  if (!status.ok()) return report_failure(status.error().message());
  for (const auto& s : shots) std::cout << "wrote " << s.out_png.string() << "\n";
  return kExitOk;
}

const CommandRegistrar kDemo{CommandSpec{
    "demo", "The main job: render the bundled default campus (or --scene) from three viewpoints into --out",
    [](CLI::App& sub) -> std::function<int()> {
      auto args = std::make_shared<DemoArgs>();
      sub.add_option("--scene", args->scene, "Scene manifest; default: the bundled default campus");
      sub.add_option("--out", args->out, "Output folder for the images")->capture_default_str();
      return [args] { return run_demo(*args); };
    }}};

}  // namespace
}  // namespace wifixr::app
