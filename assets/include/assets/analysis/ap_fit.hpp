/// @brief Access-point estimates from survey samples: a robust log-distance fit per BSSID.
///
/// Model per BSSID (ENU metres, receiver plane z = 0, the AP `ap_height_above_receiver_m` above):
///   RSSI_k = P1 − 10·n·log10(d_k),  d_k = max(1, √((x_k−x)² + (y_k−y)² + h²))
/// with unknowns position (x, y), P1 = RSSI at 1 m (dBm) and path-loss exponent n ∈ [1.5, 6].
/// With `walls` given (the planner's building footprints and loss parameters) the wall and
/// indoor losses of the AP→sample ray (survey/propagation.hpp) are added to the model, so a
/// wall-shadowed sample is not mistaken for a far one; without, walls show up as a larger n /
/// lower P1. The fit is robust:
/// iteratively reweighted least squares with Huber weights (δ = 1.345 σ, σ = 1.4826 · MAD of the
/// residuals), a coarse grid search for the position followed by a shrinking pattern search,
/// and (P1, n) solved in closed form for each candidate position.
/// Uncertainty: the 1σ semi-major axis of the position covariance σ²(JᵀWJ)⁻¹ of the final fit
/// (a statement about noise, not about model error such as walls or GPS bias).
#pragma once

#include <cstddef>
#include <glm/vec2.hpp>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "assets/geo/enu_frame.hpp"
#include "assets/survey/propagation.hpp"
#include "assets/survey/sample.hpp"
#include "common/result.hpp"

namespace wifixr::assets {

struct ApFitOptions {
  std::size_t min_samples = 30;             ///< BSSIDs with fewer samples are not fitted
  double ap_height_above_receiver_m = 2.0;  ///< h above
  double search_margin_m = 50.0;            ///< the AP lies within this of the strongest 5 % of samples' box
  std::size_t coarse_max_samples = 600;     ///< the coarse grid search uses a strided subset
  std::size_t max_samples = 5000;           ///< the refinement too, beyond this many
  /// Weight of the prior n ≈ prior_exponent, as a multiple of the data's own weight on n
  /// (0: n free in [1.5, 6]). Position and n trade off on real campuses (walls flatten the
  /// falloff near a building), so a moderate prior keeps the position honest.
  double exponent_prior_weight = 0.0;
  double prior_exponent = 2.5;
  int threads = 2;
  const PropagationModel* walls = nullptr;  ///< optional; observed, must outlive the call
};

struct ApEstimate {
  Bssid bssid = 0;
  std::string ssid;
  Band band = Band::kUnknown;
  int channel = 0;
  int frequency_mhz = 0;
  glm::dvec2 position_m{0.0};  ///< ENU metres in the frame passed in
  double uncertainty_m = 0.0;  ///< 1σ semi-major axis of the position, metres
  double p1m_dbm = 0.0;        ///< fitted RSSI at 1 m
  double exponent = 2.0;       ///< fitted path-loss exponent n
  double residual_db = 0.0;    ///< robust σ of the residuals (1.4826 · MAD), dB
  std::size_t samples = 0;
};

/// Fits every BSSID with at least `min_samples` samples; ordered by BSSID. Samples are placed
/// in `frame` (ENU). Deterministic.
std::vector<ApEstimate> estimate_access_points(const std::vector<Sample>& samples, const EnuFrame& frame,
                                               const ApFitOptions& options = {});

/// One BSSID's fit from ENU points (x, y) and RSSI (dBm); fails with fewer than 4 points.
/// `frequency_mhz` picks the wall loss (2.4 vs 5 GHz) when options.walls is set.
Result<ApEstimate> fit_access_point(const std::vector<glm::dvec2>& points_m,
                                    const std::vector<double>& rssi_dbm, const ApFitOptions& options = {},
                                    int frequency_mhz = 2437);

/// Estimates as JSON (position also as lat/lon in `frame`; as a value, or its text indented by 2)
/// and CSV.
nlohmann::ordered_json ap_estimates_json_object(const std::vector<ApEstimate>& aps, const EnuFrame& frame);
std::string ap_estimates_json(const std::vector<ApEstimate>& aps, const EnuFrame& frame);
std::string ap_estimates_csv(const std::vector<ApEstimate>& aps, const EnuFrame& frame);

}  // namespace wifixr::assets
