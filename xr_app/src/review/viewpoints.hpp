// @brief Saved viewpoints of the Review tab: where the user stood (the stage's pose on the
// campus, its scale and tabletop state), which networks were shown and every PTF parameter, so
// that "jump back" puts the review exactly where it was. Pure logic, no Vulkan (unit-tested).
//
// Persistence: a list opened on a file (the walkthrough: `viewpoints.json` in the scene folder)
// loads it and rewrites it atomically after every add or remove. The file:
//   {"format": "wifixr-viewpoints", "version": 1, "params_bytes": N, "viewpoints": [
//     {"origin_enu_m": [x, y, z], "yaw_rad": r, "scale": s,
//      "walking": null | {"origin_enu_m": [...], "yaw_rad": r, "scale": s},
//      "networks": ["alpha/ch6", ...], "params_hex": "..."}]}
// `params_hex` is the PtfParams std140 block as hex bytes (N of them): exact, but only for the
// build that wrote it; a file from a build with another PtfParams size, or one that does not
// parse, is reported (load_error) and never overwritten (nothing is saved to it this session).
//
// Frames: StageFrame (T_enu_stage: ENU metres, yaw about ENU +z, world units per stage metre).
// The head's own pose comes from tracking and is not saved: restoring the stage frame puts a head
// that stands where it stood at saving at the same ENU pose.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/result.hpp"
#include "ptf/ptf_params.hpp"
#include "ptf/wifi_layers.hpp"
#include "xr/stage_frame.hpp"

namespace wifixr::app {

struct Viewpoint {
  StageFrame stage;                   ///< the stage's pose and scale at saving
  std::optional<StageFrame> walking;  ///< set in tabletop mode: the walking frame it returns to
  ptf::PtfParams params;              ///< every PTF parameter, shown networks included
  std::vector<std::string> networks;  ///< names of the layers `params` was bound to, in order
};

/// The viewpoint of the current state (`walking`: Locomotion's walking frame while in tabletop mode).
Viewpoint make_viewpoint(const StageFrame& stage, const std::optional<StageFrame>& walking,
                         const ptf::PtfParams& params, const ptf::WifiLayers& layers);

/// The params to restore from `vp` over the `layers` drawn now: all of `vp.params` when the layers
/// are the same networks (by name, in order); otherwise (an A/B toggle or a what-if since) every
/// parameter but the per-network ones, which stay `current`'s (they belong to other layers).
ptf::PtfParams restored_params(const Viewpoint& vp, const ptf::PtfParams& current,
                               const ptf::WifiLayers& layers);

/// "E 12.0 N -30.5, heading 45°, 1:1, 2 of 3 networks" (heading: the stage's yaw, clockwise from
/// north; "tabletop 1:500" in tabletop mode).
std::string viewpoint_summary(const Viewpoint& vp);

/// The file's text for `list` (see the file comment).
std::string viewpoints_json(const std::vector<Viewpoint>& list);
/// Parses it; `name` names the file in messages ("NAME: viewpoint 2: params_hex: ...").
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
