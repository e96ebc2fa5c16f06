// @brief EnuFrame against independently derived ENU metres (curvature radii; ECEF by hand) and round trips.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "assets/geo/enu_frame.hpp"

namespace wifixr::assets {
namespace {

constexpr double kA = 6378137.0;            // WGS84 semi-major axis, m
constexpr double kF = 1.0 / 298.257223563;  // WGS84 flattening
constexpr double kE2 = kF * (2.0 - kF);     // first eccentricity squared
constexpr double kDeg = std::numbers::pi / 180.0;

const GeoPoint kCollegePark{38.9869, -76.9426, 0.0};

/// Meridian (M) and prime-vertical (N) radii of curvature at latitude `lat_deg`.
void radii(double lat_deg, double& M, double& N) {
  const double s = std::sin(lat_deg * kDeg);
  const double w = 1.0 - kE2 * s * s;
  M = kA * (1.0 - kE2) / (w * std::sqrt(w));
  N = kA / std::sqrt(w);
}

TEST(Geodesy, SmallNorthOffsetMatchesMeridianRadius) {
  const EnuFrame frame(kCollegePark);
  double M, N;
  radii(kCollegePark.lat_deg, M, N);
  const double dlat = 0.001;  // ≈ 111 m; the first-order formula errs by ~1 mm here
  const glm::dvec3 p = frame.to_enu({kCollegePark.lat_deg + dlat, kCollegePark.lon_deg, 0.0});
  EXPECT_NEAR(p.x, 0.0, 0.01);
  EXPECT_NEAR(p.y, M * dlat * kDeg, 0.01);
  EXPECT_NEAR(p.y, 111.0, 0.5);  // sanity: a thousandth of a degree of latitude is ~111 m
  EXPECT_NEAR(p.z, 0.0, 0.01);
}

TEST(Geodesy, SmallEastOffsetMatchesPrimeVerticalRadius) {
  const EnuFrame frame(kCollegePark);
  double M, N;
  radii(kCollegePark.lat_deg, M, N);
  const double dlon = 0.001;
  const glm::dvec3 p = frame.to_enu({kCollegePark.lat_deg, kCollegePark.lon_deg + dlon, 0.0});
  EXPECT_NEAR(p.x, N * std::cos(kCollegePark.lat_deg * kDeg) * dlon * kDeg, 0.01);
  EXPECT_NEAR(p.y, 0.0, 0.01);
  EXPECT_NEAR(p.z, 0.0, 0.01);
}

TEST(Geodesy, CombinedOffsetAndHeight) {
  const EnuFrame frame(kCollegePark);
  double M, N;
  radii(kCollegePark.lat_deg, M, N);
  const double dlat = -0.0008, dlon = 0.0012, dh = 25.0;
  const glm::dvec3 p = frame.to_enu({kCollegePark.lat_deg + dlat, kCollegePark.lon_deg + dlon, dh});
  EXPECT_NEAR(p.x, (N + dh) * std::cos(kCollegePark.lat_deg * kDeg) * dlon * kDeg, 0.01);
  EXPECT_NEAR(p.y, (M + dh) * dlat * kDeg, 0.01);
  EXPECT_NEAR(p.z, dh, 0.01);
}

TEST(Geodesy, MatchesHandWrittenEcefToEnuAtHalfAKilometre) {
  // The exact definition: geodetic → ECEF → rotate into the origin's east/north/up axes.
  auto ecef = [](const GeoPoint& g) {
    const double lat = g.lat_deg * kDeg, lon = g.lon_deg * kDeg;
    const double N = kA / std::sqrt(1.0 - kE2 * std::sin(lat) * std::sin(lat));
    return glm::dvec3((N + g.height_m) * std::cos(lat) * std::cos(lon),
                      (N + g.height_m) * std::cos(lat) * std::sin(lon),
                      (N * (1.0 - kE2) + g.height_m) * std::sin(lat));
  };
  const GeoPoint origin{38.9869, -76.9426, 12.0};
  const GeoPoint target{38.9869 + 0.0041, -76.9426 - 0.0055, 40.0};  // ~455 m N, ~476 m W
  const glm::dvec3 d = ecef(target) - ecef(origin);
  const double lat = origin.lat_deg * kDeg, lon = origin.lon_deg * kDeg;
  const double e = -std::sin(lon) * d.x + std::cos(lon) * d.y;
  const double n =
      -std::sin(lat) * std::cos(lon) * d.x - std::sin(lat) * std::sin(lon) * d.y + std::cos(lat) * d.z;
  const double u =
      std::cos(lat) * std::cos(lon) * d.x + std::cos(lat) * std::sin(lon) * d.y + std::sin(lat) * d.z;
  const glm::dvec3 p = EnuFrame(origin).to_enu(target);
  EXPECT_NEAR(p.x, e, 0.01);
  EXPECT_NEAR(p.y, n, 0.01);
  EXPECT_NEAR(p.z, u, 0.01);
  EXPECT_LT(p.x, -400.0);
  EXPECT_GT(p.y, 400.0);
}

TEST(Geodesy, OriginMapsToZero) {
  const GeoPoint o{38.9869, -76.9426, 55.0};
  const glm::dvec3 p = EnuFrame(o).to_enu(o);
  EXPECT_NEAR(p.x, 0.0, 1e-6);
  EXPECT_NEAR(p.y, 0.0, 1e-6);
  EXPECT_NEAR(p.z, 0.0, 1e-6);
}

TEST(Geodesy, RoundTripGeoEnuGeo) {
  const EnuFrame frame(kCollegePark);
  for (double dlat : {-0.005, 0.0, 0.0031}) {
    for (double dlon : {-0.006, 0.0007, 0.006}) {
      for (double h : {-5.0, 0.0, 120.0}) {
        const GeoPoint g{kCollegePark.lat_deg + dlat, kCollegePark.lon_deg + dlon, h};
        const GeoPoint back = frame.to_geo(frame.to_enu(g));
        EXPECT_NEAR(back.lat_deg, g.lat_deg, 1e-9);
        EXPECT_NEAR(back.lon_deg, g.lon_deg, 1e-9);
        EXPECT_NEAR(back.height_m, g.height_m, 1e-3);
      }
    }
  }
}

TEST(Geodesy, RoundTripEnuGeoEnu) {
  const EnuFrame frame(kCollegePark);
  for (const glm::dvec3 p :
       {glm::dvec3(0, 0, 0), glm::dvec3(500, -500, 0), glm::dvec3(-320.5, 211.25, 37.5)}) {
    const glm::dvec3 back = frame.to_enu(frame.to_geo(p));
    EXPECT_NEAR(back.x, p.x, 1e-3);
    EXPECT_NEAR(back.y, p.y, 1e-3);
    EXPECT_NEAR(back.z, p.z, 1e-3);
  }
}

TEST(Geodesy, CopiedFrameGivesSameResults) {
  const EnuFrame a(kCollegePark);
  EnuFrame b(GeoPoint{0, 0, 0});
  b = a;
  const EnuFrame c(a);
  const GeoPoint g{38.99, -76.94, 3.0};
  EXPECT_EQ(a.to_enu(g), b.to_enu(g));
  EXPECT_EQ(a.to_enu(g), c.to_enu(g));
}

}  // namespace
}  // namespace wifixr::assets
