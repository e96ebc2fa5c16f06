// @brief Scene manifest: strict JSON reader (every field checked by path) and writer.
#include "assets/scene/manifest.hpp"

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>

#include "common/atomic_file.hpp"
#include "common/json_guard.hpp"
#include "common/read_file.hpp"
#include "json_text.hpp"

namespace wifixr::assets {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kFormat = "wifixr-scene";
constexpr int kVersion = 1;

std::string type_name(const json& j) {
  if (j.is_number()) return "number";
  if (j.is_boolean()) return "boolean";
  return j.type_name();
}

std::string join(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

/// Reads fields by path and keeps the first error; later reads after an error are no-ops.
class FieldReader {
 public:
  explicit FieldReader(fs::path file) : file_(std::move(file)), dir_(file_.parent_path()) {}

  [[nodiscard]] bool failed() const { return error_.has_value(); }
  [[nodiscard]] const Error& error() const { return *error_; }

  void fail_at(const std::string& field, const std::string& reason) {
    if (!error_) error_ = Error{file_.string() + ": " + field, reason};
  }

  /// The member `key` of `obj`, or nullptr when absent (an error too when `required`). A JSON
  /// null counts as absent.
  const json* member(const json& obj, const std::string& parent, const std::string& key, bool required) {
    if (failed()) return nullptr;
    auto it = obj.find(key);
    if (it == obj.end() || it->is_null()) {
      if (required) fail_at(join(parent, key), "required field missing");
      return nullptr;
    }
    return &*it;
  }

  const json* object(const json& obj, const std::string& parent, const std::string& key, bool required,
                     std::initializer_list<const char*> allowed_keys) {
    const json* j = member(obj, parent, key, required);
    if (!j) return nullptr;
    const std::string path = join(parent, key);
    if (!j->is_object()) {
      fail_at(path, "expected an object, got " + type_name(*j));
      return nullptr;
    }
    check_keys(*j, path, allowed_keys);
    return failed() ? nullptr : j;
  }

  void check_keys(const json& obj, const std::string& path, std::initializer_list<const char*> allowed_keys) {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      bool known = false;
      for (const char* k : allowed_keys) known = known || it.key() == k;
      if (!known) {
        fail_at(join(path, it.key()), "unknown field (misspelt? see docs/SCENE_FORMAT.md)");
        return;
      }
    }
  }

  std::optional<double> number(const json& obj, const std::string& parent, const std::string& key,
                               bool required, double lo, double hi) {
    const json* j = member(obj, parent, key, required);
    if (!j) return std::nullopt;
    const std::string path = join(parent, key);
    if (!j->is_number()) {
      fail_at(path, "expected a number, got " + type_name(*j));
      return std::nullopt;
    }
    const double v = j->get<double>();
    if (!std::isfinite(v) || v < lo || v > hi) {
      fail_at(path,
              "value " + j->dump() + " out of range [" + short_number(lo) + ", " + short_number(hi) + "]");
      return std::nullopt;
    }
    return v;
  }

  std::optional<std::string> string(const json& obj, const std::string& parent, const std::string& key,
                                    bool required, bool allow_empty = false) {
    const json* j = member(obj, parent, key, required);
    if (!j) return std::nullopt;
    const std::string path = join(parent, key);
    if (!j->is_string()) {
      fail_at(path, "expected a string, got " + type_name(*j));
      return std::nullopt;
    }
    std::string s = j->get<std::string>();
    if (s.empty() && !allow_empty) {
      fail_at(path, "must not be empty");
      return std::nullopt;
    }
    return s;
  }

  /// A file path relative to the manifest's folder (absolute paths are kept as they are).
  std::optional<fs::path> file(const json& obj, const std::string& parent, const std::string& key,
                               bool required) {
    auto s = string(obj, parent, key, required);
    if (!s) return std::nullopt;
    return resolve(*s);
  }

  fs::path resolve(const std::string& s) const { return (dir_ / fs::path(s)).lexically_normal(); }

  std::optional<glm::dvec3> vec3(const json& obj, const std::string& parent, const std::string& key,
                                 bool required) {
    const json* j = member(obj, parent, key, required);
    if (!j) return std::nullopt;
    const std::string path = join(parent, key);
    if (!j->is_array() || j->size() != 3) {
      fail_at(path, "expected an array of 3 numbers, got " +
                        (j->is_array() ? "an array of " + std::to_string(j->size()) : type_name(*j)));
      return std::nullopt;
    }
    glm::dvec3 v;
    for (int i = 0; i < 3; ++i) {
      const json& e = (*j)[std::size_t(i)];
      if (!e.is_number()) {
        fail_at(path + "[" + std::to_string(i) + "]", "expected a number, got " + type_name(e));
        return std::nullopt;
      }
      v[i] = e.get<double>();
      if (!std::isfinite(v[i])) {
        fail_at(path + "[" + std::to_string(i) + "]", "not a finite number");
        return std::nullopt;
      }
    }
    return v;
  }

 private:
  static std::string short_number(double v) {
    std::string s = json(v).dump();
    if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.resize(s.size() - 2);
    return s;
  }

  fs::path file_;
  fs::path dir_;
  std::optional<Error> error_;
};

}  // namespace

namespace {

void read_format_and_name(FieldReader& r, const json& root, const fs::path& path, SceneManifest& m) {
  if (auto f = r.string(root, "", "format", true); f && *f != kFormat) {
    r.fail_at("format", "expected \"" + std::string(kFormat) + "\", got \"" + *f + "\"");
  }
  if (const json* v = r.member(root, "", "version", true)) {
    if (!v->is_number_integer()) {
      r.fail_at("version", "expected an integer, got " + type_name(*v));
    } else if (v->get<long long>() != kVersion) {
      r.fail_at("version", "unsupported version " + v->dump() + " (this build reads version 1)");
    }
  }
  if (auto n = r.string(root, "", "name", false, true)) {
    m.name = *n;
  } else {
    m.name = path.parent_path().filename().string();
  }
}

void read_origin(FieldReader& r, const json& root, SceneManifest& m) {
  if (const json* o = r.object(root, "", "origin", true, {"lat_deg", "lon_deg", "height_m"})) {
    if (auto v = r.number(*o, "origin", "lat_deg", true, -90.0, 90.0)) m.origin.lat_deg = *v;
    if (auto v = r.number(*o, "origin", "lon_deg", true, -180.0, 180.0)) m.origin.lon_deg = *v;
    if (auto v = r.number(*o, "origin", "height_m", true, -11000.0, 9000.0)) m.origin.height_m = *v;
  }
}

void read_map(FieldReader& r, const json& root, SceneManifest& m) {
  const json* mp = r.object(root, "", "map", true, {"image", "bounds"});
  if (!mp) return;
  if (auto f = r.file(*mp, "map", "image", true)) m.map_image = *f;
  const json* bd = r.object(*mp, "map", "bounds", true, {"south_deg", "west_deg", "north_deg", "east_deg"});
  if (!bd) return;
  const std::string p = "map.bounds";
  if (auto v = r.number(*bd, p, "south_deg", true, -90.0, 90.0)) m.map_bounds.south_deg = *v;
  if (auto v = r.number(*bd, p, "west_deg", true, -180.0, 180.0)) m.map_bounds.west_deg = *v;
  if (auto v = r.number(*bd, p, "north_deg", true, -90.0, 90.0)) m.map_bounds.north_deg = *v;
  if (auto v = r.number(*bd, p, "east_deg", true, -180.0, 180.0)) m.map_bounds.east_deg = *v;
  if (!r.failed() && m.map_bounds.north_deg <= m.map_bounds.south_deg) {
    r.fail_at("map.bounds.north_deg", "must be greater than south_deg");
  }
  if (!r.failed() && m.map_bounds.east_deg <= m.map_bounds.west_deg) {
    r.fail_at("map.bounds.east_deg",
              "must be greater than west_deg (maps across the antimeridian are not supported)");
  }
}

void read_trees(FieldReader& r, const json& root, SceneManifest& m) {
  const json* t = r.object(root, "", "trees", true, {"csv", "model", "columns"});
  if (!t) return;
  if (auto f = r.file(*t, "trees", "csv", true)) m.trees_csv = *f;
  if (auto f = r.file(*t, "trees", "model", true)) m.tree_model = *f;
  const json* c =
      r.object(*t, "trees", "columns", false, {"lat", "lon", "height_m", "crown_m", "rotation_deg"});
  if (!c) return;
  const std::string p = "trees.columns";
  if (auto s = r.string(*c, p, "lat", false)) m.tree_columns.lat = *s;
  if (auto s = r.string(*c, p, "lon", false)) m.tree_columns.lon = *s;
  if (auto s = r.string(*c, p, "height_m", false)) m.tree_columns.height_m = *s;
  // Optional columns: null or "" means "not in this inventory".
  for (auto [key, dst] : {std::pair{"crown_m", &m.tree_columns.crown_m},
                          std::pair{"rotation_deg", &m.tree_columns.rotation_deg}}) {
    if (c->contains(key) && (*c)[key].is_null()) {
      dst->clear();
    } else if (auto s = r.string(*c, p, key, false, true)) {
      *dst = *s;
    }
  }
}

void read_sky(FieldReader& r, const json& root, SceneManifest& m) {
  const json* s = r.object(root, "", "sky", false, {"sun_azimuth_deg", "sun_elevation_deg", "cubemap"});
  if (!s) return;
  if (auto v = r.number(*s, "sky", "sun_azimuth_deg", false, -360.0, 360.0)) m.sky.sun_azimuth_deg = *v;
  if (auto v = r.number(*s, "sky", "sun_elevation_deg", false, -90.0, 90.0)) m.sky.sun_elevation_deg = *v;
  const json* cm = r.member(*s, "sky", "cubemap", false);
  if (!cm) return;
  if (!cm->is_array() || cm->size() != 6) {
    r.fail_at("sky.cubemap",
              "expected null or an array of 6 image paths (+x, -x, +y, -y, +z, -z), got " +
                  (cm->is_array() ? "an array of " + std::to_string(cm->size()) : type_name(*cm)));
    return;
  }
  std::array<fs::path, 6> faces;
  for (std::size_t i = 0; i < 6; ++i) {
    const json& e = (*cm)[i];
    if (!e.is_string() || e.get<std::string>().empty()) {
      r.fail_at("sky.cubemap[" + std::to_string(i) + "]",
                "expected a non-empty path string, got " + type_name(e));
      break;
    }
    faces[i] = r.resolve(e.get<std::string>());
  }
  if (!r.failed()) m.sky.cubemap = faces;
}

void read_survey_files(FieldReader& r, const json& sv, SurveyBakeSettings& s) {
  const json* files = r.member(sv, "survey", "files", true);
  if (!files) return;
  if (!files->is_array() || files->empty()) {
    r.fail_at("survey.files", "expected a non-empty array of survey file paths, got " +
                                  (files->is_array() ? std::string("an empty array") : type_name(*files)));
    return;
  }
  for (std::size_t i = 0; i < files->size() && !r.failed(); ++i) {
    const json& e = (*files)[i];
    if (!e.is_string() || e.get<std::string>().empty()) {
      r.fail_at("survey.files[" + std::to_string(i) + "]",
                "expected a non-empty path string, got " + type_name(e));
    } else {
      s.files.push_back(r.resolve(e.get<std::string>()));
    }
  }
}

void read_survey(FieldReader& r, const json& root, SceneManifest& m) {
  const json* sv = r.object(
      root, "", "survey", false,
      {"files", "key", "cell_m", "smoothing_m2", "max_accuracy_m", "mask_distance_m", "min_samples"});
  if (!sv) return;
  SurveyBakeSettings s;
  read_survey_files(r, *sv, s);
  if (auto k = r.string(*sv, "survey", "key", false)) {
    if (*k != "ssid" && *k != "ssid+channel" && *k != "bssid") {
      r.fail_at("survey.key", "expected \"ssid\", \"ssid+channel\" or \"bssid\", got \"" + *k + "\"");
    }
    s.key = *k;
  }
  s.cell_m = r.number(*sv, "survey", "cell_m", false, 0.05, 100.0);
  s.smoothing_m2 = r.number(*sv, "survey", "smoothing_m2", false, 0.0, 1e9);
  s.max_accuracy_m = r.number(*sv, "survey", "max_accuracy_m", false, 0.0, 1e6);
  s.mask_distance_m = r.number(*sv, "survey", "mask_distance_m", false, 0.0, 1e6);
  if (const json* ms = r.member(*sv, "survey", "min_samples", false)) {
    if (!ms->is_number_integer() || ms->get<long long>() < 1 || ms->get<long long>() > 1000000000) {
      r.fail_at("survey.min_samples", "expected a positive integer, got " + ms->dump());
    } else {
      s.min_samples = static_cast<int>(ms->get<long long>());
    }
  }
  if (!r.failed()) m.survey = std::move(s);
}

void read_view(FieldReader& r, const json& root, SceneManifest& m) {
  if (const json* v = r.object(root, "", "view", false, {"eye_enu_m", "look_at_enu_m", "fov_y_deg"})) {
    if (auto e = r.vec3(*v, "view", "eye_enu_m", false)) m.view.eye_enu_m = *e;
    if (auto e = r.vec3(*v, "view", "look_at_enu_m", false)) m.view.look_at_enu_m = *e;
    if (auto f = r.number(*v, "view", "fov_y_deg", false, 1.0, 179.0)) m.view.fov_y_deg = *f;
    if (!r.failed() && m.view.eye_enu_m == m.view.look_at_enu_m) {
      r.fail_at("view.look_at_enu_m", "must differ from eye_enu_m");
    }
  }
}

void read_ptf(FieldReader& r, const json& root, SceneManifest& m) {
  if (const json* p = r.member(root, "", "ptf", false)) {
    if (!p->is_object()) {
      r.fail_at("ptf", "expected an object, got " + type_name(*p));
    } else {
      m.ptf_json = p->dump();
    }
  }
  if (const json* u = r.object(root, "", "user_ptf", false, {"file", "folder", "params"})) {
    if (auto f = r.file(*u, "user_ptf", "file", false)) m.user_ptf.file = *f;
    if (auto f = r.file(*u, "user_ptf", "folder", false)) m.user_ptf.folder = *f;
    if (const json* p = r.member(*u, "user_ptf", "params", false)) {
      if (!p->is_object())
        r.fail_at("user_ptf.params", "expected an object of parameter values, got " + type_name(*p));
      else
        m.user_ptf.params_json = p->dump();
    }
    if (!r.failed() && !m.user_ptf.file && !m.user_ptf.folder)
      r.fail_at("user_ptf", "needs a file or a folder");
  }
}

}  // namespace

Result<SceneManifest> load_manifest(const std::filesystem::path& path) {
  WIFIXR_TRY_ASSIGN(auto text, read_file(path, "scene manifest"));
  WIFIXR_TRY_ASSIGN(const json root, json_detail::parse_json(path.string(), text));
  FieldReader r(path);
  if (!root.is_object())
    return fail(path.string(), "expected a JSON object at the top level, got " + type_name(root));
  r.check_keys(root, "",
               {"format", "version", "name", "origin", "buildings", "map", "trees", "sky", "layers", "survey",
                "view", "ptf", "user_ptf"});

  SceneManifest m;
  m.file = path;
  read_format_and_name(r, root, path, m);
  read_origin(r, root, m);
  if (const json* b = r.object(root, "", "buildings", true, {"gltf"})) {
    if (auto f = r.file(*b, "buildings", "gltf", true)) m.buildings_gltf = *f;
  }
  read_map(r, root, m);
  read_trees(r, root, m);
  read_sky(r, root, m);
  if (auto f = r.file(root, "", "layers", false)) m.layers = *f;
  read_survey(r, root, m);
  read_view(r, root, m);
  read_ptf(r, root, m);
  if (r.failed()) return r.error();
  return m;
}

namespace {

std::string relative_to(const fs::path& p, const fs::path& dir) {
  std::error_code ec;
  const fs::path ap = fs::absolute(p, ec).lexically_normal();
  const fs::path ad = fs::absolute(dir.empty() ? fs::path(".") : dir, ec).lexically_normal();
  fs::path rel = ap.lexically_relative(ad);
  return (rel.empty() ? ap : rel).generic_string();
}

}  // namespace

Status write_manifest(const std::filesystem::path& path, const SceneManifest& m) {
  const fs::path dir = path.parent_path();
  using ojson = nlohmann::ordered_json;
  ojson j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["name"] = m.name;
  j["origin"] = {
      {"lat_deg", m.origin.lat_deg}, {"lon_deg", m.origin.lon_deg}, {"height_m", m.origin.height_m}};
  j["buildings"] = {{"gltf", relative_to(m.buildings_gltf, dir)}};
  j["map"] = {{"image", relative_to(m.map_image, dir)},
              {"bounds",
               {{"south_deg", m.map_bounds.south_deg},
                {"west_deg", m.map_bounds.west_deg},
                {"north_deg", m.map_bounds.north_deg},
                {"east_deg", m.map_bounds.east_deg}}}};
  auto column = [](const std::string& c) { return c.empty() ? ojson(nullptr) : ojson(c); };
  j["trees"] = {{"csv", relative_to(m.trees_csv, dir)},
                {"model", relative_to(m.tree_model, dir)},
                {"columns",
                 {{"lat", m.tree_columns.lat},
                  {"lon", m.tree_columns.lon},
                  {"height_m", m.tree_columns.height_m},
                  {"crown_m", column(m.tree_columns.crown_m)},
                  {"rotation_deg", column(m.tree_columns.rotation_deg)}}}};
  ojson sky = {{"sun_azimuth_deg", m.sky.sun_azimuth_deg}, {"sun_elevation_deg", m.sky.sun_elevation_deg}};
  if (m.sky.cubemap) {
    ojson faces = ojson::array();
    for (const auto& f : *m.sky.cubemap) faces.push_back(relative_to(f, dir));
    sky["cubemap"] = faces;
  } else {
    sky["cubemap"] = nullptr;
  }
  j["sky"] = sky;
  if (m.layers) j["layers"] = relative_to(*m.layers, dir);
  if (m.survey) {
    ojson sv;
    ojson files = ojson::array();
    for (const auto& f : m.survey->files) files.push_back(relative_to(f, dir));
    sv["files"] = files;
    if (m.survey->key) sv["key"] = *m.survey->key;
    if (m.survey->cell_m) sv["cell_m"] = *m.survey->cell_m;
    if (m.survey->smoothing_m2) sv["smoothing_m2"] = *m.survey->smoothing_m2;
    if (m.survey->max_accuracy_m) sv["max_accuracy_m"] = *m.survey->max_accuracy_m;
    if (m.survey->mask_distance_m) sv["mask_distance_m"] = *m.survey->mask_distance_m;
    if (m.survey->min_samples) sv["min_samples"] = *m.survey->min_samples;
    j["survey"] = sv;
  }
  j["view"] = {{"eye_enu_m", {m.view.eye_enu_m.x, m.view.eye_enu_m.y, m.view.eye_enu_m.z}},
               {"look_at_enu_m", {m.view.look_at_enu_m.x, m.view.look_at_enu_m.y, m.view.look_at_enu_m.z}},
               {"fov_y_deg", m.view.fov_y_deg}};
  ojson ptf = ojson::parse(m.ptf_json.empty() ? std::string("{}") : m.ptf_json, nullptr, false);
  if (ptf.is_discarded() || !ptf.is_object())
    return fail(path.string(), "ptf settings are not a JSON object");
  j["ptf"] = ptf;
  if (m.user_ptf.file || m.user_ptf.folder) {
    ojson u = ojson::object();
    if (m.user_ptf.file) u["file"] = relative_to(*m.user_ptf.file, dir);
    if (m.user_ptf.folder) u["folder"] = relative_to(*m.user_ptf.folder, dir);
    ojson params = ojson::parse(m.user_ptf.params_json, nullptr, false);
    if (params.is_object() && !params.empty()) u["params"] = params;
    j["user_ptf"] = u;
  }
  return write_file_atomic(path, j.dump(2) + "\n");
}

}  // namespace wifixr::assets
