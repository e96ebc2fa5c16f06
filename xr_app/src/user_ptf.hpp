// @brief User PTFs for the app: one-shot compiles for the headless commands, and the scene's live
// PTF library for the walkthrough (compiler + library + per-frame swap).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "assets/scene/manifest.hpp"
#include "common/result.hpp"
#include "ptf/ptf_compiler.hpp"
#include "ptf/ptf_library.hpp"
#include "render/live_ptf.hpp"

namespace wifixr::app {

/// Where per-PTF parameter values persist: $WIFIXR_PTF_VALUES, else
/// $XDG_CONFIG_HOME/wifixr/ptf_values.json, else ~/.config/wifixr/ptf_values.json.
std::filesystem::path default_ptf_values_file();

/// Parses `name=value` assignments and a JSON object of values against `decls`; returns one
/// value per decl (defaults where not given). Errors name the parameter and reason.
Result<std::vector<ptf::ParamValue>> resolve_param_values(const ptf::PtfSource& source,
                                                          const std::string& params_json,
                                                          const std::vector<std::string>& assignments);

/// Compiles `file` for one headless render (disk cache on) and fills `params.user`.
Result<ptf::CompiledPtf> compile_for_render(const std::filesystem::path& file, const std::string& params_json,
                                            const std::vector<std::string>& assignments,
                                            ptf::PtfParams& params);

/// The walkthrough's live user PTF: built from the manifest's `user_ptf` entry. Its library
/// compiles in the background (PtfLibraryOptions::background) and its pipelines are built in the
/// background too (LivePtf's background_pipelines), so no frame waits for glslang or for a
/// pipeline build — except at the start: create() waits for the first compiles and the first
/// before_frame() for the first pipeline (nothing is drawn before them). Call before_frame() once per frame
/// before recording the volume (see render::LivePtf); the panel edits library() between frames
/// on the same thread.
class SceneUserPtf {
 public:
  /// Null when the scene names no user PTF.
  /// `background` false: compiles and pipeline builds happen inside before_frame() (frames wait).
  static std::unique_ptr<SceneUserPtf> create(const assets::UserPtfSettings& settings,
                                              std::filesystem::path values_file = default_ptf_values_file(),
                                              bool background = true);
  void before_frame(render::FrameRing& frames, render::VolumeRenderer& volume, ptf::PtfParams& params);
  /// The library the panel lists, selects and edits.
  [[nodiscard]] ptf::PtfLibrary& library() { return library_; }

 private:
  SceneUserPtf(const assets::UserPtfSettings& settings, std::filesystem::path values_file, bool background);
  ptf::PtfCompiler compiler_;
  ptf::PtfLibrary library_;
  render::LivePtf live_;
  std::string start_json_;  ///< the scene's starting values, applied once the PTF first compiles
  std::size_t logged_ = 0;  ///< library messages already printed
  bool started_ = false;    ///< the first before_frame() has run
  std::string printed_swap_error_;
};

}  // namespace wifixr::app
