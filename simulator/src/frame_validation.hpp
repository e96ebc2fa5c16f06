/// @brief xrEndFrame's layer validation: every submitted layer is checked before any is used.
#pragma once

#include "runtime.hpp"

namespace wifixr::sim {

/// XR_SUCCESS when every layer of `info` is one the compositors can use: a live space; a
/// projection layer with two views, unit orientations and sub-images inside released swapchain
/// images (depth infos only with XR_KHR_composition_layer_depth, on depth swapchains, depth
/// range within [0, 1]); a quad layer with a unit orientation, a valid sub-image and eye
/// visibility. Otherwise the spec's error for the first fault: XR_ERROR_LAYER_INVALID,
/// _HANDLE_INVALID, _POSE_INVALID, _SWAPCHAIN_RECT_INVALID or _VALIDATION_FAILURE.
/// The frame-level checks (blend mode, layer count, times) stay with xrEndFrame.
XrResult validate_frame_layers(const Session& s, const XrFrameEndInfo& info);

}  // namespace wifixr::sim
