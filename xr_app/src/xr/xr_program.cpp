// @brief run_xr_walkthrough: the OpenXR lifecycle around the per-eye scene renderer.
#include "xr_program.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <span>
#include <sstream>
#include <thread>

#include "common/atomic_file.hpp"
#include "locomotion.hpp"
#include "panel/panel_controller.hpp"
#include "panel/planner_session.hpp"
#include "panel/planner_volume.hpp"
#include "ptf/ptf_settings.hpp"
#include "render/frame_ring.hpp"
#include "render/gpu_resources.hpp"
#include "render/scene_renderer.hpp"
#include "render/vk_check.hpp"
#include "render/vk_context.hpp"
#include "render/volume_renderer.hpp"
#include "scene_volume.hpp"
#include "stage_frame.hpp"
#include "user_ptf.hpp"
#include "xr_check.hpp"
#include "xr_input.hpp"

namespace wifixr::app {
namespace {

constexpr float kNearM = 0.05f;

// Resident set size of this process (for the soak run's memory-growth check).
long resident_kib() {
  long pages = 0, resident = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

// Milliseconds since this process started (the kernel's start time, 10 ms resolution), or −1.
double ms_since_process_start() {
  std::ifstream stat("/proc/self/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const auto paren = text.rfind(')');  // the command name may hold spaces
  if (paren == std::string::npos) return -1.0;
  std::istringstream fields(text.substr(paren + 2));
  std::string field;
  for (int i = 3; i <= 22 && fields >> field; ++i) {
  }
  if (field.empty() || field.find_first_not_of("0123456789") != std::string::npos) return -1.0;
  timespec now{};
  clock_gettime(CLOCK_BOOTTIME, &now);
  const double start_s = std::stod(field) / double(sysconf(_SC_CLK_TCK));
  return (double(now.tv_sec) + now.tv_nsec * 1e-9 - start_s) * 1e3;
}

template <typename T>
T xr_proc(XrInstance instance, const char* name) {
  PFN_xrVoidFunction fn = nullptr;
  XR_CHECK(xrGetInstanceProcAddr(instance, name, &fn));
  return reinterpret_cast<T>(fn);
}

std::vector<std::string> split_spaces(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string word;
  while (in >> word) out.push_back(word);
  return out;
}

bool has_layer(const char* name) {
  std::uint32_t n = 0;
  vkEnumerateInstanceLayerProperties(&n, nullptr);
  std::vector<VkLayerProperties> layers(n);
  vkEnumerateInstanceLayerProperties(&n, layers.data());
  for (auto& l : layers)
    if (!std::strcmp(l.layerName, name)) return true;
  return false;
}

/// The Vulkan instance and device the runtime asked us to create: we own and destroy them.
struct VulkanHandles {
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  std::uint32_t queue_family = 0;
  ~VulkanHandles() {
    if (device) vkDestroyDevice(device, nullptr);
    if (instance) vkDestroyInstance(instance, nullptr);
  }
};

struct Swapchain {
  XrSwapchain handle = XR_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent{};
  std::uint32_t layers = 1;  ///< 2: a multiview swapchain, layer i = view i
  std::vector<VkImage> images;
  std::vector<render::DeviceHandle<VkImageView>> views;
};

class Walkthrough {
 public:
  Walkthrough(const assets::Scene& scene, const XrRunOptions& options)
      : scene_(scene), options_(options), buildings_(scene.buildings) {
    render_scale_ = options_.render_scale.automatic ? budget_.scale() : options_.render_scale.fixed;
    printed_scale_ = render_scale_;
  }
  ~Walkthrough() { destroy_all(); }

  XrRunReport run() {
    auto volume = default_scene_volume(scene_);
    if (!volume.ok()) throw std::runtime_error(volume.error().message());
    volume_ = std::move(volume).value();
    if (!options_.ptf_mix.empty())
      if (auto mixed = ptf::apply_ptf_list(volume_.params, options_.ptf_mix); !mixed.ok())
        throw std::runtime_error(mixed.error().message());
    PlannerSessionOptions po;
    po.background = !options_.planner_in_frame;
    planner_ = std::make_unique<PlannerSession>(scene_, volume_.layers, std::move(po));
    if (options_.print_progress) std::cout << "WiFi volume: " << volume_.layers.networks.size() << " networks, "
                                           << volume_.source << "\n";
    create_instance();
    create_vulkan();
    create_session();
    frame_loop();
    if (ctx_) report_.validation_errors = ctx_->validation().errors;
    report_.render_scale = render_scale_;
    if (!options_.trace_path.empty()) {
      auto written = write_file_atomic(options_.trace_path, trace_);
      if (!written.ok()) throw std::runtime_error(written.error().message());
    }
    return report_;
  }

 private:
  void create_instance() {
    std::uint32_t n = 0;
    XR_CHECK(xrEnumerateInstanceExtensionProperties(nullptr, 0, &n, nullptr));
    std::vector<XrExtensionProperties> exts(n, {XR_TYPE_EXTENSION_PROPERTIES});
    XR_CHECK(xrEnumerateInstanceExtensionProperties(nullptr, n, &n, exts.data()));
    for (auto& e : exts) {
      if (!std::strcmp(e.extensionName, XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME)) enable2_ = true;
      if (!std::strcmp(e.extensionName, XR_KHR_VULKAN_ENABLE_EXTENSION_NAME)) enable1_ = true;
      if (!std::strcmp(e.extensionName, XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME)) depth_layer_ = true;
    }
    if (!enable2_ && !enable1_)
      throw std::runtime_error("the OpenXR runtime supports neither XR_KHR_vulkan_enable2 nor XR_KHR_vulkan_enable");
    std::vector<const char*> enabled = {enable2_ ? XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME
                                                 : XR_KHR_VULKAN_ENABLE_EXTENSION_NAME};
    if (depth_layer_) enabled.push_back(XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME);

    XrInstanceCreateInfo ci{XR_TYPE_INSTANCE_CREATE_INFO};
    std::strncpy(ci.applicationInfo.applicationName, "wifixr", XR_MAX_APPLICATION_NAME_SIZE - 1);
    std::strncpy(ci.applicationInfo.engineName, "wifixr", XR_MAX_ENGINE_NAME_SIZE - 1);
    ci.applicationInfo.applicationVersion = 1;
    ci.applicationInfo.apiVersion = XR_MAKE_VERSION(1, 0, 0);
    ci.enabledExtensionCount = static_cast<std::uint32_t>(enabled.size());
    ci.enabledExtensionNames = enabled.data();
    XR_CHECK(xrCreateInstance(&ci, &instance_));

    XrInstanceProperties props{XR_TYPE_INSTANCE_PROPERTIES};
    XR_CHECK(xrGetInstanceProperties(instance_, &props));
    report_.runtime_name = props.runtimeName;

    XrSystemGetInfo si{XR_TYPE_SYSTEM_GET_INFO};
    si.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
    XR_CHECK(xrGetSystem(instance_, &si, &system_));

    XR_CHECK(xrEnumerateViewConfigurationViews(instance_, system_, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 0, &n,
                                               nullptr));
    config_views_.assign(n, {XR_TYPE_VIEW_CONFIGURATION_VIEW});
    XR_CHECK(xrEnumerateViewConfigurationViews(instance_, system_, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, n, &n,
                                               config_views_.data()));
    if (options_.print_progress)
      std::cout << "OpenXR runtime: " << report_.runtime_name << ", " << n << " views of "
                << config_views_[0].recommendedImageRectWidth << "x" << config_views_[0].recommendedImageRectHeight
                << (enable2_ ? ", XR_KHR_vulkan_enable2" : ", XR_KHR_vulkan_enable") << "\n";
  }

  void create_vulkan() {
    vk_ = std::make_unique<VulkanHandles>();
    std::vector<const char*> layers;
    std::vector<std::string> ext_storage;
    std::vector<const char*> instance_exts;
    if (options_.validation) {
      if (!has_layer("VK_LAYER_KHRONOS_validation"))
        throw std::runtime_error("Vulkan validation requested but VK_LAYER_KHRONOS_validation is not installed");
      layers.push_back("VK_LAYER_KHRONOS_validation");
      instance_exts.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "wifixr";
    app.apiVersion = render::kRendererApiVersion;
    VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    ici.pApplicationInfo = &app;
    ici.enabledLayerCount = static_cast<std::uint32_t>(layers.size());
    ici.ppEnabledLayerNames = layers.data();

    render::RendererDeviceFeatures features;
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    qci.queueCount = 1;
    qci.pQueuePriorities = &priority;
    VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    dci.pNext = &features.features2;
    dci.queueCreateInfoCount = 1;
    dci.pQueueCreateInfos = &qci;

    auto pick_queue_family = [&] {
      std::uint32_t count = 0;
      vkGetPhysicalDeviceQueueFamilyProperties(vk_->physical, &count, nullptr);
      std::vector<VkQueueFamilyProperties> families(count);
      vkGetPhysicalDeviceQueueFamilyProperties(vk_->physical, &count, families.data());
      for (std::uint32_t i = 0; i < count; ++i)
        if (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) return i;
      throw std::runtime_error("the runtime's Vulkan device has no graphics queue");
    };

    if (enable2_) {
      auto get_reqs = xr_proc<PFN_xrGetVulkanGraphicsRequirements2KHR>(instance_, "xrGetVulkanGraphicsRequirements2KHR");
      auto create_instance = xr_proc<PFN_xrCreateVulkanInstanceKHR>(instance_, "xrCreateVulkanInstanceKHR");
      auto get_device = xr_proc<PFN_xrGetVulkanGraphicsDevice2KHR>(instance_, "xrGetVulkanGraphicsDevice2KHR");
      auto create_device = xr_proc<PFN_xrCreateVulkanDeviceKHR>(instance_, "xrCreateVulkanDeviceKHR");
      XrGraphicsRequirementsVulkan2KHR reqs{XR_TYPE_GRAPHICS_REQUIREMENTS_VULKAN2_KHR};
      XR_CHECK(get_reqs(instance_, system_, &reqs));
      check_api_version(reqs.minApiVersionSupported);
      ici.enabledExtensionCount = static_cast<std::uint32_t>(instance_exts.size());
      ici.ppEnabledExtensionNames = instance_exts.data();
      XrVulkanInstanceCreateInfoKHR xci{XR_TYPE_VULKAN_INSTANCE_CREATE_INFO_KHR};
      xci.systemId = system_;
      xci.pfnGetInstanceProcAddr = &vkGetInstanceProcAddr;
      xci.vulkanCreateInfo = &ici;
      VkResult vr = VK_SUCCESS;
      XR_CHECK(create_instance(instance_, &xci, &vk_->instance, &vr));
      if (vr != VK_SUCCESS) throw std::runtime_error("vkCreateInstance through the runtime: " + render::vk_result_name(vr));
      XrVulkanGraphicsDeviceGetInfoKHR gi{XR_TYPE_VULKAN_GRAPHICS_DEVICE_GET_INFO_KHR};
      gi.systemId = system_;
      gi.vulkanInstance = vk_->instance;
      XR_CHECK(get_device(instance_, &gi, &vk_->physical));
      vk_->queue_family = pick_queue_family();
      qci.queueFamilyIndex = vk_->queue_family;
      XrVulkanDeviceCreateInfoKHR xdi{XR_TYPE_VULKAN_DEVICE_CREATE_INFO_KHR};
      xdi.systemId = system_;
      xdi.pfnGetInstanceProcAddr = &vkGetInstanceProcAddr;
      xdi.vulkanPhysicalDevice = vk_->physical;
      xdi.vulkanCreateInfo = &dci;
      XR_CHECK(create_device(instance_, &xdi, &vk_->device, &vr));
      if (vr != VK_SUCCESS) throw std::runtime_error("vkCreateDevice through the runtime: " + render::vk_result_name(vr));
    } else {
      auto get_reqs = xr_proc<PFN_xrGetVulkanGraphicsRequirementsKHR>(instance_, "xrGetVulkanGraphicsRequirementsKHR");
      auto get_iexts = xr_proc<PFN_xrGetVulkanInstanceExtensionsKHR>(instance_, "xrGetVulkanInstanceExtensionsKHR");
      auto get_dexts = xr_proc<PFN_xrGetVulkanDeviceExtensionsKHR>(instance_, "xrGetVulkanDeviceExtensionsKHR");
      auto get_device = xr_proc<PFN_xrGetVulkanGraphicsDeviceKHR>(instance_, "xrGetVulkanGraphicsDeviceKHR");
      XrGraphicsRequirementsVulkanKHR reqs{XR_TYPE_GRAPHICS_REQUIREMENTS_VULKAN_KHR};
      XR_CHECK(get_reqs(instance_, system_, &reqs));
      check_api_version(reqs.minApiVersionSupported);
      auto read_list = [&](auto fn, auto... args) {
        std::uint32_t len = 0;
        XR_CHECK(fn(instance_, system_, args..., 0, &len, nullptr));
        std::string s(len, '\0');
        XR_CHECK(fn(instance_, system_, args..., len, &len, s.data()));
        return split_spaces(s.c_str());
      };
      for (auto& e : read_list(get_iexts)) ext_storage.push_back(e);
      for (auto& e : ext_storage) instance_exts.push_back(e.c_str());
      ici.enabledExtensionCount = static_cast<std::uint32_t>(instance_exts.size());
      ici.ppEnabledExtensionNames = instance_exts.data();
      VK_CHECK(vkCreateInstance(&ici, nullptr, &vk_->instance));
      XR_CHECK(get_device(instance_, system_, vk_->instance, &vk_->physical));
      auto device_exts = read_list(get_dexts);
      std::vector<const char*> dexts;
      for (auto& e : device_exts) dexts.push_back(e.c_str());
      dci.enabledExtensionCount = static_cast<std::uint32_t>(dexts.size());
      dci.ppEnabledExtensionNames = dexts.data();
      vk_->queue_family = pick_queue_family();
      qci.queueFamilyIndex = vk_->queue_family;
      VK_CHECK(vkCreateDevice(vk_->physical, &dci, nullptr, &vk_->device));
    }

    render::ContextOptions co;
    co.validation = options_.validation;
    auto adopted = render::VulkanContext::adopt(
        {vk_->instance, vk_->physical, vk_->device, vk_->queue_family, 0, render::kRendererApiVersion}, co);
    if (!adopted.ok()) throw std::runtime_error(adopted.error().message());
    ctx_ = std::move(adopted).value();
    if (options_.print_progress) std::cout << "Vulkan device: " << ctx_->properties().deviceName << "\n";
  }

  static void check_api_version(XrVersion min_supported) {
    const auto major = XR_VERSION_MAJOR(min_supported), minor = XR_VERSION_MINOR(min_supported);
    if (major > 1 || (major == 1 && minor > 3))
      throw std::runtime_error("the runtime needs Vulkan " + std::to_string(major) + "." + std::to_string(minor) +
                               "; wifixr renders with Vulkan 1.3");
  }

  void create_session() {
    XrGraphicsBindingVulkan2KHR binding{XR_TYPE_GRAPHICS_BINDING_VULKAN2_KHR};  // same layout as enable v1
    binding.instance = vk_->instance;
    binding.physicalDevice = vk_->physical;
    binding.device = vk_->device;
    binding.queueFamilyIndex = vk_->queue_family;
    binding.queueIndex = 0;
    XrSessionCreateInfo sci{XR_TYPE_SESSION_CREATE_INFO};
    sci.next = &binding;
    sci.systemId = system_;
    XR_CHECK(xrCreateSession(instance_, &sci, &session_));

    std::uint32_t n = 0;
    XR_CHECK(xrEnumerateReferenceSpaces(session_, 0, &n, nullptr));
    std::vector<XrReferenceSpaceType> spaces(n);
    XR_CHECK(xrEnumerateReferenceSpaces(session_, n, &n, spaces.data()));
    XrReferenceSpaceType type = XR_REFERENCE_SPACE_TYPE_LOCAL;
    for (auto s : spaces)
      if (s == XR_REFERENCE_SPACE_TYPE_STAGE) type = s;
    XrReferenceSpaceCreateInfo rci{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
    rci.referenceSpaceType = type;
    rci.poseInReferenceSpace.orientation.w = 1.0f;
    XR_CHECK(xrCreateReferenceSpace(session_, &rci, &app_space_));
    rci.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_VIEW;
    XR_CHECK(xrCreateReferenceSpace(session_, &rci, &view_space_));
    if (!locomotion_) {
      // LOCAL's origin is at the head, STAGE's on the floor: lift LOCAL to a standing eye height.
      StageFrame start;
      start.origin_enu_m = start_position_enu();
      if (type == XR_REFERENCE_SPACE_TYPE_LOCAL) start.origin_enu_m.z += 1.7f;
      const glm::vec3 centre = 0.5f * (scene_.buildings.bounds.min + scene_.buildings.bounds.max);
      locomotion_ = std::make_unique<Locomotion>(start, &buildings_, glm::vec3(centre.x, centre.y, 0.0f));
    }
    stage_ = locomotion_->stage();
    input_ = std::make_unique<XrInput>(instance_, session_);

    create_swapchains();
    renderer_ = std::make_unique<render::SceneRenderer>(*ctx_, scene_, color_format_, VK_FORMAT_D32_SFLOAT);
    render::VolumeOptions vo;
    vo.color_format = color_format_;
    auto vr = render::VolumeRenderer::create(*ctx_, volume_.layers, vo);
    if (!vr.ok()) throw std::runtime_error(vr.error().message());
    volume_renderer_ = std::move(vr).value();
    frames_ = std::make_unique<render::FrameRing>(*ctx_, 2);
    panel_ = std::make_unique<PanelController>(*ctx_, color_format_, VK_FORMAT_D32_SFLOAT, frames_->frames_in_flight(),
                                               volume_.layers, buildings_, scene_.frame, planner_.get());
    user_ptf_ = SceneUserPtf::create(scene_.manifest.user_ptf, default_ptf_values_file(),  // user PTF hook (issue 7)
                                     !options_.ptf_in_frame);
    if (user_ptf_) panel_->set_ptf_library(&user_ptf_->library());  // its "PTF files" tab
  }

  glm::vec3 start_position_enu() const {
    const glm::vec3 look(scene_.manifest.view.look_at_enu_m);
    return {look.x, look.y, 0.0f};
  }

  void create_swapchains() {
    std::uint32_t n = 0;
    XR_CHECK(xrEnumerateSwapchainFormats(session_, 0, &n, nullptr));
    std::vector<std::int64_t> formats(n);
    XR_CHECK(xrEnumerateSwapchainFormats(session_, n, &n, formats.data()));
    auto offered = [&](VkFormat f) { return std::find(formats.begin(), formats.end(), f) != formats.end(); };
    color_format_ = VK_FORMAT_UNDEFINED;
    for (VkFormat f : {VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_B8G8R8A8_SRGB})
      if (color_format_ == VK_FORMAT_UNDEFINED && offered(f)) color_format_ = f;
    if (color_format_ == VK_FORMAT_UNDEFINED) throw std::runtime_error("the runtime offers no sRGB RGBA/BGRA swapchain format");
    const bool depth_swapchain = offered(VK_FORMAT_D32_SFLOAT);

    const bool same_size = config_views_.size() == 2 &&
                           config_views_[0].recommendedImageRectWidth == config_views_[1].recommendedImageRectWidth &&
                           config_views_[0].recommendedImageRectHeight == config_views_[1].recommendedImageRectHeight;
    if (options_.stereo == StereoPath::multiview && !same_size)
      throw std::runtime_error("multiview stereo needs two views of one size; this runtime's views differ");
    const bool reliable = render::multiview_reliable(*ctx_);
    multiview_ = options_.stereo == StereoPath::multiview || (options_.stereo == StereoPath::automatic && same_size && reliable);
    report_.stereo_path = multiview_ ? "multiview" : "per-view";
    if (options_.print_progress) {
      std::cout << "Stereo: " << report_.stereo_path;
      if (!reliable) std::cout << (multiview_ ? " (this driver mis-renders clipped primitives in multiview passes)" : " (this driver's multiview is unreliable)");
      std::cout << "\n";
    }

    // Swapchains at the recommended size; the render scale picks the part drawn and submitted.
    // Multiview: one swapchain whose layer i is view i. Per view: one swapchain per view.
    const std::uint32_t swapchains = multiview_ ? 1 : static_cast<std::uint32_t>(config_views_.size());
    const std::uint32_t layers = multiview_ ? 2 : 1;
    for (std::uint32_t i = 0; i < swapchains; ++i) {
      const auto& cv = config_views_[i];
      const VkExtent2D extent{cv.recommendedImageRectWidth, cv.recommendedImageRectHeight};
      color_.push_back(make_swapchain(color_format_, extent,
                                      XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT | XR_SWAPCHAIN_USAGE_SAMPLED_BIT, layers));
      if (depth_swapchain) {
        depth_.push_back(make_swapchain(VK_FORMAT_D32_SFLOAT, extent,
                                        XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | XR_SWAPCHAIN_USAGE_SAMPLED_BIT,
                                        layers));
      } else {
        render::ImageDesc d;
        d.extent = extent;
        d.format = VK_FORMAT_D32_SFLOAT;
        d.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
        d.layers = layers;
        d.array_view = true;
        own_depth_.emplace_back(*ctx_, d);
      }
    }
    if (options_.print_progress) {
      std::cout << "Render size: " << render_size_text();
      if (options_.render_scale.automatic)
        std::cout << " (render scale auto: from " << budget_.scale() << ", floor " << budget_.options().floor
                  << ", held under the runtime's predicted display period)";
      else
        std::cout << " (render scale " << render_scale_ << ")";
      std::cout << std::endl;
    }
  }

  // "2x640x720 of 2x640x720": the rendered part of each view and its swapchain image.
  std::string render_size_text() const {
    std::ostringstream text;
    const auto full = color_.empty() ? VkExtent2D{0, 0} : color_[0].extent;
    const VkExtent2D part = scaled_extent(full, render_scale_);
    text << config_views_.size() << "x" << part.width << "x" << part.height << " of " << config_views_.size()
         << "x" << full.width << "x" << full.height;
    return text.str();
  }

  Swapchain make_swapchain(VkFormat format, VkExtent2D extent, XrSwapchainUsageFlags usage, std::uint32_t layers) {
    Swapchain sc;
    sc.format = format;
    sc.extent = extent;
    sc.layers = layers;
    XrSwapchainCreateInfo ci{XR_TYPE_SWAPCHAIN_CREATE_INFO};
    ci.usageFlags = usage;
    ci.format = format;
    ci.sampleCount = 1;
    ci.width = extent.width;
    ci.height = extent.height;
    ci.faceCount = 1;
    ci.arraySize = layers;
    ci.mipCount = 1;
    XR_CHECK(xrCreateSwapchain(session_, &ci, &sc.handle));
    std::uint32_t n = 0;
    XR_CHECK(xrEnumerateSwapchainImages(sc.handle, 0, &n, nullptr));
    std::vector<XrSwapchainImageVulkan2KHR> images(n, {XR_TYPE_SWAPCHAIN_IMAGE_VULKAN2_KHR});
    XR_CHECK(xrEnumerateSwapchainImages(sc.handle, n, &n, reinterpret_cast<XrSwapchainImageBaseHeader*>(images.data())));
    const bool is_depth = format == VK_FORMAT_D32_SFLOAT;
    for (auto& img : images) {
      sc.images.push_back(img.image);
      VkImageViewCreateInfo vci{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
      vci.image = img.image;
      vci.viewType = VK_IMAGE_VIEW_TYPE_2D_ARRAY;  // what render::RenderTargetRef expects
      vci.format = format;
      vci.subresourceRange = {VkImageAspectFlags(is_depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT), 0, 1,
                              0, layers};
      VkImageView view = VK_NULL_HANDLE;
      VK_CHECK(vkCreateImageView(ctx_->device(), &vci, nullptr, &view));
      sc.views.emplace_back(ctx_->device(), view, vkDestroyImageView);
    }
    return sc;
  }

  // Returns false when the loop should end.
  bool poll_events() {
    XrEventDataBuffer event{XR_TYPE_EVENT_DATA_BUFFER};
    while (XR_CHECK(xrPollEvent(instance_, &event)) == XR_SUCCESS) {
      switch (event.type) {
        case XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED: {
          const auto& e = *reinterpret_cast<XrEventDataSessionStateChanged*>(&event);
          state_ = e.state;
          report_.states.push_back(e.state);
          if (e.state == XR_SESSION_STATE_READY) {
            XrSessionBeginInfo bi{XR_TYPE_SESSION_BEGIN_INFO};
            bi.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
            XR_CHECK(xrBeginSession(session_, &bi));
            running_ = true;
          } else if (e.state == XR_SESSION_STATE_STOPPING) {
            // A session lost while stopping ends with LOSS_PENDING, the next event: not an error.
            if (const XrResult r = xrEndSession(session_); XR_FAILED(r) && r != XR_ERROR_SESSION_LOST)
              throw_xr_error(r, "xrEndSession(session_)", __FILE__, __LINE__);
            running_ = false;
          } else if (e.state == XR_SESSION_STATE_EXITING) {
            return false;
          } else if (e.state == XR_SESSION_STATE_LOSS_PENDING) {
            // The runtime lost the device (headset unplugged): rebuild the session from scratch,
            // a bounded number of times, so a runtime that keeps losing it cannot loop forever.
            // Lost once --frames were rendered: the run is done.
            if (options_.max_frames && report_.frames_rendered >= options_.max_frames) {
              destroy_session();
              running_ = false;
              return false;
            }
            if (report_.sessions_recreated >= options_.max_session_recreations)
              throw std::runtime_error("the OpenXR session was lost " +
                                       std::to_string(report_.sessions_recreated + 1) + " times (after " +
                                       std::to_string(report_.frames_rendered) +
                                       " rendered frames); giving up after " +
                                       std::to_string(options_.max_session_recreations) + " recreations");
            ++report_.sessions_recreated;
            if (options_.print_progress) std::cout << "OpenXR session lost; recreating it\n";
            destroy_session();
            running_ = false;
            create_session();
          }
          break;
        }
        case XR_TYPE_EVENT_DATA_INSTANCE_LOSS_PENDING:
          throw std::runtime_error("the OpenXR runtime is going away (instance loss pending)");
        default:
          break;
      }
      event = {XR_TYPE_EVENT_DATA_BUFFER};
    }
    return true;
  }

  void frame_loop() {
    bool exit_requested = false;
    while (poll_events()) {
      if (!running_) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        continue;
      }
      if (options_.max_frames && report_.frames_rendered >= options_.max_frames && !exit_requested) {
        XR_CHECK(xrRequestExitSession(session_));
        exit_requested = true;
      }
      render_frame();
    }
  }

  void render_frame() {
    XrFrameWaitInfo wi{XR_TYPE_FRAME_WAIT_INFO};
    XrFrameState fs{XR_TYPE_FRAME_STATE};
    XR_CHECK(xrWaitFrame(session_, &wi, &fs));
    const auto frame_start = std::chrono::steady_clock::now();
    XrFrameBeginInfo bi{XR_TYPE_FRAME_BEGIN_INFO};
    XR_CHECK(xrBeginFrame(session_, &bi));
    ++report_.frames_total;
    move_user(fs);

    std::vector<XrCompositionLayerProjectionView> proj_views;
    std::vector<XrCompositionLayerDepthInfoKHR> depth_infos;
    XrCompositionLayerProjection layer{XR_TYPE_COMPOSITION_LAYER_PROJECTION};
    std::vector<const XrCompositionLayerBaseHeader*> layers;

    if (fs.shouldRender) {
      XrViewLocateInfo li{XR_TYPE_VIEW_LOCATE_INFO};
      li.viewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
      li.displayTime = fs.predictedDisplayTime;
      li.space = app_space_;
      XrViewState vs{XR_TYPE_VIEW_STATE};
      std::uint32_t n = static_cast<std::uint32_t>(config_views_.size());
      std::vector<XrView> views(n, {XR_TYPE_VIEW});
      XR_CHECK(xrLocateViews(session_, &li, &vs, n, &n, views.data()));
      const bool tracked = (vs.viewStateFlags & XR_VIEW_STATE_POSITION_VALID_BIT) &&
                           (vs.viewStateFlags & XR_VIEW_STATE_ORIENTATION_VALID_BIT);
      if (tracked) {
        render_views(views, proj_views, depth_infos);
        layer.space = app_space_;
        layer.viewCount = static_cast<std::uint32_t>(proj_views.size());
        layer.views = proj_views.data();
        layers.push_back(reinterpret_cast<const XrCompositionLayerBaseHeader*>(&layer));
        ++report_.frames_rendered;
      }
    }
    XrFrameEndInfo ei{XR_TYPE_FRAME_END_INFO};
    ei.displayTime = fs.predictedDisplayTime;
    ei.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
    ei.layerCount = static_cast<std::uint32_t>(layers.size());
    ei.layers = layers.data();
    XR_CHECK(xrEndFrame(session_, &ei));
    const double frame_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_start).count();
    finish_frame_record(frame_ms, double(fs.predictedDisplayPeriod) * 1e-6,
                        fs.shouldRender && !layers.empty());
    if (report_.frames_rendered == 1 && report_.first_frame_ms < 0.0) {
      frames_->wait_all();  // once: the first frame's rendering has completed
      report_.first_frame_ms = ms_since_process_start();
      if (options_.print_progress)
        std::cout << "first frame rendered " << std::lround(report_.first_frame_ms) << " ms after process start"
                  << std::endl;
    }
    if (options_.print_progress && report_.frames_rendered && report_.frames_rendered % 100 == 0 && fs.shouldRender)
      std::cout << "frame " << report_.frames_rendered << " rss_kib " << resident_kib() << std::endl;
  }

  void move_user(const XrFrameState& fs) {
    InputFrame in = input_->poll(app_space_, view_space_, fs.predictedDisplayTime);
    panel_->filter_input(in);
    LocomotionInput li;
    li.dt_s = std::min(0.1f, float(fs.predictedDisplayPeriod) * 1e-9f);
    li.move = in.move;
    li.turn = in.turn;
    li.teleport_aiming = in.teleport && in.aim_valid[1];
    li.aim_origin_stage = in.aim_position[1];
    li.aim_direction_stage = in.aim_orientation[1] * glm::vec3(0.0f, 0.0f, -1.0f);
    li.tabletop_pressed = in.tabletop_pressed;
    li.reset_pressed = in.reset_pressed;
    if (in.head_valid) {
      li.head_stage = in.head_position;
      const glm::vec3 fwd = in.head_orientation * glm::vec3(0.0f, 0.0f, -1.0f);
      li.head_yaw_stage_rad = std::atan2(-fwd.x, -fwd.z);
    }
    locomotion_->update(li);
    stage_ = locomotion_->stage();
    panel_->update(in, stage_, li.dt_s, volume_.params);
    if (!options_.trace_path.empty()) {
      const glm::vec3 head = stage_.to_enu(XrVector3f{li.head_stage.x, li.head_stage.y, li.head_stage.z});
      char line[320];
      std::snprintf(line, sizeof line,
                    "{\"frame\":%llu,\"head_enu_m\":[%.4f,%.4f,%.4f],\"origin_enu_m\":[%.4f,%.4f,%.4f],"
                    "\"yaw_deg\":%.3f,\"scale\":%.3f,\"tabletop\":%s",
                    static_cast<unsigned long long>(report_.frames_total - 1), head.x, head.y, head.z,
                    stage_.origin_enu_m.x, stage_.origin_enu_m.y, stage_.origin_enu_m.z,
                    glm::degrees(stage_.yaw_rad), stage_.scale, locomotion_->tabletop() ? "true" : "false");
      trace_ += line;  // finish_frame_record closes the line once the frame has ended
      trace_open_ = true;
    }
  }

  // After xrEndFrame: the frame's time goes to the trace and, with `--render-scale auto`, to the
  // budget, whose new scale applies from the next frame.
  void finish_frame_record(double frame_ms, double period_ms, bool submitted) {
    if (trace_open_) {
      const VkExtent2D px =
          color_.empty() ? VkExtent2D{0, 0} : scaled_extent(color_[0].extent, render_scale_);
      char tail[160];
      std::snprintf(tail, sizeof tail,
                    ",\"rendered\":%s,\"frame_ms\":%.3f,\"period_ms\":%.3f,\"render_scale\":%.3f,\"render_"
                    "px\":[%u,%u]}\n",
                    submitted ? "true" : "false", frame_ms, period_ms, render_scale_, px.width, px.height);
      trace_ += tail;
      trace_open_ = false;
    }
    if (!options_.render_scale.automatic || !submitted) return;
    if (budget_.add_frame(frame_ms, period_ms)) {
      render_scale_ = budget_.scale();
      ++report_.render_scale_changes;
    }
    // Printed when it changed, at most once a second.
    const auto now = std::chrono::steady_clock::now();
    if (options_.print_progress && render_scale_ != printed_scale_ &&
        now - last_scale_print_ >= std::chrono::seconds(1)) {
      std::cout << "render scale " << render_scale_ << ": " << render_size_text() << " (median frame "
                << std::lround(budget_.last_decision_ms() * 10.0) / 10.0 << " ms, display period "
                << std::lround(period_ms * 10.0) / 10.0 << " ms)" << std::endl;
      printed_scale_ = render_scale_;
      last_scale_print_ = now;
    }
  }

  // The planner's frame boundary (after FrameRing::begin): a finished job's outcome is applied,
  // and an accepted what-if's layers are drawn from this frame's passes on.
  void take_planner_layers() {
    const double upload_ms =
        apply_planner_frame(*planner_, *frames_, *volume_renderer_, volume_.layers, volume_.params).upload_ms;
    if (planner_->outcomes() == planner_outcomes_) return;
    planner_outcomes_ = planner_->outcomes();
    if (!options_.print_progress) return;
    if (planner_->last_failed())
      std::cout << "planner refused: " << planner_->message() << std::endl;
    else
      std::cout << "planner: " << planner_->message() << " (what-if " << std::lround(planner_->last_update_ms())
                << " ms, volume layers recorded in " << std::lround(upload_ms) << " ms)" << std::endl;
  }

  void render_views(const std::vector<XrView>& views, std::vector<XrCompositionLayerProjectionView>& proj_views,
                    std::vector<XrCompositionLayerDepthInfoKHR>& depth_infos) {
    const std::size_t n = views.size();
    const std::size_t swapchains = color_.size();
    std::vector<std::uint32_t> color_index(swapchains), depth_index(swapchains);
    for (std::size_t s = 0; s < swapchains; ++s) {
      XrSwapchainImageWaitInfo wait{XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO};
      wait.timeout = XR_INFINITE_DURATION;
      XR_CHECK(xrAcquireSwapchainImage(color_[s].handle, nullptr, &color_index[s]));
      XR_CHECK(xrWaitSwapchainImage(color_[s].handle, &wait));
      if (!depth_.empty()) {
        XR_CHECK(xrAcquireSwapchainImage(depth_[s].handle, nullptr, &depth_index[s]));
        XR_CHECK(xrWaitSwapchainImage(depth_[s].handle, &wait));
      }
    }

    std::vector<render::View> eye_views;
    for (const auto& v : views) {
      const render::Fov fov{v.fov.angleLeft, v.fov.angleRight, v.fov.angleUp, v.fov.angleDown};
      eye_views.push_back(render::make_view(stage_.to_enu(v.pose.position), stage_.to_enu(v.pose.orientation), fov,
                                            kNearM * stage_.scale));
    }
    auto& frame = frames_->begin();
    take_planner_layers();
    panel_->record_atlas(*frames_);
    if (user_ptf_) user_ptf_->before_frame(*frames_, *volume_renderer_, volume_.params);  // user PTF hook (issue 7)
    for (std::size_t s = 0; s < swapchains; ++s) {
      render::RenderTargetRef target;
      target.color = color_[s].images[color_index[s]];
      target.color_view = color_[s].views[color_index[s]].get();
      target.color_format = color_format_;
      if (!depth_.empty()) {
        target.depth = depth_[s].images[depth_index[s]];
        target.depth_view = depth_[s].views[depth_index[s]].get();
      } else {
        target.depth = own_depth_[s].get();
        target.depth_view = own_depth_[s].view();
      }
      target.extent = scaled_extent(color_[s].extent, render_scale_);
      target.image_extent = color_[s].extent;
      target.layers = color_[s].layers;
      // Multiview: both eyes in one pass; per view: this swapchain's eye. Either way each eye's
      // volume rays and view-dependent PTF terms (silhouette, specular) start at its own eye.
      const std::span<const render::View> pass_views =
          multiview_ ? std::span<const render::View>(eye_views) : std::span<const render::View>(&eye_views[s], 1);
      renderer_->record(*frames_, pass_views, target);
      if (options_.volume) volume_renderer_->record(*frames_, pass_views, target, volume_.params);
      panel_->record(*frames_, pass_views, target);  // panel, pointer beam, probe label
      if (!depth_.empty()) {
        // OpenXR hands depth swapchain images back in DEPTH_STENCIL_ATTACHMENT_OPTIMAL.
        render::transition_image(frame.cmd, target.depth, VK_IMAGE_ASPECT_DEPTH_BIT,
                                 VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                                 VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                                 VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                                 VK_ACCESS_2_MEMORY_READ_BIT, 1, target.layers);
      }
    }
    frames_->submit();
    for (std::size_t s = 0; s < swapchains; ++s) {
      XrSwapchainImageReleaseInfo ri{XR_TYPE_SWAPCHAIN_IMAGE_RELEASE_INFO};
      XR_CHECK(xrReleaseSwapchainImage(color_[s].handle, &ri));
      if (!depth_.empty()) XR_CHECK(xrReleaseSwapchainImage(depth_[s].handle, &ri));
    }

    proj_views.assign(n, {XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW});
    depth_infos.assign(n, {XR_TYPE_COMPOSITION_LAYER_DEPTH_INFO_KHR});
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t s = multiview_ ? 0 : i;
      const auto layer = static_cast<std::uint32_t>(multiview_ ? i : 0);
      auto& pv = proj_views[i];
      pv.pose = views[i].pose;
      pv.fov = views[i].fov;
      pv.subImage.swapchain = color_[s].handle;
      pv.subImage.imageArrayIndex = layer;
      // The part the passes drew (the render area from the top-left corner), not the whole image.
      const VkExtent2D drawn = scaled_extent(color_[s].extent, render_scale_);
      pv.subImage.imageRect = {{0, 0}, {std::int32_t(drawn.width), std::int32_t(drawn.height)}};
      if (depth_layer_ && !depth_.empty()) {
        auto& di = depth_infos[i];
        di.subImage.swapchain = depth_[s].handle;
        di.subImage.imageArrayIndex = layer;
        di.subImage.imageRect = pv.subImage.imageRect;
        di.minDepth = 0.0f;
        di.maxDepth = 1.0f;
        // Reversed Z, infinite far plane: depth 0 is infinitely far, depth 1 is the near plane.
        di.nearZ = std::numeric_limits<float>::infinity();
        di.farZ = kNearM * stage_.scale;
        pv.next = &di;
      }
    }
  }

  void destroy_session() {
    if (ctx_) vkDeviceWaitIdle(ctx_->device());
    panel_.reset();
    user_ptf_.reset();
    frames_.reset();
    volume_renderer_.reset();
    renderer_.reset();
    input_.reset();
    own_depth_.clear();
    for (auto* list : {&color_, &depth_})
      for (auto& sc : *list) {
        sc.views.clear();
        if (sc.handle) xrDestroySwapchain(sc.handle);
      }
    color_.clear();
    depth_.clear();
    if (app_space_) xrDestroySpace(app_space_);
    if (view_space_) xrDestroySpace(view_space_);
    app_space_ = view_space_ = XR_NULL_HANDLE;
    if (session_) xrDestroySession(session_);
    session_ = XR_NULL_HANDLE;
  }

  void destroy_all() {
    destroy_session();
    ctx_.reset();
    vk_.reset();
    if (instance_) xrDestroyInstance(instance_);
    instance_ = XR_NULL_HANDLE;
  }

  const assets::Scene& scene_;
  XrRunOptions options_;
  XrRunReport report_;
  XrInstance instance_ = XR_NULL_HANDLE;
  XrSystemId system_ = XR_NULL_SYSTEM_ID;
  bool enable2_ = false, enable1_ = false, depth_layer_ = false;
  std::vector<XrViewConfigurationView> config_views_;
  std::unique_ptr<VulkanHandles> vk_;
  std::unique_ptr<render::VulkanContext> ctx_;
  XrSession session_ = XR_NULL_HANDLE;
  XrSpace app_space_ = XR_NULL_HANDLE;
  XrSpace view_space_ = XR_NULL_HANDLE;
  assets::HeightField buildings_;
  std::unique_ptr<Locomotion> locomotion_;
  std::unique_ptr<XrInput> input_;
  std::string trace_;
  bool trace_open_ = false;    ///< trace_'s last line waits for the frame's time
  FrameBudget budget_;         ///< `--render-scale auto`
  float render_scale_ = 1.0f;  ///< the scale frames are drawn at now
  float printed_scale_ = 1.0f;
  std::chrono::steady_clock::time_point last_scale_print_{};
  XrSessionState state_ = XR_SESSION_STATE_UNKNOWN;
  bool running_ = false;
  bool multiview_ = false;
  VkFormat color_format_ = VK_FORMAT_UNDEFINED;
  std::vector<Swapchain> color_, depth_;
  std::vector<render::Image> own_depth_;
  std::unique_ptr<render::SceneRenderer> renderer_;
  SceneVolume volume_;
  std::unique_ptr<render::VolumeRenderer> volume_renderer_;
  std::unique_ptr<render::FrameRing> frames_;
  std::unique_ptr<PlannerSession> planner_;  ///< lives across session re-creation
  std::uint64_t planner_outcomes_ = 0;
  std::unique_ptr<PanelController> panel_;
  std::unique_ptr<SceneUserPtf> user_ptf_;  ///< user PTF hook (issue 7): null unless the scene names one
  StageFrame stage_;
};

}  // namespace

Result<XrRunReport> run_xr_walkthrough(const assets::Scene& scene, const XrRunOptions& options) {
  try {
    Walkthrough w(scene, options);
    return w.run();
  } catch (const XrError& e) {
    if (e.result() == XR_ERROR_RUNTIME_UNAVAILABLE || e.result() == XR_ERROR_RUNTIME_FAILURE)
      return fail("openxr", std::string(e.what()) +
                                "\n  No OpenXR runtime is active. Run with --simulator to use the bundled simulator, or "
                                "install a headset runtime (e.g. Monado) and make it the active runtime.");
    return fail("openxr", e.what());
  } catch (const render::VulkanError& e) {
    return fail("vulkan", e.what());
  } catch (const std::exception& e) {
    return fail("openxr", e.what());
  }
}

}  // namespace wifixr::app
