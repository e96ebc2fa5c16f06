// @brief Saved viewpoints of the Review tab: where the user stood (the stage's pose on the
// campus, its scale and tabletop state), which networks were shown in which colours, and the PTF
// settings, so that "jump back" puts the review where it was. Pure logic, no Vulkan (unit-tested).
//
// Persistence: a list opened on a file (the walkthrough: `viewpoints.json` in the scene folder)
// loads it and rewrites it atomically after every add or remove. The file:
//   {"format": "wifixr-viewpoints", "version": 1, "viewpoints": [
//     {"origin_enu_m": [x, y, z], "yaw_rad": r, "scale": s,
//      "walking": null | {"origin_enu_m": [...], "yaw_rad": r, "scale": s},
//      "ptf": {"iso_dbm": -70, ...},            (ptf::settings_json: the scene manifest's keys)
//      "networks": [{"name": "alpha/ch6", "shown": true, "colour": [r, g, b]}, ...],
//      "channels_shown": mask, "colour_by_channel": false, "clip_plane_enu": [a, b, c, d]}]}
// Everything is by name and key, so a file outlives builds whose PtfParams differ. A file that
// does not parse is reported (load_error) and never overwritten (nothing is saved to it this
// session). What is not saved (the scene's mask, light, channel colours, user PTF values) stays as
// it is on a jump.
//
// Frames: StageFrame (T_enu_stage: ENU metres, yaw about ENU +z, world units per stage metre).
// The head's own pose comes from tracking and is not saved: restoring the stage frame puts a head
// that stands where it stood at saving at the same ENU pose.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/result.hpp"
#include "ptf/ptf_params.hpp"
#include "ptf/wifi_layers.hpp"
#include "xr/stage_frame.hpp"

namespace wifixr::app {

/// A network's look at saving, found again by its layer name.
struct ViewpointNetwork {
  std::string name;
  bool shown = true;
  glm::vec3 colour{1.0f};  ///< linear RGB (PtfNetwork::color)
};

struct Viewpoint {
  StageFrame stage;                        ///< the stage's pose and scale at saving
  std::optional<StageFrame> walking;       ///< set in tabletop mode: the walking frame it returns to
  std::string ptf_settings;                ///< ptf::settings_json of the params at saving
  std::vector<ViewpointNetwork> networks;  ///< every layer's network, in layer order
  std::uint32_t channels_shown = ~0u;      ///< PtfParams::channel_enable_mask
  bool colour_by_channel = false;
  glm::vec4 clip_plane_enu{0.0f};  ///< PtfParams::clip_plane_enu (all zero: no clip)
};

/// The viewpoint of the current state (`walking`: Locomotion's walking frame while in tabletop mode).
Viewpoint make_viewpoint(const StageFrame& stage, const std::optional<StageFrame>& walking,
                         const ptf::PtfParams& params, const ptf::WifiLayers& layers);

/// `current` with `vp`'s settings over it: the PTF settings, the channels and clip plane, and per
/// network of the `layers` drawn now the shown state and colour saved under its name (a network
/// the viewpoint does not name, after an A/B toggle or a what-if, keeps its current look).
/// Errors: a hand-edited `ptf` object that apply_settings_json refuses.
Result<ptf::PtfParams> restored_params(const Viewpoint& vp, const ptf::PtfParams& current,
                                       const ptf::WifiLayers& layers);

/// "E 12.0 N -30.5, heading 45°, 1:1, 2 of 3 networks" (heading: the stage's yaw, clockwise from
/// north; "tabletop 1:500" in tabletop mode).
std::string viewpoint_summary(const Viewpoint& vp);

/// The file's text for `list` (see the file comment).
std::string viewpoints_json(const std::vector<Viewpoint>& list);
/// Parses it; `name` names the file in messages ("NAME: viewpoint 2: networks: ...").
Result<std::vector<Viewpoint>> parse_viewpoints(const std::string& name, const std::string& text);

/// The file's name in a scene folder.
inline constexpr const char* kViewpointsFileName = "viewpoints.json";

class Viewpoints {
 public:
  /// A list kept in memory only.
  Viewpoints() = default;
  /// A list on `file`: loaded when it exists (a failure is load_error(), the list starts empty
  /// and the file is never written), saved after each change.
  static Viewpoints open(std::filesystem::path file);

  /// Appends `vp` (and saves). A failed save keeps the viewpoint in memory; save_error() says why.
  void add(Viewpoint vp);
  /// False (nothing changes) for an index out of range.
  bool remove(std::size_t index);
  [[nodiscard]] const std::vector<Viewpoint>& list() const { return list_; }
  [[nodiscard]] const std::optional<Error>& load_error() const { return load_error_; }
  [[nodiscard]] const std::optional<Error>& save_error() const { return save_error_; }
  [[nodiscard]] const std::optional<std::filesystem::path>& file() const { return file_; }

 private:
  void save();
  std::vector<Viewpoint> list_;
  std::optional<std::filesystem::path> file_;
  std::optional<Error> load_error_, save_error_;
};

}  // namespace wifixr::app
