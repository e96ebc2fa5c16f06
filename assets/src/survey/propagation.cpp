// @brief Log-distance path loss with wall and indoor attenuation through building footprints.
#include "assets/survey/propagation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/common.hpp>

namespace wifixr::assets {

bool inside_polygon(const std::vector<glm::dvec2>& ring, glm::dvec2 p) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const auto& a = ring[i];
    const auto& b = ring[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

namespace {

// Walls crossed by segment p→q and the length of the segment inside the polygon.
void ray_through(const std::vector<glm::dvec2>& ring, glm::dvec2 p, glm::dvec2 q, int& walls,
                 double& inside_m) {
  // The crossings, on the stack unless a ring has very many (an imported campus's footprint).
  std::array<double, 32> small;
  std::vector<double> many;
  std::size_t count = 0;
  auto push = [&](double t) {
    if (count < small.size()) {
      small[count] = t;
    } else {
      if (many.empty()) many.assign(small.begin(), small.end());
      many.push_back(t);
    }
    ++count;
  };
  const glm::dvec2 d = q - p;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const glm::dvec2 a = ring[j], e = ring[i] - ring[j];
    const double den = d.x * e.y - d.y * e.x;
    if (std::fabs(den) < 1e-12) continue;
    const glm::dvec2 ap = a - p;
    const double t = (ap.x * e.y - ap.y * e.x) / den;
    const double u = (ap.x * d.y - ap.y * d.x) / den;
    if (t > 0.0 && t < 1.0 && u >= 0.0 && u < 1.0) push(t);
  }
  const double len = std::hypot(d.x, d.y);
  if (count == 0) {
    if (inside_polygon(ring, p)) inside_m += len;
    return;
  }
  double* ts = many.empty() ? small.data() : many.data();
  std::sort(ts, ts + count);
  walls += static_cast<int>(count);
  bool in = inside_polygon(ring, p);
  double last = 0.0;
  for (std::size_t k = 0; k < count; ++k) {
    const double t = ts[k];
    if (in) inside_m += (t - last) * len;
    in = !in;
    last = t;
  }
  if (in) inside_m += (1.0 - last) * len;
}

}  // namespace

PropagationModel::PropagationModel(std::vector<CampusFootprint> buildings, PropagationParams params)
    : buildings_(std::move(buildings)), params_(params) {
  for (const auto& b : buildings_) {
    Box box{glm::dvec2(1e300), glm::dvec2(-1e300)};
    for (const auto& p : b.ring_m) {
      box.lo = glm::min(box.lo, p);
      box.hi = glm::max(box.hi, p);
    }
    boxes_.push_back(box);
  }
}

void PropagationModel::walls_between(glm::dvec2 p, glm::dvec2 q, int& walls, double& inside_m) const {
  const glm::dvec2 lo = glm::min(p, q), hi = glm::max(p, q);
  for (std::size_t k = 0; k < buildings_.size(); ++k) {
    const Box& b = boxes_[k];
    if (hi.x < b.lo.x || lo.x > b.hi.x || hi.y < b.lo.y || lo.y > b.hi.y) continue;
    ray_through(buildings_[k].ring_m, p, q, walls, inside_m);
  }
}

bool PropagationModel::indoors(glm::dvec2 p) const {
  for (std::size_t k = 0; k < buildings_.size(); ++k) {
    const Box& b = boxes_[k];
    if (p.x < b.lo.x || p.x > b.hi.x || p.y < b.lo.y || p.y > b.hi.y) continue;
    if (inside_polygon(buildings_[k].ring_m, p)) return true;
  }
  return false;
}

double PropagationModel::rssi_dbm(const Transmitter& tx, double x, double y) const {
  const double dx = x - tx.position_m.x, dy = y - tx.position_m.y,
               dz = tx.position_m.z - params_.receiver_height_m;
  const double d = std::max(1.0, std::sqrt(dx * dx + dy * dy + dz * dz));
  const double fspl_1m = 20.0 * std::log10(static_cast<double>(tx.frequency_mhz)) - 27.55;
  double rssi = tx.tx_power_dbm - fspl_1m - 10.0 * params_.path_loss_exponent * std::log10(d);
  int walls = 0;
  double inside = 0.0;
  walls_between({tx.position_m.x, tx.position_m.y}, {x, y}, walls, inside);
  rssi -= walls * (tx.frequency_mhz > 5000 ? params_.wall_loss_5g_db : params_.wall_loss_2g4_db);
  rssi -= inside * params_.indoor_loss_db_per_m;
  return rssi;
}

}  // namespace wifixr::assets
