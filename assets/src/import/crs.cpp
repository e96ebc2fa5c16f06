// @brief EPSG codes we support → GeographicLib UTMUPS (UTM) or identity (WGS84 degrees).
#include "assets/import/crs.hpp"

#include <GeographicLib/UTMUPS.hpp>
#include <cmath>
#include <exception>

#include "common/parse.hpp"

namespace wifixr::assets {
namespace {

constexpr const char* kSupported =
    "supported: EPSG:4326, EPSG:4979 (WGS84 degrees), EPSG:32601-32660 and 32701-32760 (WGS84 / UTM "
    "north/south), EPSG:25828-25838 (ETRS89 / UTM north)";

bool supported(int code) {
  return code == 4326 || code == 4979 || (code >= 32601 && code <= 32660) ||
         (code >= 32701 && code <= 32760) || (code >= 25828 && code <= 25838);
}

struct Utm {
  int zone;
  bool north;
};
Utm utm_of(int code) {
  if (code >= 32601 && code <= 32660) return {code - 32600, true};
  if (code >= 32701 && code <= 32760) return {code - 32700, false};
  return {code - 25800, true};
}

}  // namespace

Result<Crs> Crs::parse(std::string_view text) {
  const std::string original(text);
  // The code is the last run of digits after "EPSG" (with "::", ":", or "/0/" and an optional version).
  const std::size_t at = text.find("EPSG");
  if (at == std::string_view::npos) {
    return fail("CRS '" + original + "'", std::string("not an EPSG code; ") + kSupported);
  }
  const std::size_t last_sep = text.find_last_of(":/");
  if (last_sep == std::string_view::npos || last_sep < at) {
    return fail("CRS '" + original + "'", std::string("cannot read the EPSG code; ") + kSupported);
  }
  const std::string_view digits = text.substr(last_sep + 1);
  const auto parsed = parse_number<int>(digits, {}, {.trim = false, .plus = false});
  if (!parsed) return fail("CRS '" + original + "'", std::string("cannot read the EPSG code; ") + kSupported);
  const int code = *parsed;
  if (!supported(code))
    return fail("CRS '" + original + "'",
                "EPSG:" + std::to_string(code) + " is not supported; " + kSupported);
  return Crs(code);
}

std::string Crs::name() const {
  const std::string code = "EPSG:" + std::to_string(epsg_);
  if (epsg_ == 4326) return code + " (WGS 84)";
  if (epsg_ == 4979) return code + " (WGS 84 3-D)";
  const Utm u = utm_of(epsg_);
  return code + (epsg_ < 30000 ? " (ETRS89 / UTM zone " : " (WGS 84 / UTM zone ") + std::to_string(u.zone) +
         (u.north ? "N)" : "S)");
}

Result<GeoPoint> Crs::to_geodetic(double x, double y, double z) const {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
    return fail("", "coordinate is not finite");
  if (geographic()) {
    if (!(std::abs(x) <= 180.0) || !(std::abs(y) <= 90.0)) {
      return fail("", "longitude/latitude out of range in " + name());
    }
    return GeoPoint{y, x, z};
  }
  const Utm u = utm_of(epsg_);
  try {
    GeoPoint g;
    g.height_m = z;
    GeographicLib::UTMUPS::Reverse(u.zone, u.north, x, y, g.lat_deg, g.lon_deg);
    return g;
  } catch (const std::exception& e) {
    return fail("", "coordinate outside " + name() + ": " + e.what());
  }
}

Result<glm::dvec3> Crs::from_geodetic(const GeoPoint& p) const {
  if (geographic()) return glm::dvec3(p.lon_deg, p.lat_deg, p.height_m);
  const Utm u = utm_of(epsg_);
  try {
    glm::dvec3 out(0.0, 0.0, p.height_m);
    int zone = 0;
    bool north = true;
    GeographicLib::UTMUPS::Forward(p.lat_deg, p.lon_deg, zone, north, out.x, out.y, u.zone);
    if (north != u.north) out.y += u.north ? -1e7 : 1e7;  // the other hemisphere's false northing
    return out;
  } catch (const std::exception& e) {
    return fail("", "position outside " + name() + ": " + e.what());
  }
}

}  // namespace wifixr::assets
