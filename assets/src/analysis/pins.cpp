// @brief Pins with notes: pins.geojson (a FeatureCollection of WGS84 Points) read strictly,
// written atomically in a fixed member order, and the scene folder's store that never
// overwrites a file it could not read.
#include "assets/analysis/pins.hpp"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <nlohmann/json.hpp>

#include "assets/scene/manifest.hpp"
#include "common/atomic_file.hpp"
#include "common/json_guard.hpp"
#include "common/read_file.hpp"

namespace wifixr::assets {

namespace {

using nlohmann::json;
using ojson = nlohmann::ordered_json;

// Indexed by PinCategory: the file's word and the table's.
struct CategoryNames {
  PinCategory category;
  std::string_view file, label;
};
constexpr CategoryNames kCategoryNames[] = {{PinCategory::kDeadZone, "dead_zone", "dead zone"},
                                            {PinCategory::kInterference, "interference", "interference"},
                                            {PinCategory::kApCandidate, "ap_candidate", "AP candidate"},
                                            {PinCategory::kOther, "other", "other"}};
static_assert(std::size(kCategoryNames) == kPinCategories.size());
static_assert([] {
  for (std::size_t i = 0; i < kPinCategories.size(); ++i)
    if (kCategoryNames[i].category != kPinCategories[i] || static_cast<std::size_t>(kPinCategories[i]) != i)
      return false;
  return true;
}());
constexpr const char* kCategoryList = "dead_zone, interference, ap_candidate, other";

std::string shown(const json& j) {
  return std::string(j.type_name()) + " " + excerpt(j.dump());
}

// Line and column (both from 1) of byte offset `pos` (from 0) of `text`.
std::pair<std::size_t, std::size_t> line_column(const std::string& text, std::size_t pos) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < pos && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return {line, col};
}

// nlohmann's message without its "[json.exception...] " tag and "parse error at line L, column C: ".
std::string parse_reason(const std::string& what) {
  std::string s = what;
  if (auto p = s.find("] "); p != std::string::npos) s = s.substr(p + 2);
  if (s.rfind("parse error", 0) == 0)
    if (auto p = s.find(": "); p != std::string::npos) s = s.substr(p + 2);
  return s;
}

Status only_members(const std::string& prefix, const json& object,
                    std::initializer_list<const char*> allowed) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    bool ok = false;
    for (const char* a : allowed) ok = ok || it.key() == a;
    if (!ok) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      return fail(prefix + it.key(), "unknown member (expected only " + list + "; the store would drop it)");
    }
  }
  return Ok{};
}

std::string fmt_g(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

Status check_geo(const GeoPoint& g, const std::string& where) {
  if (!std::isfinite(g.lat_deg) || g.lat_deg < -90.0 || g.lat_deg > 90.0)
    return fail(where + "[1]", "latitude " + fmt_g(g.lat_deg) + " ° outside [-90, 90]");
  if (!std::isfinite(g.lon_deg) || g.lon_deg < -180.0 || g.lon_deg > 180.0)
    return fail(where + "[0]", "longitude " + fmt_g(g.lon_deg) + " ° outside [-180, 180]");
  if (!std::isfinite(g.height_m) || std::abs(g.height_m) > kMaxPinHeightM)
    return fail(where + "[2]", "height " + fmt_g(g.height_m) + " m outside [-" + fmt_g(kMaxPinHeightM) +
                                   ", " + fmt_g(kMaxPinHeightM) + "] (ellipsoidal metres)");
  return Ok{};
}

Status check_dbm(double v, const std::string& where) {
  if (!std::isfinite(v) || v < kMinPinDbm || v > kMaxPinDbm)
    return fail(where,
                "value " + fmt_g(v) + " dBm outside [" + fmt_g(kMinPinDbm) + ", " + fmt_g(kMaxPinDbm) + "]");
  return Ok{};
}

// A pin's own checks, shared by the reader (on what it parsed) and the writer (on what it is given).
Status check_pin(const Pin& p, const std::string& where) {
  WIFIXR_TRY(check_geo(p.position_geo, where + ": geometry.coordinates"));
  if (!is_utc_iso8601(p.created_utc))
    return fail(
        where + ": properties.created",
        "expected UTC ISO-8601 like \"2026-12-22T04:30:00Z\", got \"" + excerpt(p.created_utc) + "\"");
  for (const auto& [key, v] : p.dbm) {
    if (key.empty()) return fail(where + ": properties.dbm", "empty network name");
    WIFIXR_TRY(check_dbm(v, where + ": properties.dbm." + excerpt(key)));
  }
  return Ok{};
}

Result<Pin> parse_feature(const json& f, const std::string& where, const EnuFrame& frame) {
  if (!f.is_object()) return fail(where, "expected a Feature object, got " + shown(f));
  WIFIXR_TRY(only_members(where + ": ", f, {"type", "geometry", "properties"}));
  if (!f.contains("type") || f["type"] != "Feature")
    return fail(where + ": type",
                "expected \"Feature\", got " + (f.contains("type") ? shown(f["type"]) : "nothing"));
  if (!f.contains("geometry") || !f["geometry"].is_object())
    return fail(where + ": geometry", "expected a Point geometry object, got " +
                                          (f.contains("geometry") ? shown(f["geometry"]) : "nothing"));
  const json& g = f["geometry"];
  WIFIXR_TRY(only_members(where + ": geometry.", g, {"type", "coordinates"}));
  if (!g.contains("type") || g["type"] != "Point")
    return fail(where + ": geometry.type", "expected \"Point\" (a pin is one position), got " +
                                               (g.contains("type") ? shown(g["type"]) : "nothing"));
  if (!g.contains("coordinates") || !g["coordinates"].is_array() || g["coordinates"].size() < 2 ||
      g["coordinates"].size() > 3)
    return fail(where + ": geometry.coordinates",
                "expected [lon_deg, lat_deg] or [lon_deg, lat_deg, height_m], got " +
                    (g.contains("coordinates") ? shown(g["coordinates"]) : "nothing"));
  const json& c = g["coordinates"];
  for (std::size_t i = 0; i < c.size(); ++i)
    if (!c[i].is_number())
      return fail(where + ": geometry.coordinates[" + std::to_string(i) + "]",
                  "expected a number, got " + shown(c[i]));
  Pin p;
  p.position_geo = {c[1].get<double>(), c[0].get<double>(),
                    c.size() == 3 ? c[2].get<double>() : frame.origin().height_m};

  if (!f.contains("properties") || !f["properties"].is_object())
    return fail(where + ": properties",
                "expected an object, got " + (f.contains("properties") ? shown(f["properties"]) : "nothing"));
  const json& pr = f["properties"];
  WIFIXR_TRY(only_members(where + ": properties.", pr, {"category", "note", "created", "dbm", "what_if"}));
  auto text = [&](const char* key) -> Result<std::string> {
    if (!pr.contains(key)) return fail(where + ": properties." + key, "missing (a string; \"\" for none)");
    if (!pr[key].is_string())
      return fail(where + ": properties." + key, "expected a string, got " + shown(pr[key]));
    return pr[key].get<std::string>();
  };
  WIFIXR_TRY_ASSIGN(const std::string category, text("category"));
  const auto cat = parse_pin_category(category);
  if (!cat)
    return fail(where + ": properties.category",
                "unknown category '" + excerpt(category) + "' (expected " + kCategoryList + ")");
  p.category = *cat;
  WIFIXR_TRY_ASSIGN(p.note, text("note"));
  WIFIXR_TRY_ASSIGN(p.created_utc, text("created"));
  WIFIXR_TRY_ASSIGN(p.what_if, text("what_if"));
  if (!pr.contains("dbm"))
    return fail(where + ": properties.dbm", "missing (an object network → dBm; {} for none)");
  if (!pr["dbm"].is_object())
    return fail(where + ": properties.dbm", "expected an object network → dBm, got " + shown(pr["dbm"]));
  for (auto it = pr["dbm"].begin(); it != pr["dbm"].end(); ++it) {
    if (!it.value().is_number())
      return fail(where + ": properties.dbm." + excerpt(it.key()),
                  "expected a number of dBm, got " + shown(it.value()));
    p.dbm[it.key()] = it.value().get<double>();
  }
  WIFIXR_TRY(check_pin(p, where));
  p.position_enu_m = frame.to_enu(p.position_geo);
  return p;
}

}  // namespace

std::string_view pin_category_name(PinCategory c) {
  return kCategoryNames[static_cast<std::size_t>(c)].file;
}

std::string_view pin_category_label(PinCategory c) {
  return kCategoryNames[static_cast<std::size_t>(c)].label;
}

std::optional<PinCategory> parse_pin_category(std::string_view name) {
  for (PinCategory c : kPinCategories)
    if (pin_category_name(c) == name) return c;
  return std::nullopt;
}

bool Pin::operator==(const Pin& o) const {
  return position_enu_m == o.position_enu_m && position_geo.lat_deg == o.position_geo.lat_deg &&
         position_geo.lon_deg == o.position_geo.lon_deg && position_geo.height_m == o.position_geo.height_m &&
         created_utc == o.created_utc && category == o.category && note == o.note && dbm == o.dbm &&
         what_if == o.what_if;
}

std::string format_utc_iso8601(std::chrono::system_clock::time_point t) {
  const std::time_t s = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&s, &tm);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return b;
}

bool is_utc_iso8601(std::string_view s) {
  if (s.size() != 20 || s[4] != '-' || s[7] != '-' || s[10] != 'T' || s[13] != ':' || s[16] != ':' ||
      s[19] != 'Z')
    return false;
  auto num = [&](std::size_t at, std::size_t n, int& out) {
    out = 0;
    for (std::size_t i = at; i < at + n; ++i) {
      if (s[i] < '0' || s[i] > '9') return false;
      out = out * 10 + (s[i] - '0');
    }
    return true;
  };
  int y, mo, d, h, mi, se;
  if (!num(0, 4, y) || !num(5, 2, mo) || !num(8, 2, d) || !num(11, 2, h) || !num(14, 2, mi) ||
      !num(17, 2, se))
    return false;
  static constexpr int kDays[12] = {31, 29, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  if (mo < 1 || mo > 12 || d < 1 || d > kDays[mo - 1] || h > 23 || mi > 59 || se > 60) return false;
  const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
  return !(mo == 2 && d == 29 && !leap);
}

Pin make_pin(const EnuFrame& frame, const glm::dvec3& position_enu_m, PinCategory category, std::string note,
             std::map<std::string, double> dbm, std::string what_if,
             std::chrono::system_clock::time_point created) {
  Pin p;
  p.position_enu_m = position_enu_m;
  p.position_geo = frame.to_geo(position_enu_m);
  p.created_utc = format_utc_iso8601(created);
  p.category = category;
  p.note = std::move(note);
  p.dbm = std::move(dbm);
  p.what_if = std::move(what_if);
  return p;
}

std::filesystem::path pins_path(const SceneManifest& manifest) {
  return manifest.file.parent_path() / kPinsFileName;
}

Result<std::vector<Pin>> parse_pins(const std::string& name, const std::string& text, const EnuFrame& frame) {
  WIFIXR_TRY(json_nesting_ok(name, text));
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    // e.byte is the 1-based position of the byte the parser stopped at.
    const auto [line, col] = line_column(text, e.byte > 0 ? e.byte - 1 : 0);
    return fail(name + ":" + std::to_string(line) + ":" + std::to_string(col),
                "not valid JSON: " + parse_reason(e.what()));
  } catch (const json::exception& e) {  // out_of_range for a number like 1e999
    return fail(name, "not valid JSON: " + parse_reason(e.what()));
  }
  if (!root.is_object()) return fail(name, "expected a GeoJSON FeatureCollection object, got " + shown(root));
  WIFIXR_TRY(only_members(name + ": ", root, {"type", "features"}));
  if (!root.contains("type") || root["type"] != "FeatureCollection")
    return fail(name + ": type", "expected \"FeatureCollection\", got " +
                                     (root.contains("type") ? shown(root["type"]) : "nothing"));
  if (!root.contains("features") || !root["features"].is_array())
    return fail(name + ": features", "expected an array of Features, got " +
                                         (root.contains("features") ? shown(root["features"]) : "nothing"));
  std::vector<Pin> pins;
  const json& features = root["features"];
  pins.reserve(features.size());
  for (std::size_t i = 0; i < features.size(); ++i) {
    WIFIXR_TRY_ASSIGN(auto pin, parse_feature(features[i], name + ": feature " + std::to_string(i), frame));
    pins.push_back(std::move(pin));
  }
  return pins;
}

Result<std::vector<Pin>> read_pins(const std::filesystem::path& path, const EnuFrame& frame) {
  WIFIXR_TRY_ASSIGN(const std::string text, read_file(path, "pins file"));
  return parse_pins(path.string(), text, frame);
}

Result<std::string> pins_geojson(const std::vector<Pin>& pins) {
  ojson features = ojson::array();
  for (std::size_t i = 0; i < pins.size(); ++i) {
    const Pin& p = pins[i];
    WIFIXR_TRY(check_pin(p, "pin " + std::to_string(i)));
    ojson dbm = ojson::object();
    for (const auto& [key, v] : p.dbm) dbm[key] = v;
    ojson f;
    f["type"] = "Feature";
    f["geometry"] = {
        {"type", "Point"},
        {"coordinates", {p.position_geo.lon_deg, p.position_geo.lat_deg, p.position_geo.height_m}}};
    f["properties"] = {{"category", std::string(pin_category_name(p.category))},
                       {"note", p.note},
                       {"created", p.created_utc},
                       {"dbm", dbm},
                       {"what_if", p.what_if}};
    features.push_back(std::move(f));
  }
  ojson root;
  root["type"] = "FeatureCollection";
  root["features"] = std::move(features);
  // Invalid UTF-8 in a note is written as U+FFFD rather than failing the whole save.
  return root.dump(2, ' ', false, ojson::error_handler_t::replace) + "\n";
}

Status write_pins(const std::filesystem::path& path, const std::vector<Pin>& pins) {
  WIFIXR_TRY_ASSIGN(const std::string text, pins_geojson(pins));
  return write_file_atomic(path, text);
}

PinStore PinStore::open(std::filesystem::path file, EnuFrame frame) {
  PinStore s(std::move(file), std::move(frame));
  (void)s.reload();
  return s;
}

Status PinStore::reload() {
  auto text = read_file(file_, "pins file");
  if (!text.ok() && text.error().kind == ErrorKind::kNotFound) {
    std::error_code ec;
    // A dangling symlink reads as missing too; writing through it would be refused later, so say so now.
    if (!std::filesystem::is_symlink(file_, ec)) {
      pins_.clear();
      on_disk_.reset();
      load_error_.reset();
      return Ok{};
    }
  }
  Result<std::vector<Pin>> read = text.ok() ? parse_pins(file_.string(), *text, frame_) : text.error();
  if (!read.ok()) {
    pins_.clear();
    on_disk_.reset();
    load_error_ = read.error();
    return read.error();
  }
  pins_ = std::move(read).value();
  on_disk_ = std::move(text).value();
  load_error_.reset();
  return Ok{};
}

Status PinStore::write(const std::vector<Pin>& pins) {
  if (load_error_)
    return fail(file_.string(), "not saved: the pins file could not be read (" + load_error_->message() +
                                    "); fix it and reload, or set it aside");
  // Someone edited the file since we read or wrote it: writing would silently drop the edit.
  auto now = read_file(file_, "pins file");
  const bool absent = !now.ok() && now.error().kind == ErrorKind::kNotFound;
  if (!now.ok() && !absent) return now.error();
  if (absent ? on_disk_.has_value() : (!on_disk_ || *now != *on_disk_))
    return fail(file_.string(),
                absent ? "not saved: the pins file was removed since it was read; reload first"
                       : "not saved: the pins file changed on disk since it was read; reload first");
  WIFIXR_TRY_ASSIGN(std::string text, pins_geojson(pins));
  WIFIXR_TRY(write_file_atomic(file_, text));
  on_disk_ = std::move(text);
  return Ok{};
}

Status PinStore::add(Pin pin) {
  std::vector<Pin> next = pins_;
  next.push_back(std::move(pin));
  WIFIXR_TRY(write(next));
  pins_ = std::move(next);
  return Ok{};
}

Status PinStore::remove(std::size_t index) {
  if (index >= pins_.size())
    return fail(file_.string(), "no pin " + std::to_string(index) + " (the store holds " +
                                    std::to_string(pins_.size()) + ")");
  std::vector<Pin> next = pins_;
  next.erase(next.begin() + static_cast<std::ptrdiff_t>(index));
  WIFIXR_TRY(write(next));
  pins_ = std::move(next);
  return Ok{};
}

Result<std::filesystem::path> PinStore::set_aside_broken_file() {
  if (!load_error_) return fail(file_.string(), "the pins file was read fine; nothing to set aside");
  std::string stamp = format_utc_iso8601(std::chrono::system_clock::now());
  std::erase(stamp, '-');
  std::erase(stamp, ':');
  WIFIXR_TRY_ASSIGN(std::filesystem::path aside, wifixr::set_aside_broken_file(file_, stamp));
  pins_.clear();
  on_disk_.reset();
  load_error_.reset();
  return aside;
}

}  // namespace wifixr::assets
