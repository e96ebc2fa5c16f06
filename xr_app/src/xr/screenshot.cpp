// @brief Screenshot names and the eye image's copy to a PNG.
#include "screenshot.hpp"

#include <cmath>
#include <cstdio>
#include <system_error>

#include "assets/scene/map_image.hpp"

namespace wifixr::app {

std::string screenshot_name(std::time_t when, glm::vec3 p, float yaw_deg) {
  std::tm tm{};
  localtime_r(&when, &tm);
  char date[32];
  std::strftime(date, sizeof date, "%Y%m%d-%H%M%S", &tm);
  float yaw = std::fmod(yaw_deg, 360.0f);
  if (yaw < 0.0f) yaw += 360.0f;
  char name[160];
  std::snprintf(name, sizeof name, "wifixr-%s-e%.1fn%.1fu%.1f-yaw%d.png", date, p.x, p.y, p.z,
                int(std::lround(yaw)) % 360);
  return name;
}

std::filesystem::path unused_screenshot_path(const std::filesystem::path& folder, const std::string& name) {
  std::filesystem::path path = folder / name;
  std::error_code ec;
  const std::string stem = path.stem().string();
  for (int n = 2; std::filesystem::exists(path, ec); ++n)
    path = folder / (stem + "-" + std::to_string(n) + ".png");
  return path;
}

void EyeScreenshot::record(render::VulkanContext& ctx, VkCommandBuffer cmd,
                           const render::RenderTargetRef& target, std::uint32_t layer) {
  extent_ = target.extent;
  bgra_ = target.color_format == VK_FORMAT_B8G8R8A8_SRGB || target.color_format == VK_FORMAT_B8G8R8A8_UNORM;
  buffer_.emplace(ctx, VkDeviceSize{extent_.width} * extent_.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                  VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  render::record_layer_readback(cmd, target.color, VK_IMAGE_ASPECT_COLOR_BIT, layer, target.layers, extent_,
                                VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, buffer_->get());
}

Status EyeScreenshot::write(const std::filesystem::path& path) {
  if (!buffer_) return fail(path.string(), "no screenshot was taken");
  assets::Rgba8Image img;
  img.width = extent_.width;
  img.height = extent_.height;
  const auto* src = static_cast<const std::uint8_t*>(buffer_->mapped());
  img.pixels.assign(src, src + std::size_t(img.width) * img.height * 4);
  for (std::size_t i = 0; i < img.pixels.size(); i += 4) {
    if (bgra_) std::swap(img.pixels[i], img.pixels[i + 2]);
    img.pixels[i + 3] = 255;
  }
  buffer_.reset();
  return assets::write_png(path, img);
}

}  // namespace wifixr::app
