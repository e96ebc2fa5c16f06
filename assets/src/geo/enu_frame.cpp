// @brief EnuFrame over GeographicLib::LocalCartesian (WGS84).
#include "assets/geo/enu_frame.hpp"

#include <GeographicLib/LocalCartesian.hpp>

namespace wifixr::assets {

struct EnuFrame::Impl {
  GeographicLib::LocalCartesian lc;
};

EnuFrame::EnuFrame(GeoPoint origin)
    : origin_(origin),
      impl_(std::make_unique<Impl>(
          Impl{GeographicLib::LocalCartesian(origin.lat_deg, origin.lon_deg, origin.height_m)})) {}
EnuFrame::~EnuFrame() = default;
EnuFrame::EnuFrame(const EnuFrame& other)
    : origin_(other.origin_), impl_(std::make_unique<Impl>(*other.impl_)) {}
EnuFrame& EnuFrame::operator=(const EnuFrame& other) {
  if (this != &other) {
    origin_ = other.origin_;
    impl_ = std::make_unique<Impl>(*other.impl_);
  }
  return *this;
}

glm::dvec3 EnuFrame::to_enu(const GeoPoint& p) const {
  glm::dvec3 out;
  impl_->lc.Forward(p.lat_deg, p.lon_deg, p.height_m, out.x, out.y, out.z);
  return out;
}

GeoPoint EnuFrame::to_geo(const glm::dvec3& enu_m) const {
  GeoPoint g;
  impl_->lc.Reverse(enu_m.x, enu_m.y, enu_m.z, g.lat_deg, g.lon_deg, g.height_m);
  return g;
}

}  // namespace wifixr::assets
