// @brief App glue for user PTFs: parameter assignments, one-shot compile, the scene's live library.
#include "user_ptf.hpp"

#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>

#include "render/volume_renderer.hpp"

namespace wifixr::app {

std::filesystem::path default_ptf_values_file() {
  if (const char* e = std::getenv("WIFIXR_PTF_VALUES"); e && *e) return e;
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x)
    return std::filesystem::path(x) / "wifixr" / "ptf_values.json";
  if (const char* h = std::getenv("HOME"); h && *h)
    return std::filesystem::path(h) / ".config" / "wifixr" / "ptf_values.json";
  return {};
}

namespace {

const ptf::ParamDecl* find_decl(const ptf::PtfSource& source, const std::string& name) {
  for (const auto& d : source.params)
    if (d.name == name) return &d;
  return nullptr;
}

std::string declared_names(const ptf::PtfSource& source) {
  std::string names;
  for (const auto& d : source.params) names += (names.empty() ? "" : ", ") + d.name;
  return names.empty() ? "none" : names;
}

// JSON value as the text a user would type for `decl`.
Result<std::string> json_value_text(const ptf::ParamDecl& decl, const nlohmann::json& j) {
  if (j.is_boolean()) return std::string(j.get<bool>() ? "true" : "false");
  if (j.is_number()) return j.dump();
  if (j.is_array() && j.size() == 3) return "(" + j[0].dump() + ", " + j[1].dump() + ", " + j[2].dump() + ")";
  return fail(decl.name, "expected a number, true/false or [r, g, b], got " + j.dump());
}

ptf::PtfLibraryOptions library_options(bool background) {
  ptf::PtfLibraryOptions o;
  o.background = background;
  return o;
}

}  // namespace

Result<std::vector<ptf::ParamValue>> resolve_param_values(const ptf::PtfSource& source,
                                                          const std::string& params_json,
                                                          const std::vector<std::string>& assignments) {
  std::vector<ptf::ParamValue> values;
  for (const auto& d : source.params) values.push_back(d.default_value);
  const auto set = [&](const std::string& name, const std::string& text, const std::string& where) -> Status {
    const ptf::ParamDecl* d = find_decl(source, name);
    if (!d)
      return fail(where,
                  "the PTF has no parameter `" + name + "` (it declares " + declared_names(source) + ")");
    auto v = ptf::parse_param_value(*d, text);
    if (!v.ok()) return fail(where, v.error().reason);
    values[std::size_t(d - source.params.data())] = *v;
    return Ok{};
  };
  const auto j = nlohmann::json::parse(params_json.empty() ? "{}" : params_json, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return fail("user_ptf.params", "not a JSON object");
  for (auto it = j.begin(); it != j.end(); ++it) {
    const ptf::ParamDecl* d = find_decl(source, it.key());
    auto text = d ? json_value_text(*d, *it) : Result<std::string>(std::string());
    if (!text.ok()) return fail("user_ptf.params." + it.key(), text.error().reason);
    WIFIXR_TRY(set(it.key(), *text, "user_ptf.params." + it.key()));
  }
  for (const auto& a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0)
      return fail("--ptf-param", "expected NAME=VALUE, got `" + a + "`");
    WIFIXR_TRY(set(a.substr(0, eq), a.substr(eq + 1), "--ptf-param"));
  }
  return values;
}

Result<ptf::CompiledPtf> compile_for_render(const std::filesystem::path& file, const std::string& params_json,
                                            const std::vector<std::string>& assignments,
                                            ptf::PtfParams& params) {
  WIFIXR_TRY_ASSIGN(const auto source, ptf::load_ptf_source(file.string()));
  WIFIXR_TRY_ASSIGN(const auto values, resolve_param_values(source, params_json, assignments));
  ptf::PtfCompiler compiler(render::volume_ptf_host());
  WIFIXR_TRY_ASSIGN(auto compiled, compiler.compile(source));
  ptf::write_user_params(params, compiled.source.params, values);
  return compiled;
}

std::unique_ptr<SceneUserPtf> SceneUserPtf::create(const assets::UserPtfSettings& settings,
                                                   std::filesystem::path values_file, bool background) {
  if (!settings.file && !settings.folder) return nullptr;
  return std::unique_ptr<SceneUserPtf>(new SceneUserPtf(settings, std::move(values_file), background));
}

SceneUserPtf::SceneUserPtf(const assets::UserPtfSettings& settings, std::filesystem::path values_file,
                           bool background)
    : compiler_(render::volume_ptf_host()),
      library_(compiler_, std::move(values_file), library_options(background)),
      live_(library_, 15, /*background_pipelines=*/background),
      start_json_(settings.params_json) {
  if (settings.file) library_.add_file(*settings.file);
  if (settings.folder) library_.add_folder(*settings.folder);
  // Before the first frame nothing is drawn yet, so the session's start waits for the first
  // compiles (milliseconds from the disk cache); later edits compile while frames go on.
  library_.poll();
  library_.wait_for_compiles();
}

void SceneUserPtf::before_frame(render::FrameRing& frames, render::VolumeRenderer& volume,
                                ptf::PtfParams& params) {
  if (!started_) {  // the first frame draws the scene's PTF: wait for its pipeline once
    started_ = true;
    live_.before_frame(frames, volume, params);
    live_.wait_for_pipeline();
  }
  live_.before_frame(frames, volume, params);
  const auto* e = library_.current();
  if (!start_json_.empty() && e && e->good) {
    const auto j = nlohmann::json::parse(start_json_, nullptr, false);
    for (auto it = j.begin(); j.is_object() && it != j.end(); ++it) {
      const ptf::ParamDecl* d = find_decl(e->good->source, it.key());
      auto text = d ? json_value_text(*d, *it) : Result<std::string>(fail(it.key(), "no such parameter"));
      Status s = text.ok() ? library_.set_value_text(it.key(), *text) : Status(text.error());
      if (!s.ok()) std::cerr << "wifixr: user_ptf.params." << it.key() << ": " << s.error().reason << "\n";
    }
    start_json_.clear();
    library_.write_params(params);
  }
  for (; logged_ < library_.messages().size(); ++logged_)
    std::cout << "PTF " << library_.messages()[logged_] << "\n";
  if (live_.swap_error() != printed_swap_error_) {
    printed_swap_error_ = live_.swap_error();
    if (!printed_swap_error_.empty()) std::cerr << "wifixr: " << printed_swap_error_ << "\n";
  }
}

}  // namespace wifixr::app
