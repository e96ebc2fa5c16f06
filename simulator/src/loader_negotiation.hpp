/// @brief The loader <-> runtime negotiation structures (OpenXR loader interface version 1).
///
/// Debian's libopenxr-dev 1.0.20 does not install loader_interfaces.h, so the runtime declares
/// the structures itself, laid out exactly as the Khronos loader passes them.
#pragma once

#include <openxr/openxr.h>

#include <cstddef>
#include <cstdint>

namespace wifixr::sim {

enum XrLoaderInterfaceStructs : int32_t {
  XR_LOADER_INTERFACE_STRUCT_UNINTIALIZED = 0,
  XR_LOADER_INTERFACE_STRUCT_LOADER_INFO = 1,
  XR_LOADER_INTERFACE_STRUCT_API_LAYER_REQUEST = 2,
  XR_LOADER_INTERFACE_STRUCT_RUNTIME_REQUEST = 3,
  XR_LOADER_INTERFACE_STRUCT_API_LAYER_CREATE_INFO = 4,
  XR_LOADER_INTERFACE_STRUCT_API_LAYER_NEXT_INFO = 5,
};

constexpr uint32_t kLoaderInfoStructVersion = 1;
constexpr uint32_t kRuntimeInfoStructVersion = 1;
constexpr uint32_t kLoaderRuntimeInterfaceVersion = 1;

/// Filled by the loader: the interface and API versions it can speak.
struct XrNegotiateLoaderInfo {
  XrLoaderInterfaceStructs structType;  ///< XR_LOADER_INTERFACE_STRUCT_LOADER_INFO
  uint32_t structVersion;               ///< kLoaderInfoStructVersion
  size_t structSize;                    ///< sizeof(XrNegotiateLoaderInfo)
  uint32_t minInterfaceVersion;
  uint32_t maxInterfaceVersion;
  XrVersion minApiVersion;
  XrVersion maxApiVersion;
};

/// Filled by the runtime: the chosen interface version, API version and its xrGetInstanceProcAddr.
struct XrNegotiateRuntimeRequest {
  XrLoaderInterfaceStructs structType;  ///< XR_LOADER_INTERFACE_STRUCT_RUNTIME_REQUEST
  uint32_t structVersion;               ///< kRuntimeInfoStructVersion
  size_t structSize;                    ///< sizeof(XrNegotiateRuntimeRequest)
  uint32_t runtimeInterfaceVersion;
  XrVersion runtimeApiVersion;
  PFN_xrGetInstanceProcAddr getInstanceProcAddr;
};

}  // namespace wifixr::sim
