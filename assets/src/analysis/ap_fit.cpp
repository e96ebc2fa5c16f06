// @brief Robust log-distance AP fit: grid + pattern search over position, closed-form (P1, n), IRLS.
#include "assets/analysis/ap_fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <map>
#include <nlohmann/json.hpp>

#include "assets/bake/grid.hpp"
#include "common/parallel_for.hpp"

namespace wifixr::assets {

namespace {

constexpr double kMinExponent = 1.5, kMaxExponent = 6.0;

struct Fit {
  double p1 = 0, n = 2, cost = 1e300;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

class Problem {
 public:
  Problem(const std::vector<glm::dvec2>& p, const std::vector<double>& r, double h, double prior_weight,
          double prior_n, const PropagationModel* walls, int frequency_mhz)
      : p_(p), r_(r), h2_(h * h), prior_weight_(prior_weight), prior_n_(prior_n), walls_(walls) {
    w_.assign(p.size(), 1.0);
    if (walls) {
      wall_db_ = frequency_mhz > 5000 ? walls->params().wall_loss_5g_db : walls->params().wall_loss_2g4_db;
      indoor_db_per_m_ = walls->params().indoor_loss_db_per_m;
    }
  }

  // The sample's RSSI with the wall and indoor losses from `at` added back (0 without walls).
  double observed(std::size_t k, glm::dvec2 at) const {
    if (!walls_) return r_[k];
    int n = 0;
    double inside = 0.0;
    walls_->walls_between(at, p_[k], n, inside);
    return r_[k] + n * wall_db_ + inside * indoor_db_per_m_;
  }

  double log_d(std::size_t k, glm::dvec2 at) const {
    const double dx = p_[k].x - at.x, dy = p_[k].y - at.y;
    return 0.5 * std::log10(std::max(1.0, dx * dx + dy * dy + h2_));
  }

  // Weighted least squares for r = P1 − 10 n L over the index set (stride), n clamped.
  Fit solve(glm::dvec2 at, std::size_t stride = 1) const {
    double sw = 0, sl = 0, sr = 0, sll = 0, slr = 0;
    for (std::size_t k = 0; k < p_.size(); k += stride) {
      const double w = w_[k], L = log_d(k, at), x = -10.0 * L, r = observed(k, at);
      sw += w, sl += w * x, sr += w * r, sll += w * x * x, slr += w * x * r;
    }
    Fit f;
    // Prior λ(n − n0)² with λ = weight × (the data's curvature in n once P1 is profiled out).
    const double lambda = prior_weight_ * std::max(0.0, sll - sl * sl / std::max(sw, 1e-12));
    const double den = sw * (sll + lambda) - sl * sl;
    f.n = den > 1e-12 ? (sw * (slr + lambda * prior_n_) - sl * sr) / den : prior_n_;
    f.n = std::clamp(f.n, kMinExponent, kMaxExponent);
    f.p1 = (sr - f.n * sl) / std::max(sw, 1e-12);
    double cost = lambda * (f.n - prior_n_) * (f.n - prior_n_);
    for (std::size_t k = 0; k < p_.size(); k += stride) {
      const double e = observed(k, at) - (f.p1 - 10.0 * f.n * log_d(k, at));
      cost += w_[k] * e * e;
    }
    f.cost = cost;
    return f;
  }

  // Huber weights from the residuals at `at`; returns the robust σ.
  double reweight(glm::dvec2 at, const Fit& f) {
    std::vector<double> abs_e(p_.size());
    for (std::size_t k = 0; k < p_.size(); ++k)
      abs_e[k] = std::fabs(observed(k, at) - (f.p1 - 10.0 * f.n * log_d(k, at)));
    const double sigma = std::max(0.5, 1.4826 * median(abs_e));
    const double delta = 1.345 * sigma;
    for (std::size_t k = 0; k < p_.size(); ++k) w_[k] = abs_e[k] <= delta ? 1.0 : delta / abs_e[k];
    return sigma;
  }

  // 1σ semi-major axis of the position from σ²(JᵀWJ)⁻¹ over (x, y, P1, n).
  double position_sigma(glm::dvec2 at, const Fit& f, double sigma) const {
    glm::dmat4 a(0.0);
    for (std::size_t k = 0; k < p_.size(); ++k) {
      const double dx = at.x - p_[k].x, dy = at.y - p_[k].y, d2 = std::max(1.0, dx * dx + dy * dy + h2_);
      const double g = -10.0 * f.n / std::log(10.0) / d2;  // ∂model/∂x = g·dx
      const double j[4] = {g * dx, g * dy, 1.0, -10.0 * 0.5 * std::log10(d2)};
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) a[c][r] += w_[k] * j[r] * j[c];
    }
    if (std::fabs(glm::determinant(a)) < 1e-300) return 1e9;
    const glm::dmat4 cov = glm::inverse(a) * (sigma * sigma);
    const double sxx = cov[0][0], syy = cov[1][1], sxy = cov[1][0];
    const double lmax = 0.5 * (sxx + syy) + std::sqrt(0.25 * (sxx - syy) * (sxx - syy) + sxy * sxy);
    return std::sqrt(std::max(0.0, lmax));
  }

 private:
  const std::vector<glm::dvec2>& p_;
  const std::vector<double>& r_;
  double h2_;
  double prior_weight_, prior_n_;
  const PropagationModel* walls_;
  double wall_db_ = 0.0, indoor_db_per_m_ = 0.0;
  std::vector<double> w_;
};

}  // namespace

Result<ApEstimate> fit_access_point(const std::vector<glm::dvec2>& pts, const std::vector<double>& rssi,
                                    const ApFitOptions& o, int frequency_mhz) {
  if (pts.size() != rssi.size()) return fail("ap-fit", "points and RSSI values differ in count");
  if (pts.size() < 4) return fail("ap-fit", "needs at least 4 samples, got " + std::to_string(pts.size()));
  Problem prob(pts, rssi, o.ap_height_above_receiver_m, o.exponent_prior_weight, o.prior_exponent, o.walls,
               frequency_mhz);
  // Search near where the AP is heard best: the box of the strongest 5 % of samples (at least
  // 5) plus the margin. Elsewhere the data (taken along paths) cannot pin the position down
  // and an unconstrained fit drifts outwards.
  std::vector<std::size_t> order(pts.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  const std::size_t top = std::min(order.size(), std::max<std::size_t>(5, order.size() / 20));
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(top), order.end(),
                    [&](std::size_t a, std::size_t b) { return rssi[a] > rssi[b]; });
  glm::dvec2 lo(1e300), hi(-1e300);
  for (std::size_t k = 0; k < top; ++k) lo = glm::min(lo, pts[order[k]]), hi = glm::max(hi, pts[order[k]]);
  lo -= o.search_margin_m;
  hi += o.search_margin_m;
  const std::size_t stride =
      std::max<std::size_t>(1, pts.size() / std::max<std::size_t>(1, o.coarse_max_samples));
  const std::size_t fine = std::max<std::size_t>(1, pts.size() / std::max<std::size_t>(1, o.max_samples));
  // Coarse grid (~40 × 40, at least 2 m apart), then a pattern search.
  const double step = std::max({(hi.x - lo.x) / 40.0, (hi.y - lo.y) / 40.0, 2.0});
  glm::dvec2 best_at = 0.5 * (lo + hi);
  Fit best;
  for (double y = lo.y; y <= hi.y; y += step) {
    for (double x = lo.x; x <= hi.x; x += step) {
      const Fit f = prob.solve({x, y}, stride);
      if (f.cost < best.cost) best = f, best_at = {x, y};
    }
  }
  // Pattern search on all samples, re-weighting between rounds.
  double sigma = 1.0;
  for (int round = 0; round < 4; ++round) {
    best = prob.solve(best_at, fine);
    for (double s = step; s > 0.1; s *= 0.5) {
      bool moved = true;
      while (moved) {
        moved = false;
        for (glm::dvec2 d : {glm::dvec2(s, 0), glm::dvec2(-s, 0), glm::dvec2(0, s), glm::dvec2(0, -s)}) {
          const glm::dvec2 at = best_at + d;
          if (at.x < lo.x || at.y < lo.y || at.x > hi.x || at.y > hi.y) continue;
          const Fit f = prob.solve(at, fine);
          if (f.cost < best.cost - 1e-9) best = f, best_at += d, moved = true;
        }
      }
    }
    sigma = prob.reweight(best_at, best);
  }
  best = prob.solve(best_at);
  ApEstimate e;
  e.position_m = best_at;
  e.p1m_dbm = best.p1;
  e.exponent = best.n;
  e.residual_db = sigma;
  e.samples = pts.size();
  e.uncertainty_m = prob.position_sigma(best_at, best, sigma);
  return e;
}

std::vector<ApEstimate> estimate_access_points(const std::vector<Sample>& samples, const EnuFrame& frame,
                                               const ApFitOptions& o) {
  std::map<Bssid, std::vector<std::size_t>> by_bssid;
  for (std::size_t k = 0; k < samples.size(); ++k) by_bssid[samples[k].bssid].push_back(k);
  std::vector<const std::vector<std::size_t>*> groups;
  for (const auto& [b, idx] : by_bssid) {
    if (idx.size() >= o.min_samples) groups.push_back(&idx);
  }
  std::vector<ApEstimate> out(groups.size());
  std::vector<std::uint8_t> ok(groups.size(), 0);
  parallel_for(groups.size(), o.threads, [&](std::size_t g0, std::size_t g1) {
    for (std::size_t g = g0; g < g1; ++g) {
      std::vector<glm::dvec2> pts;
      std::vector<double> r;
      for (std::size_t k : *groups[g]) {
        const auto e = frame.to_enu({samples[k].lat_deg, samples[k].lon_deg, frame.origin().height_m});
        pts.push_back({e.x, e.y});
        r.push_back(samples[k].rssi_dbm);
      }
      const Sample& s = samples[groups[g]->front()];
      auto fit = fit_access_point(pts, r, o, s.frequency_mhz);
      if (!fit) continue;
      fit->bssid = s.bssid;
      fit->ssid = s.ssid;
      fit->band = s.band;
      fit->channel = s.channel;
      fit->frequency_mhz = s.frequency_mhz;
      out[g] = std::move(fit.value());
      ok[g] = 1;
    }
  });
  std::vector<ApEstimate> kept;
  for (std::size_t g = 0; g < out.size(); ++g)
    if (ok[g]) kept.push_back(std::move(out[g]));
  return kept;
}

nlohmann::ordered_json ap_estimates_json_object(const std::vector<ApEstimate>& aps, const EnuFrame& frame) {
  auto arr = nlohmann::ordered_json::array();
  for (const auto& a : aps) {
    const GeoPoint g = frame.to_geo({a.position_m.x, a.position_m.y, 0.0});
    arr.push_back({{"bssid", format_bssid(a.bssid)},
                   {"ssid", a.ssid},
                   {"band", std::string(band_name(a.band))},
                   {"channel", a.channel},
                   {"east_m", a.position_m.x},
                   {"north_m", a.position_m.y},
                   {"lat_deg", g.lat_deg},
                   {"lon_deg", g.lon_deg},
                   {"uncertainty_m", a.uncertainty_m},
                   {"p1m_dbm", a.p1m_dbm},
                   {"path_loss_exponent", a.exponent},
                   {"residual_db", a.residual_db},
                   {"samples", a.samples}});
  }
  return arr;
}

std::string ap_estimates_json(const std::vector<ApEstimate>& aps, const EnuFrame& frame) {
  return ap_estimates_json_object(aps, frame).dump(2);
}

std::string ap_estimates_csv(const std::vector<ApEstimate>& aps, const EnuFrame& frame) {
  std::string out =
      "bssid,ssid,band,channel,east_m,north_m,lat_deg,lon_deg,uncertainty_m,p1m_dbm,path_loss_exponent,"
      "residual_db,samples\n";
  for (const auto& a : aps) {
    const GeoPoint g = frame.to_geo({a.position_m.x, a.position_m.y, 0.0});
    std::string ssid = a.ssid;
    if (ssid.find_first_of(",\"\n") != std::string::npos) {
      std::string q = "\"";
      for (char c : ssid) q += c == '"' ? std::string("\"\"") : std::string(1, c);
      ssid = q + "\"";
    }
    char line[320];
    std::snprintf(line, sizeof line, "%s,%s,%s,%d,%.2f,%.2f,%.8f,%.8f,%.2f,%.2f,%.3f,%.2f,%zu\n",
                  format_bssid(a.bssid).c_str(), ssid.c_str(), std::string(band_name(a.band)).c_str(),
                  a.channel, a.position_m.x, a.position_m.y, g.lat_deg, g.lon_deg, a.uncertainty_m, a.p1m_dbm,
                  a.exponent, a.residual_db, a.samples);
    out += line;
  }
  return out;
}

}  // namespace wifixr::assets
