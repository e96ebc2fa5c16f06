// @brief OverlayRenderer: ImGui into an atlas (its own render pass), then world quads per eye.
#include "render/overlay_renderer.hpp"

#include <imgui.h>
#include <imgui_impl_vulkan.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "common/panic.hpp"
#include "frame_uniforms.hpp"
#include "overlay_frag.spv.h"
#include "overlay_vert.spv.h"
#include "render/descriptors.hpp"
#include "render/dynamic_rendering.hpp"
#include "render/pipeline_builder.hpp"
#include "render/vk_check.hpp"

namespace wifixr::render {

namespace {

struct QuadPush {
  glm::vec4 corner, right, down, uv;
};
struct OverlayViews {
  glm::mat4 view_proj[kMaxPassViews];  ///< per view of the pass (std140)
};

glm::vec3 any_perpendicular(glm::vec3 v) {
  const glm::vec3 a = std::abs(v.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
  return glm::normalize(glm::cross(v, a));
}

void check_imgui_vk(VkResult r) {
  if (r != VK_SUCCESS) throw VulkanError(r, "ImGui Vulkan backend: " + vk_result_name(r));
}

// The ImGui backend keeps its state in the current context's io; make `ctx` current for a scope.
class CurrentImGui {
 public:
  explicit CurrentImGui(ImGuiContext* ctx) : previous_(ImGui::GetCurrentContext()) {
    ImGui::SetCurrentContext(ctx);
  }
  ~CurrentImGui() { ImGui::SetCurrentContext(previous_); }
  CurrentImGui(const CurrentImGui&) = delete;
  CurrentImGui& operator=(const CurrentImGui&) = delete;

 private:
  ImGuiContext* previous_;
};

}  // namespace

OverlayQuad facing_ribbon(glm::vec3 from, glm::vec3 to, float width_m, glm::vec3 eye, glm::vec3 color) {
  const glm::vec3 along = to - from;
  const float length = glm::length(along);
  const glm::vec3 dir = length > 0.0f ? along / length : glm::vec3(0, 1, 0);
  glm::vec3 side = glm::cross(dir, eye - from);
  side = glm::length(side) > 1e-6f ? glm::normalize(side) : any_perpendicular(dir);
  OverlayQuad q;
  q.corner_enu_m = from - 0.5f * width_m * side;
  q.right_enu_m = width_m * side;
  q.down_enu_m = along;
  q.color = color;
  return q;
}

OverlayQuad facing_square(glm::vec3 centre, float size_m, glm::vec3 eye, glm::vec3 color) {
  const glm::vec3 to_eye = eye - centre;
  const glm::vec3 n = glm::length(to_eye) > 1e-6f ? glm::normalize(to_eye) : glm::vec3(0, 0, 1);
  glm::vec3 right = glm::cross(glm::vec3(0, 0, 1), n);
  right = glm::length(right) > 1e-3f ? glm::normalize(right) : any_perpendicular(n);
  const glm::vec3 up = glm::cross(n, right);
  OverlayQuad q;
  q.corner_enu_m = centre - 0.5f * size_m * right + 0.5f * size_m * up;
  q.right_enu_m = size_m * right;
  q.down_enu_m = -size_m * up;
  q.color = color;
  return q;
}

OverlayRenderer::OverlayRenderer(VulkanContext& ctx, ImGuiContext* imgui, VkExtent2D atlas_extent,
                                 VkFormat color_format, VkFormat depth_format, std::uint32_t frames_in_flight)
    : ctx_(ctx),
      imgui_(imgui),
      extent_(atlas_extent),
      color_format_(color_format),
      depth_format_(depth_format) {
  const VkDevice dev = ctx.device();
  ImageDesc d;
  d.extent = atlas_extent;
  d.format = VK_FORMAT_R8G8B8A8_UNORM;
  d.usage =
      VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  atlas_ = Image(ctx, d);

  // The atlas render pass: cleared every frame; waits for the previous frame's sampling (WAR on
  // the layout transition) and hands over to this frame's fragment shaders.
  VkAttachmentDescription att{};
  att.format = d.format;
  att.samples = VK_SAMPLE_COUNT_1_BIT;
  att.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  att.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  att.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  att.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  att.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  att.finalLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
  VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription sub{};
  sub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  sub.colorAttachmentCount = 1;
  sub.pColorAttachments = &ref;
  VkSubpassDependency deps[2]{};
  deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
  deps[0].dstSubpass = 0;
  deps[0].srcStageMask = VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT;
  deps[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  deps[0].srcAccessMask = 0;
  deps[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT;
  deps[1].srcSubpass = 0;
  deps[1].dstSubpass = VK_SUBPASS_EXTERNAL;
  deps[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  deps[1].dstStageMask = VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT;
  deps[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  deps[1].dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT;
  VkRenderPassCreateInfo rpi{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  rpi.attachmentCount = 1;
  rpi.pAttachments = &att;
  rpi.subpassCount = 1;
  rpi.pSubpasses = &sub;
  rpi.dependencyCount = 2;
  rpi.pDependencies = deps;
  VkRenderPass rp = VK_NULL_HANDLE;
  VK_CHECK(vkCreateRenderPass(dev, &rpi, nullptr, &rp));
  render_pass_ = DeviceHandle<VkRenderPass>(dev, rp, vkDestroyRenderPass);
  VkImageView view = atlas_.view();
  VkFramebufferCreateInfo fbi{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  fbi.renderPass = rp;
  fbi.attachmentCount = 1;
  fbi.pAttachments = &view;
  fbi.width = atlas_extent.width;
  fbi.height = atlas_extent.height;
  fbi.layers = 1;
  VkFramebuffer fb = VK_NULL_HANDLE;
  VK_CHECK(vkCreateFramebuffer(dev, &fbi, nullptr, &fb));
  framebuffer_ = DeviceHandle<VkFramebuffer>(dev, fb, vkDestroyFramebuffer);

  // ImGui's font texture set (ours come from the frame ring's transient pool).
  const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};
  VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  dpi.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  dpi.maxSets = 1;
  dpi.poolSizeCount = 1;
  dpi.pPoolSizes = &size;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorPool(dev, &dpi, nullptr, &pool));
  pool_ = DeviceHandle<VkDescriptorPool>(dev, pool, vkDestroyDescriptorPool);

  sampler_ = make_clamped_sampler(dev, VK_FILTER_LINEAR);

  const VkDescriptorSetLayoutBinding b[2] = {
      {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr},
      {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}};
  set_layout_ = make_set_layout(dev, b);
  const VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                                 sizeof(QuadPush)};
  layout_ = make_pipeline_layout(dev, set_layout_.get(), std::span(&push, 1));

  pipeline_ = build_pipeline(0);

  CurrentImGui current(imgui_);
  ImGui_ImplVulkan_InitInfo init{};
  init.Instance = ctx.instance();
  init.PhysicalDevice = ctx.physical_device();
  init.Device = dev;
  init.QueueFamily = ctx.queue_family();
  init.Queue = ctx.queue();
  init.DescriptorPool = pool;
  init.Subpass = 0;
  init.MinImageCount = std::max(2u, frames_in_flight);
  init.ImageCount = init.MinImageCount;
  init.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  init.CheckVkResultFn = check_imgui_vk;
  if (!ImGui_ImplVulkan_Init(&init, rp))
    throw VulkanError(VK_ERROR_INITIALIZATION_FAILED, "ImGui_ImplVulkan_Init failed");
  backend_ready_ = true;
  ctx.submit_and_wait([](VkCommandBuffer cmd) {
    if (!ImGui_ImplVulkan_CreateFontsTexture(cmd))
      throw VulkanError(VK_ERROR_INITIALIZATION_FAILED, "ImGui_ImplVulkan_CreateFontsTexture failed");
  });
  ImGui_ImplVulkan_DestroyFontUploadObjects();
}

DeviceHandle<VkPipeline> OverlayRenderer::build_pipeline(std::uint32_t view_mask) const {
  PipelineDesc pd;
  pd.vertex = WIFIXR_SHADER(spv_overlay_vert);
  pd.fragment = WIFIXR_SHADER(spv_overlay_frag);
  pd.layout = layout_.get();
  pd.color_format = color_format_;
  pd.depth_format = depth_format_;
  pd.cull = VK_CULL_MODE_NONE;  // the panel reads mirrored from behind rather than vanishing
  pd.depth_write = false;
  pd.alpha_blend = true;
  pd.view_mask = view_mask;
  return build_graphics_pipeline(ctx_.device(), pd);
}

OverlayRenderer::~OverlayRenderer() {
  if (backend_ready_) {
    vkDeviceWaitIdle(ctx_.device());
    CurrentImGui current(imgui_);
    ImGui_ImplVulkan_Shutdown();
  }
}

void OverlayRenderer::record_atlas(FrameRing& frames, ImDrawData* draw_data) {
  VkCommandBuffer cmd = frames.current().cmd;
  VkClearValue clear{};
  VkRenderPassBeginInfo bi{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  bi.renderPass = render_pass_.get();
  bi.framebuffer = framebuffer_.get();
  bi.renderArea = {{0, 0}, extent_};
  bi.clearValueCount = 1;
  bi.pClearValues = &clear;
  vkCmdBeginRenderPass(cmd, &bi, VK_SUBPASS_CONTENTS_INLINE);
  if (draw_data) {
    CurrentImGui current(imgui_);
    ImGui_ImplVulkan_RenderDrawData(draw_data, cmd);
  }
  vkCmdEndRenderPass(cmd);
}

void OverlayRenderer::record(FrameRing& frames, std::span<const View> views, const RenderTargetRef& target,
                             std::span<const OverlayQuad> quads) {
  WIFIXR_ASSERT(!views.empty() && views.size() <= 2 && views.size() == target.layers);
  if (quads.empty()) return;
  const bool multiview = views.size() > 1;
  if (multiview && !multiview_pipeline_) multiview_pipeline_ = build_pipeline(0b11u);
  VkCommandBuffer cmd = frames.current().cmd;

  OverlayViews u{};
  for (std::size_t i = 0; i < views.size(); ++i) u.view_proj[i] = views[i].proj * views[i].T_view_enu;
  const std::uint32_t offset = frames.push_uniforms(std::as_bytes(std::span(&u, 1)));
  VkDescriptorSet set = frames.allocate_descriptor_set(set_layout_.get());
  DescriptorWrites(set)
      .buffer(0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC,
              {frames.uniform_buffer(frames.current().slot), 0, sizeof(OverlayViews)})
      .image(1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
             {sampler_.get(), atlas_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL})
      .update(ctx_.device());

  // The volume pass's colour writes (and the scene's depth) must land before we test and blend.
  wait_for_earlier_passes(cmd, true);

  const auto color = loaded_attachment(target.color_view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  const auto depth = loaded_attachment(target.depth_view, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
  begin_rendering(cmd, target.extent, color, &depth, multiview ? 0b11u : 0u);
  set_viewport_and_scissor(cmd, target.extent);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                    multiview ? multiview_pipeline_.get() : pipeline_.get());
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &set, 1, &offset);
  for (const OverlayQuad& q : quads) {
    const QuadPush p{glm::vec4(q.corner_enu_m, q.color.r), glm::vec4(q.right_enu_m, q.color.g),
                     glm::vec4(q.down_enu_m, q.color.b),
                     q.textured ? q.uv : glm::vec4(-1.0f, q.alpha, q.disc ? 1.0f : 0.0f, 0.0f)};
    vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof p, &p);
    vkCmdDraw(cmd, 6, 1, 0, 0);
  }
  vkCmdEndRendering(cmd);
}

}  // namespace wifixr::render
