// @brief Session lifecycle, reference/action spaces, view location and swapchains.
#include <cmath>
#include <cstring>
#include <functional>

#include "api.hpp"
#include "api_util.hpp"
#include "compositor.hpp"
#include "pose_math.hpp"
#include "window.hpp"

namespace wifixr::sim {
namespace {

Swapchain* get_swapchain(XrSwapchain h) {
  return lookup<Swapchain>(raw(h), ObjType::kSwapchain);
}
Space* get_space(XrSpace h) {
  return lookup<Space>(raw(h), ObjType::kSpace);
}

const VkFormat kColorFormats[] = {VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_UNORM,
                                  VK_FORMAT_B8G8R8A8_UNORM};
const VkFormat kDepthFormats[] = {VK_FORMAT_D32_SFLOAT, VK_FORMAT_D16_UNORM, VK_FORMAT_D24_UNORM_S8_UINT,
                                  VK_FORMAT_D32_SFLOAT_S8_UINT};

bool is_depth_format(VkFormat f) {
  for (VkFormat d : kDepthFormats)
    if (d == f) return true;
  return false;
}

std::vector<VkFormat> supported_formats(const VkFns& vk, bool window) {
  std::vector<VkFormat> out;
  for (VkFormat f : kColorFormats) {
    VkFormatProperties p{};
    vk.vkGetPhysicalDeviceFormatProperties(vk.physical_device, f, &p);
    VkFormatFeatureFlags need = VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT;
    if (window) need |= VK_FORMAT_FEATURE_BLIT_SRC_BIT;
    if ((p.optimalTilingFeatures & need) == need) out.push_back(f);
  }
  for (VkFormat f : kDepthFormats) {
    VkFormatProperties p{};
    vk.vkGetPhysicalDeviceFormatProperties(vk.physical_device, f, &p);
    VkFormatFeatureFlags need =
        VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT;
    if ((p.optimalTilingFeatures & need) == need) out.push_back(f);
  }
  return out;
}

float yaw_of(const XrQuaternionf& q) {
  XrVector3f f = quat_rotate(q, {0, 0, -1});
  return std::atan2(-f.x, -f.z);
}

bool valid_reference_type(XrReferenceSpaceType t) {
  return t == XR_REFERENCE_SPACE_TYPE_VIEW || t == XR_REFERENCE_SPACE_TYPE_LOCAL ||
         t == XR_REFERENCE_SPACE_TYPE_STAGE;
}

// Submits a one-time command buffer on the application's queue (allowed in xrAcquireSwapchainImage).
bool submit_one_shot(Session& s, const std::function<void(VkCommandBuffer)>& record) {
  // Retire finished ones first.
  for (auto it = s.gpu.one_shots.begin(); it != s.gpu.one_shots.end();) {
    if (s.gpu.vk.vkGetFenceStatus(s.gpu.vk.device, it->fence) == VK_SUCCESS) {
      s.gpu.vk.vkDestroyFence(s.gpu.vk.device, it->fence, nullptr);
      s.gpu.vk.vkFreeCommandBuffers(s.gpu.vk.device, s.gpu.pool, 1, &it->cmd);
      it = s.gpu.one_shots.erase(it);
    } else {
      ++it;
    }
  }
  SessionVulkan::OneShot o{};
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = s.gpu.pool;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  if (s.gpu.vk.vkAllocateCommandBuffers(s.gpu.vk.device, &ai, &o.cmd) != VK_SUCCESS) return false;
  VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  if (s.gpu.vk.vkCreateFence(s.gpu.vk.device, &fi, nullptr, &o.fence) != VK_SUCCESS) {
    s.gpu.vk.vkFreeCommandBuffers(s.gpu.vk.device, s.gpu.pool, 1, &o.cmd);
    return false;
  }
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  s.gpu.vk.vkBeginCommandBuffer(o.cmd, &bi);
  record(o.cmd);
  s.gpu.vk.vkEndCommandBuffer(o.cmd);
  VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  si.commandBufferCount = 1;
  si.pCommandBuffers = &o.cmd;
  bool ok = s.gpu.vk.vkQueueSubmit(s.gpu.queue, 1, &si, o.fence) == VK_SUCCESS;
  s.gpu.one_shots.push_back(o);
  return ok;
}

}  // namespace

XrResult xrCreateSession(XrInstance instance, const XrSessionCreateInfo* info, XrSession* out) {
  return SIM_GUARD("xrCreateSession") {
    Instance* inst = get_instance(instance);
    if (!inst) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(info, XR_TYPE_SESSION_CREATE_INFO) || !out || info->createFlags != 0)
      return XR_ERROR_VALIDATION_FAILURE;
    if (info->systemId != 1) return XR_ERROR_SYSTEM_INVALID;
    const XrGraphicsBindingVulkanKHR* binding = nullptr;
    for (auto* n = static_cast<const XrBaseInStructure*>(info->next); n; n = n->next)
      if (n->type == XR_TYPE_GRAPHICS_BINDING_VULKAN_KHR)
        binding = reinterpret_cast<const XrGraphicsBindingVulkanKHR*>(n);
    bool vulkan =
        inst->has(XR_KHR_VULKAN_ENABLE_EXTENSION_NAME) || inst->has(XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME);
    if (!vulkan) return XR_ERROR_GRAPHICS_DEVICE_INVALID;  // headless sessions (XR_MND_headless) unsupported
    if (!inst->requirements_queried) return XR_ERROR_GRAPHICS_REQUIREMENTS_CALL_MISSING;
    if (!binding || binding->instance == VK_NULL_HANDLE || binding->physicalDevice == VK_NULL_HANDLE ||
        binding->device == VK_NULL_HANDLE)
      return XR_ERROR_GRAPHICS_DEVICE_INVALID;
    if (inst->chosen_physical_device != VK_NULL_HANDLE &&
        binding->physicalDevice != inst->chosen_physical_device)
      return XR_ERROR_GRAPHICS_DEVICE_INVALID;

    auto s = std::make_unique<Session>();
    s->instance = inst;
    PFN_vkGetInstanceProcAddr gipa = inst->app_gipa ? inst->app_gipa : vkGetInstanceProcAddr;
    if (!s->gpu.vk.load(gipa, binding->instance, binding->physicalDevice, binding->device)) {
      print_error("xrCreateSession", "cannot load the Vulkan functions the runtime needs");
      return XR_ERROR_RUNTIME_FAILURE;
    }
    uint32_t qn = 0;
    s->gpu.vk.vkGetPhysicalDeviceQueueFamilyProperties(binding->physicalDevice, &qn, nullptr);
    if (binding->queueFamilyIndex >= qn) return XR_ERROR_VALIDATION_FAILURE;
    s->gpu.vk.vkGetDeviceQueue(binding->device, binding->queueFamilyIndex, binding->queueIndex,
                               &s->gpu.queue);
    s->gpu.queue_family = binding->queueFamilyIndex;
    const bool window = inst->config.mode == DriveMode::kWindow;
    s->gpu.formats = supported_formats(s->gpu.vk, window);
    VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pi.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pi.queueFamilyIndex = s->gpu.queue_family;
    if (s->gpu.vk.vkCreateCommandPool(binding->device, &pi, nullptr, &s->gpu.pool) != VK_SUCCESS)
      return XR_ERROR_RUNTIME_FAILURE;
    if (!inst->config.capture_dir.empty())
      s->capture = std::make_unique<CaptureWriter>(s->gpu.vk, s->gpu.queue, s->gpu.queue_family,
                                                   inst->config.png_compression);
    if (window) {
      std::string error;
      if (!s->gpu.vk.load_window()) {
        error = "the window needs VK_KHR_surface, VK_KHR_xlib_surface and VK_KHR_swapchain enabled";
      } else {
        s->window = DesktopWindow::create(s->gpu.vk, s->gpu.queue, s->gpu.queue_family, inst->config, error);
      }
      if (!s->window) {
        print_error("xrCreateSession", "desktop window: " + error);
        s->capture.reset();
        s->gpu.vk.vkDestroyCommandPool(binding->device, s->gpu.pool, nullptr);
        return XR_ERROR_INITIALIZATION_FAILED;
      }
    }
    if (s->capture) s->compositors.push_back(make_capture_compositor(*s->capture, inst->config));
    if (s->window) s->compositors.push_back(make_window_compositor(*s->window));
    s->rest = rest_state(inst->config);
    s->tracked = inst->script.empty() ? s->rest : inst->script.front().state;
    s->local_in_stage = pose_identity();
    s->local_in_stage.position = s->tracked.head_pose_stage.position;
    s->local_in_stage.orientation =
        quat_axis_angle({0, 1, 0}, yaw_of(s->tracked.head_pose_stage.orientation));
    s->window_input.head_offset = pose_identity();
    Session* p = s.release();
    register_handle(p);
    inst->sessions.insert(p);
    set_session_state(*p, XR_SESSION_STATE_IDLE);
    set_session_state(*p, XR_SESSION_STATE_READY);
    *out = reinterpret_cast<XrSession>(p);
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrDestroySession(XrSession session) {
  return destroy_handle<Session>("xrDestroySession", session, ObjType::kSession, destroy_session);
}

XrResult xrBeginSession(XrSession session, const XrSessionBeginInfo* info) {
  return SIM_GUARD("xrBeginSession") {
    Session* s = get_session(session);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(info, XR_TYPE_SESSION_BEGIN_INFO)) return XR_ERROR_VALIDATION_FAILURE;
    if (s->lost) return XR_ERROR_SESSION_LOST;
    if (info->primaryViewConfigurationType != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO)
      return XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
    if (s->running) return XR_ERROR_SESSION_RUNNING;
    if (s->state != XR_SESSION_STATE_READY) return XR_ERROR_SESSION_NOT_READY;
    s->running = true;
    s->view_config = info->primaryViewConfigurationType;
    s->begin_clock = now_ns();
    s->sync_sent = s->visible_sent = false;
    s->waits_pending = 0;
    s->frame_begun = false;
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrEndSession(XrSession session) {
  return SIM_GUARD("xrEndSession") {
    Session* s = get_session(session);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (XrResult r = check_running(*s); r != XR_SUCCESS) return r;
    if (s->state != XR_SESSION_STATE_STOPPING) return XR_ERROR_SESSION_NOT_STOPPING;
    if (s->capture) s->capture->drain();
    s->running = false;
    s->frame_begun = false;
    s->waits_pending = 0;
    s->frame_cv.notify_all();
    set_session_state(*s, XR_SESSION_STATE_IDLE);
    if (s->exit_requested) {
      set_session_state(*s, XR_SESSION_STATE_EXITING);
    } else {
      set_session_state(*s, XR_SESSION_STATE_READY);
    }
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrRequestExitSession(XrSession session) {
  return SIM_GUARD("xrRequestExitSession") {
    Session* s = get_session(session);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (XrResult r = check_running(*s); r != XR_SUCCESS) return r;
    begin_exit(*s);
    return XR_SUCCESS;
  }
  SIM_END;
}

// --- spaces ---

XrResult xrEnumerateReferenceSpaces(XrSession session, uint32_t capacity, uint32_t* count,
                                    XrReferenceSpaceType* out) {
  return SIM_GUARD("xrEnumerateReferenceSpaces") {
    if (!get_session(session)) return XR_ERROR_HANDLE_INVALID;
    return two_call(
        capacity, count, out,
        std::vector<XrReferenceSpaceType>{XR_REFERENCE_SPACE_TYPE_VIEW, XR_REFERENCE_SPACE_TYPE_LOCAL,
                                          XR_REFERENCE_SPACE_TYPE_STAGE});
  }
  SIM_END;
}

XrResult xrCreateReferenceSpace(XrSession session, const XrReferenceSpaceCreateInfo* info, XrSpace* out) {
  return SIM_GUARD("xrCreateReferenceSpace") {
    Session* s = get_session(session);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(info, XR_TYPE_REFERENCE_SPACE_CREATE_INFO) || !out) return XR_ERROR_VALIDATION_FAILURE;
    if (!valid_reference_type(info->referenceSpaceType)) return XR_ERROR_REFERENCE_SPACE_UNSUPPORTED;
    if (!quat_is_unit(info->poseInReferenceSpace.orientation)) return XR_ERROR_POSE_INVALID;
    auto* sp = new Space();
    sp->session = s;
    sp->ref_type = info->referenceSpaceType;
    sp->offset = info->poseInReferenceSpace;
    sp->offset.orientation = quat_normalized(sp->offset.orientation);
    register_handle(sp);
    s->spaces.insert(sp);
    *out = reinterpret_cast<XrSpace>(sp);
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrGetReferenceSpaceBoundsRect(XrSession session, XrReferenceSpaceType type, XrExtent2Df* bounds) {
  return SIM_GUARD("xrGetReferenceSpaceBoundsRect") {
    Session* s = get_session(session);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (!bounds) return XR_ERROR_VALIDATION_FAILURE;
    if (!valid_reference_type(type)) return XR_ERROR_REFERENCE_SPACE_UNSUPPORTED;
    if (type != XR_REFERENCE_SPACE_TYPE_STAGE) {
      *bounds = {0.0f, 0.0f};
      return XR_SPACE_BOUNDS_UNAVAILABLE;
    }
    *bounds = {float(s->instance->config.stage_width_m), float(s->instance->config.stage_depth_m)};
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrCreateActionSpace(XrSession session, const XrActionSpaceCreateInfo* info, XrSpace* out) {
  return SIM_GUARD("xrCreateActionSpace") {
    Session* s = get_session(session);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(info, XR_TYPE_ACTION_SPACE_CREATE_INFO) || !out) return XR_ERROR_VALIDATION_FAILURE;
    Action* a = lookup<Action>(raw(info->action), ObjType::kAction);
    if (!a) return XR_ERROR_HANDLE_INVALID;
    if (a->xr_type != XR_ACTION_TYPE_POSE_INPUT) return XR_ERROR_ACTION_TYPE_MISMATCH;
    if (info->subactionPath != XR_NULL_PATH) {
      std::string tmp;
      if (!path_string(info->subactionPath, tmp)) return XR_ERROR_PATH_INVALID;
      bool listed = false;
      for (XrPath p : a->subaction_paths) listed = listed || p == info->subactionPath;
      if (!listed) return XR_ERROR_PATH_UNSUPPORTED;
    }
    if (!quat_is_unit(info->poseInActionSpace.orientation)) return XR_ERROR_POSE_INVALID;
    auto* sp = new Space();
    sp->session = s;
    sp->is_action = true;
    sp->action = a;
    sp->subaction = info->subactionPath;
    sp->offset = info->poseInActionSpace;
    sp->offset.orientation = quat_normalized(sp->offset.orientation);
    register_handle(sp);
    s->spaces.insert(sp);
    *out = reinterpret_cast<XrSpace>(sp);
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrLocateSpace(XrSpace space, XrSpace base, XrTime time, XrSpaceLocation* location) {
  return SIM_GUARD("xrLocateSpace") {
    Space* sp = get_space(space);
    Space* bs = get_space(base);
    if (!sp || !bs) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(location, XR_TYPE_SPACE_LOCATION)) return XR_ERROR_VALIDATION_FAILURE;
    if (time <= 0) return XR_ERROR_TIME_INVALID;
    if (sp->session != bs->session) return XR_ERROR_VALIDATION_FAILURE;
    bool v1 = true, v2 = true;
    XrPosef stage_space = space_in_stage(*sp->session, *sp, v1);
    XrPosef stage_base = space_in_stage(*sp->session, *bs, v2);
    XrSpaceVelocity* vel = nullptr;
    for (auto* n = static_cast<XrBaseOutStructure*>(location->next); n; n = n->next)
      if (n->type == XR_TYPE_SPACE_VELOCITY) vel = reinterpret_cast<XrSpaceVelocity*>(n);
    if (vel) {
      vel->velocityFlags = 0;
      vel->linearVelocity = {0, 0, 0};
      vel->angularVelocity = {0, 0, 0};
    }
    if (!v1 || !v2) {
      location->locationFlags = 0;
      location->pose = pose_identity();
      return XR_SUCCESS;
    }
    location->pose = pose_mul(pose_inverse(stage_base), stage_space);
    location->locationFlags = XR_SPACE_LOCATION_ORIENTATION_VALID_BIT | XR_SPACE_LOCATION_POSITION_VALID_BIT |
                              XR_SPACE_LOCATION_ORIENTATION_TRACKED_BIT |
                              XR_SPACE_LOCATION_POSITION_TRACKED_BIT;
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrDestroySpace(XrSpace space) {
  return destroy_handle<Space>("xrDestroySpace", space, ObjType::kSpace, destroy_space);
}

XrResult xrLocateViews(XrSession session, const XrViewLocateInfo* info, XrViewState* state, uint32_t capacity,
                       uint32_t* count, XrView* views) {
  return SIM_GUARD("xrLocateViews") {
    Session* s = get_session(session);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(info, XR_TYPE_VIEW_LOCATE_INFO) || bad_struct(state, XR_TYPE_VIEW_STATE) || !count)
      return XR_ERROR_VALIDATION_FAILURE;
    Space* sp = get_space(info->space);
    if (!sp) return XR_ERROR_HANDLE_INVALID;
    if (info->viewConfigurationType != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO)
      return XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
    if (info->displayTime <= 0) return XR_ERROR_TIME_INVALID;
    *count = 2;
    if (capacity == 0) return XR_SUCCESS;
    if (capacity < 2) return XR_ERROR_SIZE_INSUFFICIENT;
    if (!views || views[0].type != XR_TYPE_VIEW || views[1].type != XR_TYPE_VIEW)
      return XR_ERROR_VALIDATION_FAILURE;
    bool valid = true;
    XrPosef stage_base = space_in_stage(*s, *sp, valid);
    const SimConfig& c = s->instance->config;
    const double d2r = 3.14159265358979323846 / 180.0;
    for (int eye = 0; eye < 2; ++eye) {
      const FovDeg& f = eye == 0 ? c.left_fov_deg : c.right_fov_deg;
      views[eye].fov = {float(f.left_deg * d2r), float(f.right_deg * d2r), float(f.up_deg * d2r),
                        float(f.down_deg * d2r)};
      views[eye].pose = valid ? pose_mul(pose_inverse(stage_base), eye_pose_stage(*s, eye)) : pose_identity();
    }
    state->viewStateFlags = valid
                                ? (XR_VIEW_STATE_ORIENTATION_VALID_BIT | XR_VIEW_STATE_POSITION_VALID_BIT |
                                   XR_VIEW_STATE_ORIENTATION_TRACKED_BIT | XR_VIEW_STATE_POSITION_TRACKED_BIT)
                                : 0;
    return XR_SUCCESS;
  }
  SIM_END;
}

// --- swapchains ---

XrResult xrEnumerateSwapchainFormats(XrSession session, uint32_t capacity, uint32_t* count,
                                     int64_t* formats) {
  return SIM_GUARD("xrEnumerateSwapchainFormats") {
    Session* s = get_session(session);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    std::vector<int64_t> v;
    for (VkFormat f : s->gpu.formats) v.push_back(int64_t(f));
    return two_call(capacity, count, formats, v);
  }
  SIM_END;
}

XrResult xrCreateSwapchain(XrSession session, const XrSwapchainCreateInfo* info, XrSwapchain* out) {
  return SIM_GUARD("xrCreateSwapchain") {
    Session* s = get_session(session);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(info, XR_TYPE_SWAPCHAIN_CREATE_INFO) || !out) return XR_ERROR_VALIDATION_FAILURE;
    if (s->lost) return XR_ERROR_SESSION_LOST;
    const XrSwapchainCreateFlags known_flags =
        XR_SWAPCHAIN_CREATE_PROTECTED_CONTENT_BIT | XR_SWAPCHAIN_CREATE_STATIC_IMAGE_BIT;
    const XrSwapchainUsageFlags known_usage =
        XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT | XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT |
        XR_SWAPCHAIN_USAGE_UNORDERED_ACCESS_BIT | XR_SWAPCHAIN_USAGE_TRANSFER_SRC_BIT |
        XR_SWAPCHAIN_USAGE_TRANSFER_DST_BIT | XR_SWAPCHAIN_USAGE_SAMPLED_BIT |
        XR_SWAPCHAIN_USAGE_MUTABLE_FORMAT_BIT;
    if ((info->createFlags & ~known_flags) || (info->usageFlags & ~known_usage))
      return XR_ERROR_VALIDATION_FAILURE;
    if (info->createFlags & XR_SWAPCHAIN_CREATE_PROTECTED_CONTENT_BIT) return XR_ERROR_FEATURE_UNSUPPORTED;
    VkFormat fmt = VkFormat(info->format);
    bool listed = false;
    for (VkFormat f : s->gpu.formats) listed = listed || f == fmt;
    if (!listed) return XR_ERROR_SWAPCHAIN_FORMAT_UNSUPPORTED;
    const SimConfig& c = s->instance->config;
    if (info->width == 0 || info->height == 0 || info->width > c.max_eye_width_px ||
        info->height > c.max_eye_height_px || info->arraySize == 0 || info->mipCount == 0 ||
        info->sampleCount == 0 || info->sampleCount > c.max_samples ||
        (info->sampleCount & (info->sampleCount - 1)) != 0)
      return XR_ERROR_VALIDATION_FAILURE;
    if (info->faceCount != 1)
      return info->faceCount == 6 ? XR_ERROR_FEATURE_UNSUPPORTED : XR_ERROR_VALIDATION_FAILURE;
    const bool depth = is_depth_format(fmt);
    if ((depth && (info->usageFlags & XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT)) ||
        (!depth && (info->usageFlags & XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT)))
      return XR_ERROR_FEATURE_UNSUPPORTED;

    // Usage: what the application asked for, plus transfer-source for capture and the window.
    VkImageUsageFlags usage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    if (info->usageFlags & XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT)
      usage |= VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    if (info->usageFlags & XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT)
      usage |= VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
    if (info->usageFlags & XR_SWAPCHAIN_USAGE_UNORDERED_ACCESS_BIT) usage |= VK_IMAGE_USAGE_STORAGE_BIT;
    if (info->usageFlags & XR_SWAPCHAIN_USAGE_TRANSFER_DST_BIT) usage |= VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    if (info->usageFlags & XR_SWAPCHAIN_USAGE_SAMPLED_BIT) usage |= VK_IMAGE_USAGE_SAMPLED_BIT;
    VkImageCreateInfo ici{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    if (info->usageFlags & XR_SWAPCHAIN_USAGE_MUTABLE_FORMAT_BIT)
      ici.flags |= VK_IMAGE_CREATE_MUTABLE_FORMAT_BIT;
    ici.imageType = VK_IMAGE_TYPE_2D;
    ici.format = fmt;
    ici.extent = {info->width, info->height, 1};
    ici.mipLevels = info->mipCount;
    ici.arrayLayers = info->arraySize;
    ici.samples = VkSampleCountFlagBits(info->sampleCount);
    ici.tiling = VK_IMAGE_TILING_OPTIMAL;
    ici.usage = usage;
    ici.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    ici.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImageFormatProperties ifp{};
    if (s->gpu.vk.vkGetPhysicalDeviceImageFormatProperties(s->gpu.vk.physical_device, fmt, VK_IMAGE_TYPE_2D,
                                                           VK_IMAGE_TILING_OPTIMAL, usage, ici.flags,
                                                           &ifp) != VK_SUCCESS ||
        !(ifp.sampleCounts & ici.samples) || ifp.maxArrayLayers < info->arraySize ||
        ifp.maxMipLevels < info->mipCount)
      return XR_ERROR_FEATURE_UNSUPPORTED;

    auto sc = std::make_unique<Swapchain>();
    sc->session = s;
    sc->info = *info;
    sc->info.next = nullptr;
    sc->format = fmt;
    sc->depth = depth;
    const uint32_t n = (info->createFlags & XR_SWAPCHAIN_CREATE_STATIC_IMAGE_BIT) ? 1 : 3;
    for (uint32_t i = 0; i < n; ++i) {
      SwapchainImage img{};
      bool ok = s->gpu.vk.vkCreateImage(s->gpu.vk.device, &ici, nullptr, &img.image) == VK_SUCCESS;
      if (ok) {
        VkMemoryRequirements req{};
        s->gpu.vk.vkGetImageMemoryRequirements(s->gpu.vk.device, img.image, &req);
        VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
        ai.allocationSize = req.size;
        ai.memoryTypeIndex =
            find_memory_type(s->gpu.vk, req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
        if (ai.memoryTypeIndex == UINT32_MAX)
          ai.memoryTypeIndex = find_memory_type(s->gpu.vk, req.memoryTypeBits, 0);
        ok = s->gpu.vk.vkAllocateMemory(s->gpu.vk.device, &ai, nullptr, &img.memory) == VK_SUCCESS &&
             s->gpu.vk.vkBindImageMemory(s->gpu.vk.device, img.image, img.memory, 0) == VK_SUCCESS;
      }
      sc->images.push_back(img);
      if (!ok) {
        for (auto& m : sc->images) {
          if (m.image) s->gpu.vk.vkDestroyImage(s->gpu.vk.device, m.image, nullptr);
          if (m.memory) s->gpu.vk.vkFreeMemory(s->gpu.vk.device, m.memory, nullptr);
        }
        return XR_ERROR_OUT_OF_MEMORY;
      }
    }
    Swapchain* p = sc.release();
    register_handle(p);
    s->swapchains.insert(p);
    *out = reinterpret_cast<XrSwapchain>(p);
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrDestroySwapchain(XrSwapchain swapchain) {
  return destroy_handle<Swapchain>("xrDestroySwapchain", swapchain, ObjType::kSwapchain, destroy_swapchain);
}

XrResult xrEnumerateSwapchainImages(XrSwapchain swapchain, uint32_t capacity, uint32_t* count,
                                    XrSwapchainImageBaseHeader* images) {
  return SIM_GUARD("xrEnumerateSwapchainImages") {
    Swapchain* sc = get_swapchain(swapchain);
    if (!sc) return XR_ERROR_HANDLE_INVALID;
    if (!count) return XR_ERROR_VALIDATION_FAILURE;
    *count = uint32_t(sc->images.size());
    if (capacity == 0) return XR_SUCCESS;
    if (capacity < sc->images.size()) return XR_ERROR_SIZE_INSUFFICIENT;
    if (!images) return XR_ERROR_VALIDATION_FAILURE;
    auto* vk_images = reinterpret_cast<XrSwapchainImageVulkanKHR*>(images);
    for (size_t i = 0; i < sc->images.size(); ++i)
      if (vk_images[i].type != XR_TYPE_SWAPCHAIN_IMAGE_VULKAN_KHR) return XR_ERROR_VALIDATION_FAILURE;
    for (size_t i = 0; i < sc->images.size(); ++i) vk_images[i].image = sc->images[i].image;
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrAcquireSwapchainImage(XrSwapchain swapchain, const XrSwapchainImageAcquireInfo* info,
                                 uint32_t* index) {
  return SIM_GUARD("xrAcquireSwapchainImage") {
    Swapchain* sc = get_swapchain(swapchain);
    if (!sc) return XR_ERROR_HANDLE_INVALID;
    if ((info && info->type != XR_TYPE_SWAPCHAIN_IMAGE_ACQUIRE_INFO) || !index)
      return XR_ERROR_VALIDATION_FAILURE;
    Session& s = *sc->session;
    if (s.lost) return XR_ERROR_SESSION_LOST;
    const bool is_static = (sc->info.createFlags & XR_SWAPCHAIN_CREATE_STATIC_IMAGE_BIT) != 0;
    if (is_static && sc->ever_acquired) return XR_ERROR_CALL_ORDER_INVALID;
    if (sc->acquired.size() >= sc->images.size()) return XR_ERROR_CALL_ORDER_INVALID;
    uint32_t i = sc->next_index;
    SwapchainImage& img = sc->images[i];
    if (!img.initialised) {
      // Hand the image over in the layout the spec names (attachment-optimal), on the app's queue.
      VkImage image = img.image;
      const bool depth = sc->depth;
      VkImageAspectFlags aspect = depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
      if (sc->format == VK_FORMAT_D24_UNORM_S8_UINT || sc->format == VK_FORMAT_D32_SFLOAT_S8_UINT)
        aspect |= VK_IMAGE_ASPECT_STENCIL_BIT;
      const uint32_t mips = sc->info.mipCount, layers = sc->info.arraySize;
      bool ok = submit_one_shot(s, [&](VkCommandBuffer cmd) {
        VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
        b.srcAccessMask = 0;
        b.dstAccessMask = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;
        b.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
        b.newLayout = depth ? VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL
                            : VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        b.image = image;
        b.subresourceRange = {aspect, 0, mips, 0, layers};
        s.gpu.vk.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT,
                                      VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0, 0, nullptr, 0, nullptr, 1, &b);
      });
      if (!ok) return XR_ERROR_RUNTIME_FAILURE;
      img.initialised = true;
    }
    sc->acquired.push_back(i);
    sc->ever_acquired = true;
    sc->next_index = (i + 1) % uint32_t(sc->images.size());
    *index = i;
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrWaitSwapchainImage(XrSwapchain swapchain, const XrSwapchainImageWaitInfo* info) {
  return SIM_GUARD("xrWaitSwapchainImage") {
    Swapchain* sc = get_swapchain(swapchain);
    if (!sc) return XR_ERROR_HANDLE_INVALID;
    if (bad_struct(info, XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO)) return XR_ERROR_VALIDATION_FAILURE;
    if (sc->session->lost) return XR_ERROR_SESSION_LOST;
    // One waited image at a time, and only an acquired one.
    if (sc->acquired.empty() || sc->waited) return XR_ERROR_CALL_ORDER_INVALID;
    // The runtime's own reads of the image are ordered on the application's queue, so the image
    // is writable as soon as it is handed out; nothing to block on (and no queue access here).
    sc->waited = true;
    return XR_SUCCESS;
  }
  SIM_END;
}

XrResult xrReleaseSwapchainImage(XrSwapchain swapchain, const XrSwapchainImageReleaseInfo* info) {
  return SIM_GUARD("xrReleaseSwapchainImage") {
    Swapchain* sc = get_swapchain(swapchain);
    if (!sc) return XR_ERROR_HANDLE_INVALID;
    if (info && info->type != XR_TYPE_SWAPCHAIN_IMAGE_RELEASE_INFO) return XR_ERROR_VALIDATION_FAILURE;
    if (sc->session->lost) return XR_ERROR_SESSION_LOST;
    if (sc->acquired.empty() || !sc->waited) return XR_ERROR_CALL_ORDER_INVALID;
    sc->last_released = sc->acquired.front();
    sc->acquired.pop_front();
    sc->waited = false;
    return XR_SUCCESS;
  }
  SIM_END;
}

}  // namespace wifixr::sim
