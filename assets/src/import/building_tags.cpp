// @brief Building tag rules: role, lengths with units, base/top heights.
#include "assets/import/building_tags.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "common/parse.hpp"

namespace wifixr::assets {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

const std::string* find(const std::map<std::string, std::string>& tags, const char* key) {
  const auto it = tags.find(key);
  return it == tags.end() ? nullptr : &it->second;
}

std::optional<double> parse_count(std::string_view text) {
  const auto v = parse_number<double>(trim(text), {}, {.plus = false});
  if (!v || *v < 0) return std::nullopt;
  return *v;
}

}  // namespace

BuildingRole building_role(const std::map<std::string, std::string>& tags) {
  if (const auto* b = find(tags, "building"); b && *b != "no") return BuildingRole::kBuilding;
  if (const auto* p = find(tags, "building:part"); p && *p != "no") return BuildingRole::kPart;
  return BuildingRole::kNone;
}

std::optional<double> parse_length_m(std::string_view text) {
  const auto n = parse_leading_number<double>(trim(text), {}, {.plus = false});
  if (!n) return std::nullopt;
  const double v = n->value;
  std::string unit;
  for (char c : trim(n->rest)) {
    unit += char(std::tolower(static_cast<unsigned char>(c)));
  }
  if (unit.empty() || unit == "m" || unit == "meter" || unit == "meters" || unit == "metre" ||
      unit == "metres") {
    return v;
  }
  if (unit == "ft" || unit == "feet" || unit == "foot" || unit == "'") return v * 0.3048;
  return std::nullopt;
}

Result<HeightRange> building_heights(const std::map<std::string, std::string>& tags,
                                     const HeightRules& rules) {
  HeightRange r;
  auto note = [&r](const std::string& s) { r.note += (r.note.empty() ? "" : "; ") + s; };
  bool have_top = false;
  for (const char* key : {"height", "building:height"}) {
    if (have_top) break;
    if (const auto* v = find(tags, key)) {
      if (auto m = parse_length_m(*v); m && *m > 0.0) {
        r.top_m = *m;
        r.source = HeightRange::Source::kHeight;
        have_top = true;
      } else {
        note(std::string(key) + " '" + *v + "' is not a positive length, ignored");
      }
    }
  }
  if (!have_top) {
    if (const auto* v = find(tags, "building:levels")) {
      if (auto n = parse_count(*v); n && *n > 0.0) {
        r.top_m = *n * rules.storey_m;
        r.source = HeightRange::Source::kLevels;
        have_top = true;
      } else {
        note("building:levels '" + *v + "' is not a positive number, ignored");
      }
    }
  }
  if (!have_top) r.top_m = rules.default_height_m;
  if (const auto* v = find(tags, "min_height")) {
    if (auto m = parse_length_m(*v); m && *m >= 0.0) {
      r.base_m = *m;
    } else {
      note("min_height '" + *v + "' is not a length, ignored");
    }
  } else if (const auto* l = find(tags, "building:min_level")) {
    if (auto n = parse_count(*l)) {
      r.base_m = *n * rules.storey_m;
    } else {
      note("building:min_level '" + *l + "' is not a number, ignored");
    }
  }
  if (r.top_m > kMaxBuildingHeightM || r.base_m > kMaxBuildingHeightM) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "height %.4g m is above the %.0f m limit for a building",
                  std::max(r.top_m, r.base_m), kMaxBuildingHeightM);
    return fail("", buf);
  }
  if (r.base_m >= r.top_m) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "base height %.2f m is not below the roof at %.2f m", r.base_m, r.top_m);
    return fail("", buf);
  }
  return r;
}

}  // namespace wifixr::assets
