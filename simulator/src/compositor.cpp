/// @brief The capture and window compositors, and the capture's JSON record.
#include "compositor.hpp"

#include <array>
#include <charconv>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <vector>

#include "api_util.hpp"
#include "window.hpp"

namespace wifixr::sim {
namespace {

using Json = nlohmann::ordered_json;  // the record keeps its fields in the documented order

// A float as the record has always written it: 9 significant digits (enough to read the same
// float back), not the 17 of the double it widens to.
double number(float v) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v, std::chars_format::general, 9).ptr;
  double value = 0.0;
  std::from_chars(text, end, value);
  return value;
}

Json pose_json(const XrPosef& p) {
  return {
      {"position_m", {number(p.position.x), number(p.position.y), number(p.position.z)}},
      {"orientation_xyzw",
       {number(p.orientation.x), number(p.orientation.y), number(p.orientation.z), number(p.orientation.w)}}};
}

Json fov_json(const XrFovf& f) {
  return {{"left", number(f.angleLeft)},
          {"right", number(f.angleRight)},
          {"up", number(f.angleUp)},
          {"down", number(f.angleDown)}};
}

Json rect_json(const XrRect2Di& r) {
  return {{"x", r.offset.x}, {"y", r.offset.y}, {"width", r.extent.width}, {"height", r.extent.height}};
}

// nearZ/farZ may be +infinity (reversed, infinite-far depth); JSON has no infinity, so it is
// written as the string "inf" ("-inf", "nan").
Json depth_z_json(float z) {
  if (std::isfinite(z)) return number(z);
  return std::isnan(z) ? "nan" : (z > 0 ? "inf" : "-inf");
}

const char* space_name(const Space& sp) {
  if (sp.is_action) return "action";
  switch (sp.ref_type) {
    case XR_REFERENCE_SPACE_TYPE_VIEW:
      return "view";
    case XR_REFERENCE_SPACE_TYPE_LOCAL:
      return "local";
    default:
      return "stage";
  }
}

Swapchain& swapchain_of(const XrSwapchainSubImage& si) {
  return *lookup<Swapchain>(raw(si.swapchain), ObjType::kSwapchain);  // validated before
}

const XrCompositionLayerProjection* first_projection(const XrFrameEndInfo& info) {
  for (uint32_t i = 0; i < info.layerCount; ++i)
    if (info.layers[i]->type == XR_TYPE_COMPOSITION_LAYER_PROJECTION)
      return reinterpret_cast<const XrCompositionLayerProjection*>(info.layers[i]);
  return nullptr;
}

template <typename Visit>
void for_each_depth_info(const XrCompositionLayerProjectionView& pv, Visit&& visit) {
  for (auto* n = static_cast<const XrBaseInStructure*>(pv.next); n; n = n->next)
    if (n->type == XR_TYPE_COMPOSITION_LAYER_DEPTH_INFO_KHR)
      visit(*reinterpret_cast<const XrCompositionLayerDepthInfoKHR*>(n));
}

class CaptureCompositor final : public Compositor {
 public:
  CaptureCompositor(CaptureWriter& writer, const SimConfig& config) : writer_(writer), config_(config) {}

  void compose(const SubmittedFrame& frame) override {
    if (!capture_this_frame(frame.index)) return;
    std::vector<CaptureCopy> copies;
    const Json record = frame_record(frame, copies);
    std::string error;
    if (!writer_.submit(std::move(copies), frame_file(frame.index, ".json"), record.dump() + "\n", error))
      print_error("xrEndFrame", "capture: " + error);
  }

 private:
  bool capture_this_frame(uint64_t frame) const {
    if (config_.capture_every > 0 && frame % config_.capture_every == 0) return true;
    for (uint64_t f : config_.capture_frames)
      if (f == frame) return true;
    return false;
  }

  std::string frame_file(uint64_t frame, const char* suffix) const {
    char name[64];
    std::snprintf(name, sizeof name, "frame_%06" PRIu64 "%s", frame, suffix);
    return config_.capture_dir + "/" + name;
  }

  // The PNG's path for the copy, and its name in the record (relative to the capture folder).
  std::string add_copy(std::vector<CaptureCopy>& copies, const CaptureCopy& copy, const char* suffix,
                       uint64_t frame) const {
    copies.push_back(copy);
    copies.back().file = frame_file(frame, suffix);
    return copies.back().file.substr(config_.capture_dir.size() + 1);
  }

  Json depth_json(const XrCompositionLayerDepthInfoKHR& d, bool capture_png, int eye, uint64_t frame,
                  std::vector<CaptureCopy>& copies) const {
    const Swapchain& dsc = swapchain_of(d.subImage);
    Json j = {{"min_depth", d.minDepth},         {"max_depth", d.maxDepth},
              {"near_z", depth_z_json(d.nearZ)}, {"far_z", depth_z_json(d.farZ)},
              {"format", dsc.info.format},       {"image_rect", rect_json(d.subImage.imageRect)}};
    if (capture_png && CaptureWriter::supports(dsc.format))
      j["png"] = add_copy(copies,
                          {dsc.images[size_t(dsc.last_released)].image,
                           dsc.format,
                           VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                           d.subImage.imageArrayIndex,
                           d.subImage.imageRect,
                           {}},
                          eye == 0 ? "_left_depth.png" : "_right_depth.png", frame);
    return j;
  }

  // `capture_png`: this is the first projection layer, whose images are written.
  Json projection_view_json(const XrCompositionLayerProjectionView& pv, int eye, bool capture_png,
                            uint64_t frame, std::vector<CaptureCopy>& copies) const {
    const Swapchain& sc = swapchain_of(pv.subImage);
    const auto image_index = uint32_t(sc.last_released);
    Json j = {{"eye", eye == 0 ? "left" : "right"},
              {"pose", pose_json(pv.pose)},
              {"fov_rad", fov_json(pv.fov)},
              {"swapchain",
               {{"format", sc.info.format},
                {"width", sc.info.width},
                {"height", sc.info.height},
                {"array_size", sc.info.arraySize}}},
              {"image_index", image_index},
              {"image_array_index", pv.subImage.imageArrayIndex},
              {"image_rect", rect_json(pv.subImage.imageRect)}};
    if (capture_png)
      j["png"] = add_copy(copies,
                          {sc.images[image_index].image,
                           sc.format,
                           VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                           pv.subImage.imageArrayIndex,
                           pv.subImage.imageRect,
                           {}},
                          eye == 0 ? "_left.png" : "_right.png", frame);
    for_each_depth_info(pv, [&](const XrCompositionLayerDepthInfoKHR& d) {
      j["depth"] = depth_json(d, capture_png, eye, frame, copies);
    });
    return j;
  }

  Json layer_json(const XrCompositionLayerBaseHeader& l, bool& first_projection, uint64_t frame,
                  std::vector<CaptureCopy>& copies) const {
    const Space& sp = *lookup<Space>(raw(l.space), ObjType::kSpace);
    Json j = {{"space", space_name(sp)}, {"layer_flags", l.layerFlags}};
    if (l.type == XR_TYPE_COMPOSITION_LAYER_PROJECTION) {
      auto& p = reinterpret_cast<const XrCompositionLayerProjection&>(l);
      j["type"] = "projection";
      Json views = Json::array();
      for (int v = 0; v < 2; ++v)
        views.push_back(projection_view_json(p.views[v], v, first_projection, frame, copies));
      j["views"] = std::move(views);
      first_projection = false;
    } else {
      auto& q = reinterpret_cast<const XrCompositionLayerQuad&>(l);
      static const char* visibility[] = {"both", "left", "right"};
      j["type"] = "quad";
      j["eye_visibility"] = visibility[q.eyeVisibility];
      j["pose"] = pose_json(q.pose);
      j["size_m"] = {number(q.size.width), number(q.size.height)};
      j["image_array_index"] = q.subImage.imageArrayIndex;
      j["image_rect"] = rect_json(q.subImage.imageRect);
    }
    return j;
  }

  Json frame_record(const SubmittedFrame& frame, std::vector<CaptureCopy>& copies) const {
    Json record = {{"frame", frame.index},
                   {"display_time_ns", frame.info->displayTime},
                   {"display_period_ns", frame.period_ns},
                   {"environment_blend_mode", "opaque"},
                   {"head_pose_stage", pose_json(frame.poses->head_pose_stage())},
                   {"runtime_eye_poses_stage",
                    {pose_json(frame.poses->eye_pose_stage(0)), pose_json(frame.poses->eye_pose_stage(1))}}};
    Json layers = Json::array();
    bool first = true;
    for (uint32_t i = 0; i < frame.info->layerCount; ++i)
      layers.push_back(layer_json(*frame.info->layers[i], first, frame.index, copies));
    record["layers"] = std::move(layers);
    return record;
  }

  CaptureWriter& writer_;
  const SimConfig& config_;
};

class WindowCompositor final : public Compositor {
 public:
  explicit WindowCompositor(DesktopWindow& window) : window_(window) {}

  void compose(const SubmittedFrame& frame) override {
    std::array<EyeImage, 2> eyes{};
    if (const XrCompositionLayerProjection* p = first_projection(*frame.info)) {
      for (int v = 0; v < 2; ++v) {
        const XrSwapchainSubImage& si = p->views[v].subImage;
        const Swapchain& sc = swapchain_of(si);
        eyes[v] = {sc.images[size_t(sc.last_released)].image,
                   sc.format,
                   si.imageArrayIndex,
                   si.imageRect.offset.x,
                   si.imageRect.offset.y,
                   si.imageRect.extent.width,
                   si.imageRect.extent.height};
      }
    }
    std::string error;
    if (!window_.present(eyes, frame.poses->head_pose_stage(), error))
      print_error("xrEndFrame", "window: " + error);
  }

 private:
  DesktopWindow& window_;
};

}  // namespace

XrPosef SessionPoses::head_pose_stage() const {
  return sim::head_pose_stage(s_);
}
XrPosef SessionPoses::eye_pose_stage(int eye) const {
  return sim::eye_pose_stage(s_, eye);
}

std::unique_ptr<Compositor> make_capture_compositor(CaptureWriter& writer, const SimConfig& config) {
  return std::make_unique<CaptureCompositor>(writer, config);
}

std::unique_ptr<Compositor> make_window_compositor(DesktopWindow& window) {
  return std::make_unique<WindowCompositor>(window);
}

}  // namespace wifixr::sim
