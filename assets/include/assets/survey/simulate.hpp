/// @brief Survey simulator: access points in campus buildings, a ground-truth RSSI field per
/// network, and receivers walking the campus paths, written as real WiGLE 1.6 CSV files.
///
/// Radio model (per access point, receiver at `receiver_height_m`, all ENU metres):
///   RSSI = P_tx − FSPL(1 m, f) − 10·n·log10(d / 1 m) − L_wall·(walls crossed)
///          − L_in·(metres inside buildings) − S(x, y)      [dBm]
/// with d the 3D distance, walls counted as footprint-edge crossings of the 2D ray, and S a
/// spatially correlated Gaussian shadowing field (random Fourier features of a Gaussian
/// covariance, σ = shadowing_sigma_db, correlation length shadowing_corr_m). A network's truth is
/// its strongest AP (as the bake). Logged samples add independent fading (σ = fading_sigma_db)
/// and a per-receiver gain offset, are rounded to whole dBm like WiGLE, and are only logged
/// above the sensitivity. Logged positions carry GPS error: a 2D Gaussian random walk (AR(1),
/// 30 s memory) whose 68 % radius equals the AccuracyMeters the receiver reports.
///
/// The campus comes in as plain geometry (SurveyCampus) so that the simulator does not depend
/// on how the campus was made: the synthetic campus generator, a real campus import, or a test.
#pragma once

#include <cstdint>
#include <filesystem>
#include <glm/common.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <random>
#include <string>
#include <vector>

#include "assets/bake/layers.hpp"
#include "assets/geo/enu_frame.hpp"
#include "assets/survey/propagation.hpp"
#include "common/result.hpp"

namespace wifixr::assets {

struct SurveyCampus {
  GeoPoint origin;  ///< ENU origin (the scene manifest's origin)
  double min_x_m = -300, min_y_m = -300, max_x_m = 300, max_y_m = 300;  ///< area to survey and to grid
  std::vector<CampusFootprint> buildings;
  /// Walkable polylines (ENU metres). Walkers move along them and turn at shared vertices.
  std::vector<std::vector<glm::dvec2>> paths;
};

/// A small deterministic campus for tests and the default survey until the campus generator's
/// buildings are fed in: a `blocks`×`blocks` grid of rectangular buildings separated by streets
/// (the paths), centred on `origin`, `size_m` across.
SurveyCampus default_survey_campus(GeoPoint origin = {38.9869, -76.9426, 0.0}, double size_m = 600.0,
                                   int blocks = 4);

struct SimulatedAp {
  Bssid bssid = 0;
  std::string ssid;
  std::string auth_mode;
  int channel = 0;
  int frequency_mhz = 0;
  glm::dvec3 position_m{0.0};  ///< ENU
  double tx_power_dbm = 20.0;
};

/// Where the simulated access points stand.
enum class ApDeployment {
  kFixed,   ///< the 16 BSSIDs of a fixed table (8 networks), each in a random building
  kCampus,  ///< like a real campus: indoor APs by floor area, outdoor APs at path vertices (and,
            ///< with entrance_ap_share, over entrances), each AP's radios serving "eduroam" on
            ///< 2.4 (ch 1/6/11) and 5 GHz and "UMD-Guest" on 2.4 GHz
};

/// The defaults are an ideal scanner (hears every AP above the sensitivity, phones within ±1 dB,
/// a reading a second) over the fixed table. `realistic()` behaves like the real campus walk in
/// ../shared/survey-facts.md: many APs per SSID and channel, phones a few dB apart that walk
/// together, scans every 3 s that miss APs more often the nearer they are to the sensitivity.
struct SimulationOptions {
  ApDeployment deployment = ApDeployment::kFixed;
  double indoor_ap_floor_m2 = 3000.0;  ///< kCampus: one AP per this much floor (3.5 m a floor)
  double outdoor_ap_share = 0.1;       ///< kCampus: outdoor APs, as a share of the indoor ones
  /// kCampus: APs over building entrances, as a share of the footprints: outside the wall nearest
  /// a path vertex, 1.5 m out and 3 m up, so the path in front of a building hears it unwalled.
  double entrance_ap_share = 0.0;
  /// Receivers' gain offsets, dB, drawn N(0, σ) per receiver; 0 keeps the ideal ±1 dB.
  double receiver_gain_sigma_db = 0.0;
  /// Chance a scan logs an AP of RSSI y: p_max / (1 + exp(−(y − sensitivity − mid) / scale));
  /// scale 0 is a hard cut at the sensitivity with p_max 1 (the ideal scanner).
  double detect_p_max = 1.0;
  double detect_mid_db = 0.0;
  double detect_scale_db = 0.0;
  /// Receivers walk each route side by side (one file per receiver and route, as two phones
  /// carried together), instead of sessions shared out between them.
  bool walk_together = false;
  /// Log a heard AP only as WiGLE does: the first time a file sees it, then again when its RSSI
  /// moved by `log_change_db` or the receiver by `log_move_m` since its last row (so a real file
  /// holds a few rows per BSSID, and an AP missing from a scan may well have been heard).
  bool log_changes_only = false;
  double log_change_db = 10.0;
  double log_move_m = 150.0;

  /// The preset that behaves like a real walk (see above).
  static SimulationOptions realistic();

  std::uint64_t seed = 1;
  int receivers = 2;
  int sessions = 6;  ///< sessions are shared out round-robin between receivers
  double session_s = 900.0;
  double sample_period_s = 1.0;
  double walk_speed_m_s = 1.4;
  double path_loss_exponent = 2.5;
  double wall_loss_2g4_db = 5.0;
  double wall_loss_5g_db = 8.0;
  double indoor_loss_db_per_m = 0.15;
  double shadowing_sigma_db = 4.0;
  double shadowing_corr_m = 20.0;
  double fading_sigma_db = 2.5;
  double receiver_height_m = 1.2;
  double sensitivity_dbm = -95.0;
  double truth_cell_m = 2.0;
  /// Also write truth.wfl (its cost is cells × APs propagations: a minute at 2 m for 600 APs).
  bool write_truth = true;
  std::int64_t start_unix_s = 1776160800;  ///< 2026-04-14 10:00:00 UTC
  int ble_rows_per_minute = 2;             ///< non-WiFi rows mixed in, as in real WiGLE files
};

/// A receiver's GPS: the AccuracyMeters it reports drifts in [3, 15] m (1 % of fixes are bad
/// ones reporting 30–50 m), and the position error is a unit 2D Gaussian AR(1) process (30 s
/// memory) scaled by each fix's σ, so every fix's spread matches its report: 68 % of a 2D
/// Gaussian lies within 1.51 σ, so σ = accuracy/1.51 per axis. Deterministic for a seed.
class GpsErrorModel {
 public:
  GpsErrorModel(std::uint64_t seed, double period_s);
  struct Fix {
    double accuracy_m;  ///< what the receiver reports
    double east_m;      ///< error added to the true position (ENU)
    double north_m;
  };
  Fix next();

 private:
  std::uint64_t state_[4];
  double rho_;
  double accuracy_m_ = 5.0, east_m_ = 0.0, north_m_ = 0.0;  // east/north: unit-variance state
  bool started_ = false;
  double uniform();
  double gauss();
};

/// The survey simulator's propagation parameters (its options), for PropagationModel.
PropagationParams propagation_params(const SimulationOptions& options);

/// The radio environment: APs and their shadowing fields. Deterministic for a seed.
class RadioModel {
 public:
  RadioModel(const SurveyCampus& campus, const SimulationOptions& options);
  [[nodiscard]] const std::vector<SimulatedAp>& access_points() const { return aps_; }
  /// Noise-free RSSI (dBm) of AP `ap` at ENU (x, y) and receiver height.
  [[nodiscard]] double rssi_dbm(std::size_t ap, double x_m, double y_m) const;
  /// Network key "ssid/chN" of an AP (the bake's default ssid+channel key).
  [[nodiscard]] std::string network_key(std::size_t ap) const;
  /// The deterministic part of the model (path loss + walls), shared with the planner's what-if.
  [[nodiscard]] const PropagationModel& propagation() const { return propagation_; }

 private:
  struct Wave {
    double kx, ky, phase;
  };
  void place_campus_aps(const SurveyCampus& campus, const SimulationOptions& options, std::mt19937_64& rng,
                        std::uint64_t& next_bssid);
  SimulationOptions options_;
  PropagationModel propagation_;
  std::vector<SimulatedAp> aps_;
  std::vector<std::vector<Wave>> shadow_;
};

struct SimulatedSurvey {
  std::vector<SimulatedAp> access_points;
  std::vector<std::filesystem::path> csv_files;  ///< one per session
  std::filesystem::path truth_file;  ///< truth.wfl: one layer per network; empty without write_truth
  std::uint64_t wifi_rows = 0;
};

/// Writes `out_dir/session<k>_receiver<A|B>.csv` (WiGLE 1.6) and (write_truth) `out_dir/truth.wfl`,
/// all atomically. The same campus, options and seed give byte-identical files.
Result<SimulatedSurvey> simulate_survey(const SurveyCampus& campus, const SimulationOptions& options,
                                        const std::filesystem::path& out_dir);

/// Ground-truth layers (one per network, strongest AP) on a grid over the campus area.
BakedLayers ground_truth_layers(const SurveyCampus& campus, const RadioModel& model, double cell_m,
                                int threads);

}  // namespace wifixr::assets
