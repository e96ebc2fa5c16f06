/// @brief The coordinate reference systems the importers accept, and conversion to WGS84.
///
/// Supported (everything else is rejected with a message listing these):
///  - EPSG:4326 (WGS84 2-D) and EPSG:4979 (WGS84 3-D): x = longitude °, y = latitude °, z = metres
///    (the x/y order GIS files and CityJSON writers use, not the EPSG axis order);
///  - EPSG:32601–32660 / 32701–32760: WGS84 / UTM zone 1–60 north / south, metres;
///  - EPSG:25828–25838: ETRS89 / UTM zone 28–38 N, metres, treated as WGS84 (ETRS89 and WGS84 differ
///    by under 1 m in Europe, a uniform shift over a campus).
/// Accepted spellings: "EPSG:32618", "urn:ogc:def:crs:EPSG::32618",
/// "http(s)://www.opengis.net/def/crs/EPSG/0/32618" (CityJSON 1.1), "urn:ogc:def:crs:EPSG:4.10:32618".
#pragma once

#include <string>
#include <string_view>

#include "assets/geo/enu_frame.hpp"
#include "common/result.hpp"

namespace wifixr::assets {

class Crs {
 public:
  /// Parses one of the spellings above; the Error names the CRS and lists what is supported.
  static Result<Crs> parse(std::string_view text);
  static Crs wgs84() { return Crs(4326); }

  /// (x, y, z) in this CRS → WGS84 geodetic (z becomes height_m unchanged). Fails (reason only)
  /// for coordinates outside the CRS's valid range (e.g. a UTM easting far outside its zone).
  [[nodiscard]] Result<GeoPoint> to_geodetic(double x, double y, double z) const;
  /// WGS84 geodetic → (x, y) in this CRS (x = easting or longitude).
  [[nodiscard]] Result<glm::dvec3> from_geodetic(const GeoPoint& p) const;

  [[nodiscard]] int epsg() const { return epsg_; }
  [[nodiscard]] bool geographic() const { return epsg_ == 4326 || epsg_ == 4979; }
  /// "EPSG:32618 (WGS 84 / UTM zone 18N)".
  [[nodiscard]] std::string name() const;

 private:
  explicit Crs(int epsg) : epsg_(epsg) {}
  int epsg_;
};

}  // namespace wifixr::assets
