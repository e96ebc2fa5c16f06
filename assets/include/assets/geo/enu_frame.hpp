/// @brief Geodesy: WGS84 geodetic positions and the project's local East-North-Up frame.
///
/// Frames used throughout wifixr (named once, here):
///  - **geodetic**: WGS84 latitude/longitude in degrees, ellipsoidal height in metres.
///  - **enu**: local East-North-Up Cartesian metres, origin at the scene manifest's `origin`
///    (a tangent plane there; +x east, +y north, +z up). Every renderer and bake position is in
///    this frame. Over a 1 km campus the tangent plane departs from the ellipsoid by < 8 cm.
///  - **gltf**: glTF 2.0 model space (+y up). wifixr maps gltf (x, y, z) → enu (x, −z, y),
///    i.e. glTF +x is east, +y is up and +z is south; see scene/gltf_mesh.hpp.
#pragma once

#include <glm/vec3.hpp>
#include <memory>

namespace wifixr::assets {

/// A WGS84 geodetic position. Latitude in [−90, 90] °, longitude in [−180, 180] °, height above
/// the ellipsoid in metres (not above sea level).
struct GeoPoint {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double height_m = 0.0;
};

/// The local ENU frame anchored at an origin (GeographicLib::LocalCartesian underneath).
/// Copyable, immutable after construction, safe to use from several threads at once.
class EnuFrame {
 public:
  explicit EnuFrame(GeoPoint origin);
  ~EnuFrame();
  EnuFrame(const EnuFrame&);
  EnuFrame& operator=(const EnuFrame&);

  [[nodiscard]] const GeoPoint& origin() const { return origin_; }
  /// Geodetic → ENU metres.
  [[nodiscard]] glm::dvec3 to_enu(const GeoPoint& p) const;
  /// ENU metres → geodetic.
  [[nodiscard]] GeoPoint to_geo(const glm::dvec3& enu_m) const;

 private:
  struct Impl;
  GeoPoint origin_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wifixr::assets
