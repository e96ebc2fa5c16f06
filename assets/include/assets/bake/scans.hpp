/// @brief Survey samples regrouped as scans: what one receiver heard at one time and place, the
/// per-network value of each scan, and the receivers' gain offsets.
///
/// A *scan* is the set of rows one file logged with the same FirstSeen time and the same fix
/// (WiGLE writes one row per BSSID heard). A network's *scan value* is the strongest RSSI of
/// its BSSIDs in that scan: what a client there would associate with (design decision, the
/// layers' own definition). A scan that heard other networks but none of this one's BSSIDs is
/// a *non-detection* of it: its signal there was probably below the receiver's sensitivity,
/// or the scan missed it.
///
/// *Devices* are the receivers (phones): files whose version line names the same `model` are
/// one device; a file without a model is a device of its own. Phones differ by a few dB for
/// the same AP at the same place; `estimate_device_offsets` measures that from BSSIDs two
/// devices heard close together. Positions are ENU metres; values dBm.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "assets/survey/networks.hpp"
#include "assets/survey/sample.hpp"

namespace wifixr::assets {

struct Scan {
  std::uint32_t file_index = 0;
  std::uint32_t device = 0;  ///< index into ScanTable::devices
  std::int64_t time_unix_s = 0;
  double x_m = 0.0, y_m = 0.0;  ///< ENU, mean of the scan's rows (they share one fix)
  std::uint32_t line = 0;       ///< first row's line in its file (for messages)
};

/// One network's value in one scan.
struct ScanValue {
  std::uint32_t scan = 0;  ///< index into ScanTable::scans
  float dbm = 0.0f;        ///< strongest of the network's BSSIDs in that scan, as logged
};

struct ScanTable {
  std::vector<Scan> scans;
  std::vector<std::string> devices;        ///< device names ("SM-G960U", "file survey3.csv")
  std::vector<std::uint32_t> file_device;  ///< file index → device index
  /// heard[n]: the scans in which network n (NetworkSet order) was heard, by scan index.
  std::vector<std::vector<ScanValue>> heard;
};

/// WiGLE's app writes a row for a BSSID when it is first seen and then only when its reading
/// changed (by several dB, or after a long move): a scan's rows are a small subset of what the
/// phone heard, and its strongest *logged* value is often well below the strongest signal there.
/// A hold lets a BSSID's last row count in the later scans of the same file while they are
/// within `seconds` and `metres` of it (until the BSSID's next row): what the phone was still
/// hearing. Zero (the default) keeps the scans as logged.
struct ReadingHold {
  double seconds = 0.0;
  double metres = 0.0;
  [[nodiscard]] bool on() const { return seconds > 0.0 && metres > 0.0; }
};

/// Device name of each file: its `model` when given, else "file <name>".
std::vector<std::string> device_names(const std::vector<std::string>& file_models,
                                      const std::vector<std::string>& file_names);

/// Builds the scans of `samples` (ENU positions in `enu`, same order) for `networks`.
/// `device_of_file[f]` names file f's device (device_names); files beyond it are their own.
/// With `hold` on, a network's scan value also takes its BSSIDs' held readings (ReadingHold).
ScanTable build_scans(const std::vector<Sample>& samples, const std::vector<std::array<double, 2>>& enu,
                      const NetworkSet& networks, const std::vector<std::string>& device_of_file,
                      ReadingHold hold = {});

/// Gain offset (dB) of each device of `table`: a device's readings are its offset above the
/// devices' mean for the same AP at the same place. Measured from pairs of rows of one BSSID
/// logged by two devices within `radius_m` of each other (median difference per device pair,
/// then least squares over pairs with the offsets summing to zero). Devices that share no
/// BSSID with another get 0. Subtract a device's offset from its readings to correct them.
std::vector<double> estimate_device_offsets(const std::vector<Sample>& samples,
                                            const std::vector<std::array<double, 2>>& enu,
                                            const ScanTable& table, const NetworkSet& networks,
                                            double radius_m = 10.0);

}  // namespace wifixr::assets
