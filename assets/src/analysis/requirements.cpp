// @brief Requirements file: strict JSON with unit-checked numbers.
#include "assets/analysis/requirements.hpp"

#include <cmath>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "common/json_guard.hpp"
#include "common/read_file.hpp"

namespace wifixr::assets {

namespace {

using nlohmann::json;

struct Field {
  const char* name;
  const char* unit;
  double lo, hi;
  double Requirements::*dst;
};

constexpr Field kFields[] = {
    {"coverage_dbm", "dBm", -130.0, 0.0, &Requirements::coverage_dbm},
    {"noise_floor_dbm", "dBm", -130.0, 0.0, &Requirements::noise_floor_dbm},
    {"min_snr_db", "dB", 0.0, 100.0, &Requirements::min_snr_db},
    {"contention_dbm", "dBm", -130.0, 0.0, &Requirements::contention_dbm},
    {"max_confidence_distance_m", "m", 0.0, 100000.0, &Requirements::max_confidence_distance_m},
};

std::string shown(const json& j) {
  std::string s = excerpt(j.dump());
  return j.is_string() ? "string " + s : std::string(j.type_name()) + " " + s;
}

}  // namespace

Result<Requirements> parse_requirements(const std::string& name, const std::string& text) {
  WIFIXR_TRY(json_nesting_ok(name, text));
  json root = json::parse(text, nullptr, false);
  if (root.is_discarded()) return fail(name, "not valid JSON");
  if (!root.is_object()) return fail(name, "expected a JSON object of requirements");
  Requirements r;
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string key = it.key();
    const json& v = it.value();
    const std::string where = name + ": " + key;
    bool known = false;
    for (const Field& f : kFields) {
      if (key != f.name) continue;
      known = true;
      if (!v.is_number())
        return fail(where, std::string("expected a number of ") + f.unit + ", got " + shown(v));
      const double x = v.get<double>();
      if (!std::isfinite(x) || x < f.lo || x > f.hi) {
        std::string hint = (std::string(f.unit) == "dBm" && x > 0) ? " (RSSI is negative: wrong units?)" : "";
        char range[96];
        std::snprintf(range, sizeof range, " out of range [%g, %g] %s", f.lo, f.hi, f.unit);
        return fail(where, "value " + v.dump() + range + hint);
      }
      r.*(f.dst) = x;
    }
    if (known) continue;
    if (key == "max_aps_per_channel") {
      if (!v.is_number_integer() || v.get<long long>() < 1 || v.get<long long>() > 64)
        return fail(where, "expected a whole number of access points in [1, 64], got " + shown(v));
      r.max_aps_per_channel = static_cast<int>(v.get<long long>());
    } else if (key == "region") {
      if (v.is_string()) {
        const std::string s = v.get<std::string>();
        if (s == "all") {
          r.region = RegionKind::kAll;
        } else if (s == "outdoors") {
          r.region = RegionKind::kOutdoors;
        } else if (s == "indoors") {
          r.region = RegionKind::kIndoors;
        } else {
          return fail(
              where,
              "expected \"all\", \"outdoors\", \"indoors\" or {\"polygon\": [[lat, lon], ...]}, got \"" + s +
                  "\"");
        }
      } else if (v.is_object() && v.size() == 1 && v.contains("polygon") && v["polygon"].is_array()) {
        const json& poly = v["polygon"];
        if (poly.size() < 3) return fail(where + ".polygon", "needs at least 3 [lat_deg, lon_deg] vertices");
        for (std::size_t i = 0; i < poly.size(); ++i) {
          const json& p = poly[i];
          const std::string pw = where + ".polygon[" + std::to_string(i) + "]";
          if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
            return fail(pw, "expected [lat_deg, lon_deg], got " + excerpt(p.dump()));
          const double lat = p[0].get<double>(), lon = p[1].get<double>();
          if (!(std::fabs(lat) <= 90.0) || !(std::fabs(lon) <= 180.0))
            return fail(pw, "latitude must lie in [-90, 90] and longitude in [-180, 180] degrees");
          r.polygon_lat_lon_deg.push_back({lat, lon});
        }
        r.region = RegionKind::kPolygon;
      } else {
        return fail(where,
                    "expected \"all\", \"outdoors\", \"indoors\" or {\"polygon\": [[lat, lon], ...]}, got " +
                        shown(v));
      }
    } else {
      return fail(where,
                  "unknown requirement (known: coverage_dbm, noise_floor_dbm, min_snr_db, contention_dbm, "
                  "max_aps_per_channel, max_confidence_distance_m, region)");
    }
  }
  return r;
}

Result<Requirements> load_requirements(const std::filesystem::path& path) {
  WIFIXR_TRY_ASSIGN(auto text, read_file(path, "requirements file"));
  return parse_requirements(path.string(), text);
}

nlohmann::ordered_json requirements_json_object(const Requirements& r) {
  nlohmann::ordered_json j;
  j["coverage_dbm"] = r.coverage_dbm;
  j["noise_floor_dbm"] = r.noise_floor_dbm;
  j["min_snr_db"] = r.min_snr_db;
  j["covered_dbm"] = r.covered_dbm();
  j["contention_dbm"] = r.contention_dbm;
  j["max_aps_per_channel"] = r.max_aps_per_channel;
  j["max_confidence_distance_m"] = r.max_confidence_distance_m;
  const char* names[] = {"all", "outdoors", "indoors", "polygon"};
  if (r.region == RegionKind::kPolygon) {
    nlohmann::ordered_json poly = nlohmann::ordered_json::array();
    for (const auto& p : r.polygon_lat_lon_deg) poly.push_back({p.x, p.y});
    j["region"] = {{"polygon", poly}};
  } else {
    j["region"] = names[static_cast<int>(r.region)];
  }
  return j;
}

std::string requirements_json(const Requirements& r) {
  return requirements_json_object(r).dump(2);
}

}  // namespace wifixr::assets
