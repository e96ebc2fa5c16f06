// @brief The user's own settings, persisted per user: $XDG_CONFIG_HOME/wifixr/settings.json, else
// ~/.config/wifixr/settings.json.
//
// The file (version 1; every key optional, a missing one keeps its default):
//   {"version": 1,
//    "comfort": {"vignette": true, "vignette_strength": 0.7, "teleport_fade": true,
//                "turn": "snap" | "smooth", "snap_turn_deg": 30}}
// Read once when the walkthrough starts; written atomically (common/atomic_file.hpp) whenever
// the user changes a setting on the panel's Comfort tab. A missing file means defaults. A broken
// one (not JSON, a wrong type, a value out of range, an unknown key) is never overwritten: it is
// renamed to settings.json.broken-YYYYMMDD-HHMMSS, and the warning names the file, the line and
// the reason, says defaults are used and where the file went.
#pragma once

#include <filesystem>
#include <string>

#include "comfort.hpp"
#include "common/result.hpp"

namespace wifixr::app {

struct UserSettings {
  ComfortSettings comfort;
  bool operator==(const UserSettings&) const = default;
};

/// $XDG_CONFIG_HOME/wifixr/settings.json when XDG_CONFIG_HOME is set and not empty, else
/// $HOME/.config/wifixr/settings.json; empty when neither is set (nothing is read or written).
std::filesystem::path user_settings_path();

/// Parses a settings file's text. Errors: `name`:LINE as where (LINE 1-based: of the syntax
/// error, or of the offending key's first appearance) and the reason in words.
Result<UserSettings> parse_user_settings(const std::string& name, const std::string& text);

/// The file's text for `settings` (pretty-printed, every key written).
std::string user_settings_json(const UserSettings& settings);

/// What load_user_settings() found.
struct LoadedSettings {
  UserSettings settings;            ///< the file's, or defaults
  std::string warning;              ///< empty unless the file was broken (or could not be read)
  std::filesystem::path set_aside;  ///< where a broken file was moved (empty: not moved)
  bool may_save = true;             ///< false: a broken file could not be moved away; keep it
};

/// Reads `path` (see the header comment); never fails: problems become the warning.
LoadedSettings load_user_settings(const std::filesystem::path& path);

/// Writes `settings` to `path` atomically (parent folders created).
Status save_user_settings(const std::filesystem::path& path, const UserSettings& settings);

}  // namespace wifixr::app
