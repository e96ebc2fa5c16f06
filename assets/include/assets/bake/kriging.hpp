/// @brief Local simple kriging (Gaussian-process regression) of scan values, with a covariance
/// fitted to the survey and non-detections folded in as censored observations.
///
/// Model: a network's scan value at ENU (x, y) is y = m + f(x, y) + ε, with m a constant mean
/// (dBm), f a zero-mean Gaussian field of exponential covariance C(r) = sill·exp(−r/range) and
/// ε independent noise of variance `nugget` (fading, GPS error, device differences left after
/// correction). A prediction uses the `neighbours` nearest observations only (local kriging:
/// the far ones carry weights of exp(−r/range) ≈ 0), so a grid of G nodes costs O(G·k³)
/// whatever the number of observations. Far from every observation the estimate returns to m
/// and its variance to the sill: the estimate never swings between walk lines as a spline does.
///
/// Non-detections: a scan that did not hear the network says its value there was probably below
/// the receiver's sensitivity (or the scan missed it: scanners miss APs well above the
/// sensitivity too). `DetectionModel` gives the chance that a scan hears a signal of y dBm;
/// `censored_site` turns one miss into a Gaussian pseudo-observation (an expectation-propagation
/// site) that pulls the estimate down where the prediction says "should have been heard" and
/// is ignored where a miss is no surprise. Units: metres, dBm, dB² for variances.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace wifixr::assets {

struct CovarianceModel {
  double sill_db2 = 36.0;   ///< variance of f (dB²)
  double range_m = 30.0;    ///< e-folding distance of the correlation (m)
  double nugget_db2 = 9.0;  ///< variance of the noise ε (dB²)
  [[nodiscard]] double covariance(double r_m) const;
};

/// One observation. `noise_db2` is its own noise variance (the nugget for a detection, the site
/// variance for a censored pseudo-observation).
struct KrigingPoint {
  double x_m = 0.0, y_m = 0.0;
  double value_dbm = 0.0;
  double noise_db2 = 0.0;
};

/// Mean value (dBm) of `points`; 0 when there are none.
double mean_value_dbm(std::span<const KrigingPoint> points);

/// Fits sill, range and nugget to the pooled empirical semivariogram of several networks' values
/// (pairs within one network only; lags up to `max_lag_m` in 5 m bins, each at its pairs' mean
/// distance, weighted by pair count over lag so that the short lags a kriging estimate
/// depends on count most;
/// range by search over 5..200 m, sill and nugget by non-negative least squares for each).
/// Networks with fewer than 3 values are ignored; with no usable pairs the defaults are kept.
CovarianceModel fit_covariance(std::span<const std::vector<KrigingPoint>> networks, double max_lag_m = 150.0);

/// The chance that a scan logs a signal of y dBm: p_max / (1 + exp(−(y − sensitivity − mid) / scale)).
struct DetectionModel {
  double sensitivity_dbm = -95.0;
  double p_max = 0.85;    ///< scans miss even strong APs now and then
  double mid_db = 4.0;    ///< half of p_max this far above the sensitivity
  double scale_db = 2.0;  ///< logistic width (dB)
  [[nodiscard]] double p_detect(double y_dbm) const;
};

/// The Gaussian site (value, variance) that stands for "this scan did not hear it" at a place
/// where the estimate was N(mean, var) (var of y, noise included). nullopt when the miss adds
/// (almost) nothing: a site variance above `max_var_db2`.
std::optional<KrigingPoint> censored_site(double x_m, double y_m, double mean_dbm, double var_db2,
                                          const DetectionModel& detection, double max_var_db2 = 1e4);

class LocalKriging {
 public:
  /// Takes the observations; `mean_dbm` is m. Neighbours beyond `max_radius_m` (default
  /// 6·range) are not used.
  LocalKriging(std::vector<KrigingPoint> points, CovarianceModel model, double mean_dbm, int neighbours = 16,
               std::optional<double> max_radius_m = std::nullopt);

  struct Estimate {
    double mean_dbm = 0.0;
    double var_db2 = 0.0;  ///< variance of f at the place (add the nugget for a new reading)
  };
  [[nodiscard]] Estimate at(double x_m, double y_m) const;
  [[nodiscard]] const CovarianceModel& model() const { return model_; }
  [[nodiscard]] std::size_t size() const { return points_.size(); }

  /// Distance (m) at which one lone reading would leave the variance `var_db2`: how far from
  /// data a place effectively is. 0 where the data are better than one reading on the spot,
  /// +inf where nothing is known (var ≥ sill).
  [[nodiscard]] double equivalent_distance_m(double var_db2) const;

 private:
  std::vector<KrigingPoint> points_;
  CovarianceModel model_;
  double mean_ = 0.0;
  int k_ = 16;
  double max_r_ = 180.0;
  std::uint64_t id_ = 0;  // identifies this field to the per-thread factor cache in at()
  static std::atomic<std::uint64_t> next_id_;
  // Bucket grid over the points.
  double bx0_ = 0, by0_ = 0, bcell_ = 10;
  int bnx_ = 0, bny_ = 0;
  std::vector<std::uint32_t> bucket_start_, bucket_items_;
  void nearest(double x, double y, std::vector<std::pair<double, std::uint32_t>>& out) const;
};

}  // namespace wifixr::assets
