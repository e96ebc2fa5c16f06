/// @brief The OpenXR 1.0 core interaction profile table, built from data/interaction_profiles.json.
///
/// One data file (embedded at build time) lists each profile, the top-level user paths it is valid
/// for and, per user path, its component paths with their types. The runtime uses it for the
/// binding checks of xrSuggestInteractionProfileBindings, to choose which component a parent path
/// (".../input/trigger") stands for, and to drop bindings whose type an action cannot read.
/// Component paths are kept without their leading '/' ("input/trigger/value"), as actions.cpp
/// splits binding paths into user path + component.
#pragma once

#include <openxr/openxr.h>

#include <map>
#include <string>
#include <vector>

namespace wifixr::sim {

enum class ComponentType { kBoolean, kFloating, kVector2f, kPose, kVibration };

struct ProfileComponent {
  std::string path;  ///< "input/trigger/value", "output/haptic"
  ComponentType type = ComponentType::kBoolean;
};

struct InteractionProfile {
  std::string path;  ///< "/interaction_profiles/khr/simple_controller"
  std::string name;  ///< localized name ("Simple Controller")
  std::vector<std::string> user_paths;
  std::map<std::string, std::vector<ProfileComponent>> components;  ///< per user path, in file order

  bool allows(const std::string& user_path) const;
  /// The listed component itself, or nullptr.
  const ProfileComponent* find(const std::string& user_path, const std::string& component) const;
  /// A binding the spec's path rules accept: a listed component, or the parent identifier of
  /// listed ones ("input/trigger" for "input/trigger/value"), which the runtime resolves.
  bool accepts(const std::string& user_path, const std::string& component) const;
  /// The component an action of type `want` reads through `component`: the listed one when its
  /// type fits, else for a parent the best-fitting child (click, then value, for booleans; value,
  /// then click, for floats; pose for poses). nullptr when nothing fits.
  const ProfileComponent* resolve(const std::string& user_path, const std::string& component,
                                  XrActionType want) const;
};

struct ProfileTable {
  std::vector<std::string> top_level_user_paths;  ///< every top-level /user path the spec names
  std::vector<InteractionProfile> profiles;       ///< preference order
};

/// Parses a table; throws std::runtime_error naming what is wrong (unknown type, user path a
/// profile does not declare, component not under input/ or output/...).
ProfileTable parse_profile_table(const std::string& json_text);
/// The embedded table, parsed on first use.
const ProfileTable& profile_table();
const InteractionProfile* find_profile(const std::string& path);
bool is_top_level_user_path(const std::string& path);
/// Splits "/user/hand/left/input/select/click" into "/user/hand/left" and "input/select/click"
/// using the table's top-level user paths; false when no top-level path prefixes it.
bool split_user_path(const std::string& full, std::string& user_path, std::string& component);
/// Whether an action of `action` type may read a source of `source` type (the spec's conversions:
/// boolean <-> float, otherwise the same type).
bool type_compatible(XrActionType action, ComponentType source);

}  // namespace wifixr::sim
