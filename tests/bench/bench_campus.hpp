// @brief Shared by the benchmarks that draw the bundled default campus: the scene and a standalone
// Vulkan context (lavapipe here), made once at start-up.
#pragma once

#include <memory>
#include <utility>

#include "assets/generate/default_campus.hpp"
#include "assets/scene/scene.hpp"
#include "common/result.hpp"
#include "render/vk_context.hpp"

namespace wifixr::bench {

struct BenchCampus {
  assets::Scene scene;
  std::unique_ptr<render::VulkanContext> ctx;
};

/// The default campus (generated into the cache on first use) and a standalone context; the
/// first failure otherwise (the caller prints its message and exits 1).
inline Result<BenchCampus> open_default_campus() {
  auto manifest = assets::ensure_default_campus();
  if (!manifest.ok()) return manifest.error();
  auto scene = assets::load_scene(*manifest);
  if (!scene.ok()) return scene.error();
  auto ctx = render::VulkanContext::create_standalone({});
  if (!ctx.ok()) return ctx.error();
  return BenchCampus{std::move(scene).value(), std::move(ctx).value()};
}

}  // namespace wifixr::bench
