// @brief The runtime's only exported symbol (loader negotiation) and its xrGetInstanceProcAddr.
#include <cstring>
#include <string_view>
#include <unordered_map>

#include "api.hpp"
#include "api_util.hpp"
#include "loader_negotiation.hpp"

namespace wifixr::sim {
namespace {

struct ProcEntry {
  PFN_xrVoidFunction fn;
  const char* extension;  ///< nullptr: core
};

const std::unordered_map<std::string_view, ProcEntry>& proc_table() {
  static const std::unordered_map<std::string_view, ProcEntry> table = [] {
    std::unordered_map<std::string_view, ProcEntry> t;
#define SIM_ADD(name, ext) t.emplace(#name, ProcEntry{reinterpret_cast<PFN_xrVoidFunction>(&name), ext});
#define SIM_ADD_CORE(name) SIM_ADD(name, nullptr)
#define SIM_ADD_VK1(name) SIM_ADD(name, XR_KHR_VULKAN_ENABLE_EXTENSION_NAME)
#define SIM_ADD_VK2(name) SIM_ADD(name, XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME)
#define SIM_ADD_TS(name) SIM_ADD(name, XR_KHR_CONVERT_TIMESPEC_TIME_EXTENSION_NAME)
    SIM_CORE_FUNCTIONS(SIM_ADD_CORE)
    SIM_VULKAN_ENABLE_FUNCTIONS(SIM_ADD_VK1)
    SIM_VULKAN_ENABLE2_FUNCTIONS(SIM_ADD_VK2)
    SIM_TIMESPEC_FUNCTIONS(SIM_ADD_TS)
    return t;
  }();
  return table;
}

}  // namespace

XrResult xrGetInstanceProcAddr(XrInstance instance, const char* name, PFN_xrVoidFunction* function) {
  return SIM_GUARD("xrGetInstanceProcAddr") {
    if (!name || !function) return XR_ERROR_VALIDATION_FAILURE;
    *function = nullptr;
    std::string_view n(name);
    const bool pre_instance = n == "xrEnumerateInstanceExtensionProperties" ||
                              n == "xrEnumerateApiLayerProperties" || n == "xrCreateInstance";
    Instance* inst = get_instance(instance);
    if (instance == XR_NULL_HANDLE) {
      if (!pre_instance && n != "xrGetInstanceProcAddr") return XR_ERROR_HANDLE_INVALID;
    } else if (!inst) {
      return XR_ERROR_HANDLE_INVALID;
    }
    auto it = proc_table().find(n);
    if (it == proc_table().end()) return XR_ERROR_FUNCTION_UNSUPPORTED;
    if (it->second.extension && (!inst || !inst->has(it->second.extension)))
      return XR_ERROR_FUNCTION_UNSUPPORTED;
    *function = it->second.fn;
    return XR_SUCCESS;
  }
  SIM_END;
}

}  // namespace wifixr::sim

extern "C" __attribute__((visibility("default"))) XrResult xrNegotiateLoaderRuntimeInterface(
    const wifixr::sim::XrNegotiateLoaderInfo* loader_info, wifixr::sim::XrNegotiateRuntimeRequest* request) {
  using namespace wifixr::sim;
  if (!loader_info || !request || loader_info->structType != XR_LOADER_INTERFACE_STRUCT_LOADER_INFO ||
      loader_info->structVersion != kLoaderInfoStructVersion ||
      loader_info->structSize != sizeof(XrNegotiateLoaderInfo) ||
      request->structType != XR_LOADER_INTERFACE_STRUCT_RUNTIME_REQUEST ||
      request->structVersion != kRuntimeInfoStructVersion ||
      request->structSize != sizeof(XrNegotiateRuntimeRequest))
    return XR_ERROR_INITIALIZATION_FAILED;
  if (loader_info->minInterfaceVersion > kLoaderRuntimeInterfaceVersion ||
      loader_info->maxInterfaceVersion < kLoaderRuntimeInterfaceVersion)
    return XR_ERROR_INITIALIZATION_FAILED;
  // We implement OpenXR 1.0; the loader's range must include some 1.0.x.
  const XrVersion ours = XR_CURRENT_API_VERSION;
  if (XR_VERSION_MAJOR(loader_info->minApiVersion) > 1 || XR_VERSION_MAJOR(loader_info->maxApiVersion) < 1)
    return XR_ERROR_INITIALIZATION_FAILED;
  request->runtimeInterfaceVersion = kLoaderRuntimeInterfaceVersion;
  request->runtimeApiVersion = ours;
  request->getInstanceProcAddr = &wifixr::sim::xrGetInstanceProcAddr;
  return XR_SUCCESS;
}
