/// @brief Pins with notes (issue 19, item 1): places a planner marks on the campus, each with a
/// category, a note, the time, every shown network's dBm there and the what-if in force; kept in
/// the scene folder as `pins.geojson` (docs/PLANNER.md, "Pins"). CPU only; the walkthrough's
/// panel and `wifixr report` share this code.
///
/// Frames and units: a pin is stored in the file as WGS84 ([lon_deg, lat_deg, height_m], RFC
/// 7946 order, ellipsoidal height in metres). In memory it carries both that geodetic position
/// and its ENU position (metres, +x east, +y north, +z up) in the frame of the scene manifest's
/// origin; read_pins() derives the ENU position from the file's WGS84 with the frame it is given,
/// so the file does not depend on the origin and never holds two positions that could disagree.
#pragma once

#include <array>
#include <chrono>
#include <filesystem>
#include <glm/vec3.hpp>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "assets/geo/enu_frame.hpp"
#include "common/result.hpp"

namespace wifixr::assets {

struct SceneManifest;

/// What a pin marks, chosen on the panel. The file names (pin_category_name) are stable: they are
/// written into pins.geojson and must never change meaning.
enum class PinCategory { kDeadZone, kInterference, kApCandidate, kOther };

/// Every category, in panel and legend order.
inline constexpr std::array<PinCategory, 4> kPinCategories = {
    PinCategory::kDeadZone, PinCategory::kInterference, PinCategory::kApCandidate, PinCategory::kOther};

/// "dead_zone", "interference", "ap_candidate", "other" (the file's words).
std::string_view pin_category_name(PinCategory c);
/// "dead zone", "interference", "AP candidate", "other" (for tables and legends).
std::string_view pin_category_label(PinCategory c);
/// The category a file name stands for; nullopt for anything else (case matters).
std::optional<PinCategory> parse_pin_category(std::string_view name);

/// One pin. A plain value: copyable, no references into a scene.
struct Pin {
  glm::dvec3 position_enu_m{0.0};  ///< ENU metres in the scene origin's frame (z: height above it)
  GeoPoint position_geo;           ///< the same place in WGS84 (what the file holds)
  std::string created_utc;         ///< UTC ISO-8601 to the second, "2026-12-22T04:30:00Z"
  PinCategory category = PinCategory::kOther;
  std::string note;                   ///< free UTF-8 text, may be empty
  std::map<std::string, double> dbm;  ///< network key ("SSID/chN") → RSSI in dBm there; may be empty
  /// The what-if in force when the pin was dropped ("" = none): each accepted change as
  /// assets::describe() writes it (what_if.hpp), several joined by "; ".
  std::string what_if;

  bool operator==(const Pin& o) const;
};

/// `t` as UTC ISO-8601 to the second ("2026-12-22T04:30:00Z"), the form Pin::created_utc holds.
std::string format_utc_iso8601(std::chrono::system_clock::time_point t);
/// Whether `text` is exactly that form with a real date and time (seconds 00..60).
bool is_utc_iso8601(std::string_view text);

/// A new pin at `position_enu_m` (ENU metres of `frame`), its WGS84 position computed from it and
/// `created` formatted by format_utc_iso8601. The walkthrough's probe gives the position (where
/// the pointer meets the ground or a roof) and the dBm of the shown networks there.
Pin make_pin(const EnuFrame& frame, const glm::dvec3& position_enu_m, PinCategory category, std::string note,
             std::map<std::string, double> dbm, std::string what_if,
             std::chrono::system_clock::time_point created = std::chrono::system_clock::now());

/// The pins file's name in a scene folder.
inline constexpr const char* kPinsFileName = "pins.geojson";
/// The scene's pins file: `pins.geojson` beside the manifest (SceneManifest::file's folder).
std::filesystem::path pins_path(const SceneManifest& manifest);

/// Bounds read_pins() enforces (also on what write_pins() is given): ellipsoidal height in
/// [−kMaxPinHeightM, kMaxPinHeightM] m, dBm in [kMinPinDbm, kMaxPinDbm].
inline constexpr double kMaxPinHeightM = 10000.0;
inline constexpr double kMinPinDbm = -200.0;
inline constexpr double kMaxPinDbm = 30.0;

/// Parses pins.geojson text; `name` is the file name used in messages. Strict, so that a file
/// the store would rewrite never loses anything silently. Refused, with "NAME:LINE:COLUMN: not
/// valid JSON: ..." for a syntax error, else "NAME: feature N: FIELD: reason" (N is the index in
/// `features`, from 0): anything but a FeatureCollection of Features; a geometry other than a
/// Point; coordinates that are not 2 or 3 numbers, or a latitude outside [−90, 90], longitude
/// outside [−180, 180] or height outside the bound; a missing or ill-typed property
/// (`category` one of the four names, `note` and `what_if` strings, `created` UTC ISO-8601,
/// `dbm` an object of numbers); unknown members. A Point with two coordinates stands at the
/// origin's height (ENU z = 0), as a GIS tool that writes 2D points means it.
Result<std::vector<Pin>> parse_pins(const std::string& name, const std::string& text, const EnuFrame& frame);

/// Reads `path` (common/read_file.hpp: a regular file of at most 16 MiB) and parses it; errors
/// name the path. A missing file is an Error of kind kNotFound.
Result<std::vector<Pin>> read_pins(const std::filesystem::path& path, const EnuFrame& frame);

/// The pins as pins.geojson text: members in a fixed order, coordinates [lon, lat, height] as
/// shortest round-trip decimals, so parse_pins(pins_geojson(p)) gives back p's WGS84 positions,
/// texts and dBm exactly (ENU recomputed from WGS84) and writing what was read gives the same
/// bytes. Fails (naming the pin, from 0) on a pin read_pins would refuse.
Result<std::string> pins_geojson(const std::vector<Pin>& pins);
/// Writes pins_geojson(pins) to `path` atomically (common/atomic_file.hpp): the old file stays
/// whole until the new one has been written.
Status write_pins(const std::filesystem::path& path, const std::vector<Pin>& pins);

/// The pins of one scene folder, for the walkthrough: loads pins.geojson when it exists and
/// rewrites it atomically after every add or remove.
///
/// A broken file is never overwritten: once a load has failed (bad JSON, a bad feature, not a
/// regular file) the store holds no pins, load_error() says why (file, line or feature, reason)
/// and every add/remove is refused with that message, until the user either fixes the file and
/// calls reload(), or calls set_aside_broken_file() (the broken file is renamed, not deleted).
/// The store also refuses to write when the file changed on disk since the store last read or
/// wrote it (an edit made while the app runs); reload() takes the edit in.
///
/// Not thread-safe: one owner (the walkthrough's frame thread) calls it. Writes are small
/// (a few kB), so they run inline.
class PinStore {
 public:
  /// Opens the store for `file` (normally pins_path(manifest)); `frame` is the scene's ENU frame.
  /// Never fails: a missing file is an empty store, any other failure is load_error().
  static PinStore open(std::filesystem::path file, EnuFrame frame);

  [[nodiscard]] const std::filesystem::path& file() const { return file_; }
  [[nodiscard]] const std::vector<Pin>& pins() const { return pins_; }
  /// Why the last load failed; nullopt when the store is usable.
  [[nodiscard]] const std::optional<Error>& load_error() const { return load_error_; }
  /// False while load_error() is set: add/remove are refused.
  [[nodiscard]] bool writable() const { return !load_error_.has_value(); }

  /// Appends `pin` and writes the file. On failure (not writable, changed on disk, write
  /// refused) the store is as before and the file untouched.
  Status add(Pin pin);
  /// Removes pins()[index] and writes the file; an index out of range is refused. Same
  /// guarantees as add().
  Status remove(std::size_t index);
  /// Reads the file again (after the user fixed it or edited it): on success its pins replace
  /// the store's and any load error is cleared; on failure the store becomes not writable.
  Status reload();
  /// Resolves a failed load by keeping the broken file as `pins.geojson.broken-YYYYMMDDTHHMMSSZ`
  /// beside it (renamed; its path returned) and starting with no pins. Refused when the store
  /// is writable (nothing to resolve).
  Result<std::filesystem::path> set_aside_broken_file();

 private:
  PinStore(std::filesystem::path file, EnuFrame frame) : file_(std::move(file)), frame_(std::move(frame)) {}
  Status write(const std::vector<Pin>& pins);

  std::filesystem::path file_;
  EnuFrame frame_;
  std::vector<Pin> pins_;
  std::optional<Error> load_error_;
  std::optional<std::string> on_disk_;  ///< the file's text as last read or written; nullopt: absent
};

}  // namespace wifixr::assets
