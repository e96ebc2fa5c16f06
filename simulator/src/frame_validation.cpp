/// @brief validate_frame_layers: projection and quad layer checks.
#include "frame_validation.hpp"

#include "pose_math.hpp"

namespace wifixr::sim {
namespace {

XrResult check_sub_image(const XrSwapchainSubImage& si, Swapchain*& sc) {
  sc = lookup<Swapchain>(raw(si.swapchain), ObjType::kSwapchain);
  if (!sc) return XR_ERROR_HANDLE_INVALID;
  if (sc->last_released < 0) return XR_ERROR_LAYER_INVALID;
  const XrRect2Di& r = si.imageRect;
  if (r.offset.x < 0 || r.offset.y < 0 || r.extent.width <= 0 || r.extent.height <= 0 ||
      int64_t(r.offset.x) + r.extent.width > int64_t(sc->info.width) ||
      int64_t(r.offset.y) + r.extent.height > int64_t(sc->info.height))
    return XR_ERROR_SWAPCHAIN_RECT_INVALID;
  if (si.imageArrayIndex >= sc->info.arraySize) return XR_ERROR_VALIDATION_FAILURE;
  return XR_SUCCESS;
}

XrResult check_depth_infos(const XrCompositionLayerProjectionView& pv, bool depth_ext) {
  for (auto* n = static_cast<const XrBaseInStructure*>(pv.next); n; n = n->next) {
    if (n->type != XR_TYPE_COMPOSITION_LAYER_DEPTH_INFO_KHR) continue;
    if (!depth_ext) return XR_ERROR_VALIDATION_FAILURE;
    auto* d = reinterpret_cast<const XrCompositionLayerDepthInfoKHR*>(n);
    Swapchain* dsc = nullptr;
    if (XrResult r = check_sub_image(d->subImage, dsc); r != XR_SUCCESS) return r;
    if (!dsc->depth) return XR_ERROR_VALIDATION_FAILURE;
    if (d->minDepth < 0 || d->maxDepth > 1 || d->minDepth > d->maxDepth) return XR_ERROR_VALIDATION_FAILURE;
  }
  return XR_SUCCESS;
}

XrResult check_projection(const XrCompositionLayerProjection& p, bool depth_ext) {
  if (p.viewCount != 2 || !p.views) return XR_ERROR_VALIDATION_FAILURE;
  for (uint32_t v = 0; v < 2; ++v) {
    const XrCompositionLayerProjectionView& pv = p.views[v];
    if (pv.type != XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW) return XR_ERROR_VALIDATION_FAILURE;
    if (!quat_is_unit(pv.pose.orientation)) return XR_ERROR_POSE_INVALID;
    Swapchain* sc = nullptr;
    if (XrResult r = check_sub_image(pv.subImage, sc); r != XR_SUCCESS) return r;
    if (XrResult r = check_depth_infos(pv, depth_ext); r != XR_SUCCESS) return r;
  }
  return XR_SUCCESS;
}

XrResult check_quad(const XrCompositionLayerQuad& q) {
  if (!quat_is_unit(q.pose.orientation)) return XR_ERROR_POSE_INVALID;
  Swapchain* sc = nullptr;
  if (XrResult r = check_sub_image(q.subImage, sc); r != XR_SUCCESS) return r;
  if (q.eyeVisibility > XR_EYE_VISIBILITY_RIGHT) return XR_ERROR_VALIDATION_FAILURE;
  return XR_SUCCESS;
}

}  // namespace

XrResult validate_frame_layers(const Session& s, const XrFrameEndInfo& info) {
  const bool depth_ext = s.instance->has(XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME);
  for (uint32_t i = 0; i < info.layerCount; ++i) {
    const XrCompositionLayerBaseHeader* l = info.layers[i];
    if (!l) return XR_ERROR_LAYER_INVALID;
    if (!lookup<Space>(raw(l->space), ObjType::kSpace)) return XR_ERROR_HANDLE_INVALID;
    XrResult r = XR_ERROR_LAYER_INVALID;
    if (l->type == XR_TYPE_COMPOSITION_LAYER_PROJECTION)
      r = check_projection(*reinterpret_cast<const XrCompositionLayerProjection*>(l), depth_ext);
    else if (l->type == XR_TYPE_COMPOSITION_LAYER_QUAD)
      r = check_quad(*reinterpret_cast<const XrCompositionLayerQuad*>(l));
    if (r != XR_SUCCESS) return r;
  }
  return XR_SUCCESS;
}

}  // namespace wifixr::sim
