// @brief Local simple kriging: bucket-grid neighbour search, small Cholesky solves, variogram fit,
// censored (non-detection) sites by quadrature.
#include "assets/bake/kriging.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>

namespace wifixr::assets {
std::atomic<std::uint64_t> LocalKriging::next_id_{0};
}

namespace wifixr::assets {

double CovarianceModel::covariance(double r_m) const {
  return sill_db2 * std::exp(-r_m / range_m);
}

double mean_value_dbm(std::span<const KrigingPoint> points) {
  double sum = 0;
  for (const auto& p : points) sum += p.value_dbm;
  return points.empty() ? 0.0 : sum / static_cast<double>(points.size());
}

double DetectionModel::p_detect(double y) const {
  return p_max / (1.0 + std::exp(-(y - sensitivity_dbm - mid_db) / scale_db));
}

CovarianceModel fit_covariance(std::span<const std::vector<KrigingPoint>> networks, double max_lag_m) {
  constexpr double kBin = 5.0;
  constexpr std::size_t kMaxPoints = 1500;  // per network; pairs grow as the square
  const int bins = std::max(1, static_cast<int>(std::ceil(max_lag_m / kBin)));
  std::vector<double> sum(static_cast<std::size_t>(bins), 0.0), count(static_cast<std::size_t>(bins), 0.0);
  std::vector<double> lag(static_cast<std::size_t>(bins), 0.0);  // summed distances: each bin's mean lag
  const double max2 = max_lag_m * max_lag_m;
  for (const auto& pts : networks) {
    if (pts.size() < 3) continue;
    const std::size_t stride = std::max<std::size_t>(1, pts.size() / kMaxPoints);
    for (std::size_t i = 0; i < pts.size(); i += stride) {
      for (std::size_t j = i + stride; j < pts.size(); j += stride) {
        const double dx = pts[i].x_m - pts[j].x_m, dy = pts[i].y_m - pts[j].y_m, d2 = dx * dx + dy * dy;
        if (d2 >= max2) continue;
        const double d = std::sqrt(d2);
        const auto b = static_cast<std::size_t>(d / kBin);
        const double dz = pts[i].value_dbm - pts[j].value_dbm;
        lag[b] += d;
        sum[b] += 0.5 * dz * dz;
        count[b] += 1.0;
      }
    }
  }
  CovarianceModel best;
  double best_sse = std::numeric_limits<double>::infinity();
  for (double range = 5.0; range <= 200.0; range *= 1.1) {
    // Weighted least squares of γ_b ≈ nugget + sill·g_b, g_b = 1 − exp(−h_b/range), both ≥ 0.
    double sw = 0, sg = 0, sgg = 0, sy = 0, sgy = 0;
    for (int b = 0; b < bins; ++b) {
      const double c = count[static_cast<std::size_t>(b)];
      if (c < 10) continue;
      const double h = lag[static_cast<std::size_t>(b)] / c, g = 1.0 - std::exp(-h / range);
      const double y = sum[static_cast<std::size_t>(b)] / c;
      const double n = c / std::max(h, 1.0);  // short lags matter most to a kriging estimate
      sw += n;
      sg += n * g;
      sgg += n * g * g;
      sy += n * y;
      sgy += n * g * y;
    }
    if (sw <= 0) break;
    double nugget = 0, sill = 0;
    const double det = sw * sgg - sg * sg;
    if (det > 1e-12) {
      nugget = (sgg * sy - sg * sgy) / det;
      sill = (sw * sgy - sg * sy) / det;
    }
    if (nugget < 0 || det <= 1e-12) {
      nugget = 0;
      sill = sgg > 0 ? sgy / sgg : 0;
    }
    if (sill < 0) {
      sill = 0;
      nugget = sy / sw;
    }
    double sse = 0;
    for (int b = 0; b < bins; ++b) {
      const double c = count[static_cast<std::size_t>(b)];
      if (c < 10) continue;
      const double h = lag[static_cast<std::size_t>(b)] / c, g = 1.0 - std::exp(-h / range);
      const double n = c / std::max(h, 1.0);
      const double r = sum[static_cast<std::size_t>(b)] / c - nugget - sill * g;
      sse += n * r * r;
    }
    if (sse < best_sse && sill > 0) {
      best_sse = sse;
      best.sill_db2 = sill;
      best.range_m = range;
      best.nugget_db2 = std::max(nugget, 0.25);  // whole-dBm rounding alone is 1/12 dB²
    }
  }
  return best;
}

std::optional<KrigingPoint> censored_site(double x_m, double y_m, double mean, double var,
                                          const DetectionModel& det, double max_var) {
  if (!(var > 0)) return std::nullopt;
  const double sd = std::sqrt(var);
  // Posterior of y given a miss: N(y; mean, var)·(1 − p_detect(y)), by quadrature over ±5 sd.
  constexpr int kN = 61;
  double z = 0, m1 = 0, m2 = 0;
  for (int k = 0; k < kN; ++k) {
    const double u = -5.0 + 10.0 * k / (kN - 1);
    const double y = mean + sd * u;
    const double w = std::exp(-0.5 * u * u) * (1.0 - det.p_detect(y));
    z += w;
    m1 += w * y;
    m2 += w * y * y;
  }
  if (!(z > 0)) return std::nullopt;
  const double pm = m1 / z, pv = std::max(m2 / z - pm * pm, 1e-6);
  if (pv >= var * (1.0 - 1e-9)) {
    // A two-humped posterior (wider than the prior): no Gaussian site matches it, so take the
    // equal-weight site that moves a lone estimate to the posterior mean.
    if (std::abs(pm - mean) < 0.25) return std::nullopt;
    return KrigingPoint{x_m, y_m, mean + 2.0 * (pm - mean), var};
  }
  const double site_var = 1.0 / (1.0 / pv - 1.0 / var);
  if (!(site_var < max_var)) return std::nullopt;
  const double site_mean = site_var * (pm / pv - mean / var);
  return KrigingPoint{x_m, y_m, site_mean, site_var};
}

LocalKriging::LocalKriging(std::vector<KrigingPoint> points, CovarianceModel model, double mean_dbm,
                           int neighbours, std::optional<double> max_radius_m)
    : points_(std::move(points)),
      model_(model),
      mean_(mean_dbm),
      k_(std::clamp(neighbours, 1, 48)),
      max_r_(max_radius_m.value_or(6.0 * model.range_m)),
      id_(next_id_.fetch_add(1) + 1) {
  if (points_.empty()) return;
  double x0 = points_[0].x_m, x1 = x0, y0 = points_[0].y_m, y1 = y0;
  for (const auto& p : points_) {
    x0 = std::min(x0, p.x_m);
    x1 = std::max(x1, p.x_m);
    y0 = std::min(y0, p.y_m);
    y1 = std::max(y1, p.y_m);
  }
  // About 4 points a bucket, never more than 1024² buckets.
  const double area = std::max((x1 - x0) * (y1 - y0), 1.0);
  bcell_ = std::max({std::sqrt(4.0 * area / static_cast<double>(points_.size())), 1.0,
                     std::max(x1 - x0, y1 - y0) / 1024.0});
  bx0_ = x0;
  by0_ = y0;
  bnx_ = static_cast<int>((x1 - x0) / bcell_) + 1;
  bny_ = static_cast<int>((y1 - y0) / bcell_) + 1;
  std::vector<std::uint32_t> cell_of(points_.size());
  bucket_start_.assign(static_cast<std::size_t>(bnx_) * static_cast<std::size_t>(bny_) + 1, 0);
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const int cx = std::min(bnx_ - 1, static_cast<int>((points_[i].x_m - bx0_) / bcell_));
    const int cy = std::min(bny_ - 1, static_cast<int>((points_[i].y_m - by0_) / bcell_));
    cell_of[i] = static_cast<std::uint32_t>(cy * bnx_ + cx);
    ++bucket_start_[cell_of[i] + 1];
  }
  for (std::size_t c = 1; c < bucket_start_.size(); ++c) bucket_start_[c] += bucket_start_[c - 1];
  bucket_items_.resize(points_.size());
  std::vector<std::uint32_t> fill(bucket_start_.begin(), bucket_start_.end() - 1);
  for (std::size_t i = 0; i < points_.size(); ++i)
    bucket_items_[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
}

void LocalKriging::nearest(double x, double y, std::vector<std::pair<double, std::uint32_t>>& out) const {
  out.clear();
  const auto k = static_cast<std::size_t>(k_);
  const int cx = static_cast<int>(std::floor((x - bx0_) / bcell_));
  const int cy = static_cast<int>(std::floor((y - by0_) / bcell_));
  // Distance from (x, y) to the bucket rectangle: rings start where the point's own bucket would be.
  const int ring0 = std::max({0, -cx, cx - (bnx_ - 1), -cy, cy - (bny_ - 1)});
  const double max2 = max_r_ * max_r_;
  const int max_ring = ring0 + static_cast<int>(max_r_ / bcell_) + 2;
  auto worse = [](const auto& a, const auto& b) { return a.first < b.first; };  // max-heap on distance
  for (int ring = ring0; ring <= max_ring; ++ring) {
    // Every point in this ring or beyond is at least (ring − 1)·bcell away.
    const double bound = std::max(0, ring - 1) * bcell_;
    if (bound * bound > max2) break;
    if (out.size() == k && bound * bound > out.front().first) break;
    for (int j = cy - ring; j <= cy + ring; ++j) {
      if (j < 0 || j >= bny_) continue;
      const bool edge_row = j == cy - ring || j == cy + ring;
      for (int i = cx - ring; i <= cx + ring; i += edge_row ? 1 : 2 * ring) {
        if (i >= 0 && i < bnx_) {
          const auto c = static_cast<std::size_t>(j * bnx_ + i);
          for (std::uint32_t s = bucket_start_[c]; s < bucket_start_[c + 1]; ++s) {
            const std::uint32_t p = bucket_items_[s];
            const double dx = points_[p].x_m - x, dy = points_[p].y_m - y, d2 = dx * dx + dy * dy;
            if (d2 > max2) continue;
            if (out.size() < k) {
              out.emplace_back(d2, p);
              std::push_heap(out.begin(), out.end(), worse);
            } else if (d2 < out.front().first) {
              std::pop_heap(out.begin(), out.end(), worse);
              out.back() = {d2, p};
              std::push_heap(out.begin(), out.end(), worse);
            }
          }
        }
        if (ring == 0) break;
      }
    }
  }
}

LocalKriging::Estimate LocalKriging::at(double x, double y) const {
  // Neighbouring places often share their neighbours (a grid row over sparse walks): the last
  // factorisation is kept per thread and reused when the set is the same.
  struct Factor {
    std::uint64_t owner = 0;  // LocalKriging::id_ (addresses are reused, ids never)
    std::vector<std::uint32_t> ids;
    std::array<double, 48 * 48> L;
  };
  thread_local std::vector<std::pair<double, std::uint32_t>> nb;
  thread_local Factor f;
  nearest(x, y, nb);
  const std::size_t n = nb.size();
  if (n == 0) return {mean_, model_.sill_db2};
  std::sort(nb.begin(), nb.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  bool same = f.owner == id_ && f.ids.size() == n;
  for (std::size_t i = 0; same && i < n; ++i) same = f.ids[i] == nb[i].second;
  auto& K = f.L;
  if (!same) {
    f.owner = id_;
    f.ids.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      f.ids[i] = nb[i].second;
      const KrigingPoint& pi = points_[nb[i].second];
      for (std::size_t j = 0; j < i; ++j) {
        const KrigingPoint& pj = points_[nb[j].second];
        const double dx = pi.x_m - pj.x_m, dy = pi.y_m - pj.y_m;
        K[i * 48 + j] = model_.covariance(std::sqrt(dx * dx + dy * dy));
      }
      K[i * 48 + i] = model_.sill_db2 + pi.noise_db2;
    }
    // Cholesky in place (lower triangle).
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j <= i; ++j) {
        double s = K[i * 48 + j];
        for (std::size_t m = 0; m < j; ++m) s -= K[i * 48 + m] * K[j * 48 + m];
        if (i == j) {
          K[i * 48 + i] = std::sqrt(std::max(s, 1e-9));
        } else {
          K[i * 48 + j] = s / K[j * 48 + j];
        }
      }
    }
  }
  // w = K⁻¹ c by forward then backward substitution.
  std::array<double, 48> w;
  for (std::size_t i = 0; i < n; ++i) {
    double s = model_.covariance(std::sqrt(nb[i].first));
    for (std::size_t m = 0; m < i; ++m) s -= K[i * 48 + m] * w[m];
    w[i] = s / K[i * 48 + i];
  }
  double var_reduction = 0;
  for (std::size_t i = 0; i < n; ++i) var_reduction += w[i] * w[i];  // cᵀK⁻¹c = |L⁻¹c|²
  for (std::size_t i = n; i-- > 0;) {
    double s = w[i];
    for (std::size_t m = i + 1; m < n; ++m) s -= K[m * 48 + i] * w[m];
    w[i] = s / K[i * 48 + i];
  }
  double est = mean_;
  for (std::size_t i = 0; i < n; ++i) est += w[i] * (points_[nb[i].second].value_dbm - mean_);
  return {est, std::max(model_.sill_db2 - var_reduction, 0.0)};
}

double LocalKriging::equivalent_distance_m(double var) const {
  const double s = model_.sill_db2;
  if (!(var < s)) return std::numeric_limits<double>::infinity();
  const double q = (s - var) * (s + model_.nugget_db2) / (s * s);
  return q >= 1.0 ? 0.0 : -0.5 * model_.range_m * std::log(q);
}

}  // namespace wifixr::assets
