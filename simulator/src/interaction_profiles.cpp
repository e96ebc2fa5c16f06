// @brief Parses the embedded interaction profile table and answers path questions about it.
#include "interaction_profiles.hpp"

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "interaction_profiles_data.hpp"

namespace wifixr::sim {
namespace {

ComponentType type_of(const std::string& s, const std::string& where) {
  if (s == "boolean") return ComponentType::kBoolean;
  if (s == "float") return ComponentType::kFloating;
  if (s == "vector2f") return ComponentType::kVector2f;
  if (s == "pose") return ComponentType::kPose;
  if (s == "vibration") return ComponentType::kVibration;
  throw std::runtime_error(where + ": unknown component type '" + s + "'");
}

void add_components(InteractionProfile& p, const std::string& user, const nlohmann::json& obj) {
  const std::string where = p.path + " " + user;
  if (!obj.is_object()) throw std::runtime_error(where + ": components must be an object");
  auto& list = p.components[user];
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    const std::string& key = it.key();
    if (key.rfind("/input/", 0) != 0 && key.rfind("/output/", 0) != 0)
      throw std::runtime_error(where + ": component '" + key + "' is not under /input or /output");
    if (!it->is_string()) throw std::runtime_error(where + ": the type of '" + key + "' must be a string");
    list.push_back({key.substr(1), type_of(it->get<std::string>(), where + key)});
  }
}

bool is_parent_of(const std::string& parent, const std::string& child) {
  return child.size() > parent.size() && child.compare(0, parent.size(), parent) == 0 &&
         child[parent.size()] == '/';
}

}  // namespace

bool InteractionProfile::allows(const std::string& user_path) const {
  for (const auto& u : user_paths)
    if (u == user_path) return true;
  return false;
}

const ProfileComponent* InteractionProfile::find(const std::string& user_path,
                                                 const std::string& component) const {
  auto it = components.find(user_path);
  if (it == components.end()) return nullptr;
  for (const auto& c : it->second)
    if (c.path == component) return &c;
  return nullptr;
}

bool InteractionProfile::accepts(const std::string& user_path, const std::string& component) const {
  if (find(user_path, component)) return true;
  // Parent identifiers: exactly "input/<identifier>" with listed children.
  if (component.rfind("input/", 0) != 0 || component.find('/', 6) != std::string::npos ||
      component.size() <= 6)
    return false;
  auto it = components.find(user_path);
  if (it == components.end()) return false;
  for (const auto& c : it->second)
    if (is_parent_of(component, c.path)) return true;
  return false;
}

const ProfileComponent* InteractionProfile::resolve(const std::string& user_path,
                                                    const std::string& component, XrActionType want) const {
  if (const ProfileComponent* c = find(user_path, component))
    return type_compatible(want, c->type) ? c : nullptr;
  if (!accepts(user_path, component)) return nullptr;
  std::vector<const char*> order;
  switch (want) {
    case XR_ACTION_TYPE_BOOLEAN_INPUT:
      order = {"click", "value", "force"};
      break;
    case XR_ACTION_TYPE_FLOAT_INPUT:
      order = {"value", "force", "click"};
      break;
    case XR_ACTION_TYPE_POSE_INPUT:
      order = {"pose"};
      break;
    default:
      return nullptr;  // vector2f parents are listed themselves; outputs have no children
  }
  for (const char* leaf : order)
    if (const ProfileComponent* c = find(user_path, component + "/" + leaf);
        c && type_compatible(want, c->type))
      return c;
  return nullptr;
}

ProfileTable parse_profile_table(const std::string& json_text) {
  nlohmann::json doc = nlohmann::json::parse(json_text);
  ProfileTable t;
  for (const auto& u : doc.at("top_level_user_paths")) t.top_level_user_paths.push_back(u.get<std::string>());
  for (const auto& jp : doc.at("profiles")) {
    InteractionProfile p;
    p.path = jp.at("path").get<std::string>();
    p.name = jp.at("name").get<std::string>();
    if (p.path.rfind("/interaction_profiles/", 0) != 0)
      throw std::runtime_error("profile '" + p.path + "' is not under /interaction_profiles/");
    for (const auto& u : jp.at("user_paths")) {
      std::string user = u.get<std::string>();
      bool known = false;
      for (const auto& tl : t.top_level_user_paths) known = known || tl == user;
      if (!known) throw std::runtime_error(p.path + ": '" + user + "' is not a top-level user path");
      p.user_paths.push_back(user);
    }
    for (const auto& user : p.user_paths) add_components(p, user, jp.at("components"));
    if (jp.contains("only")) {
      for (auto it = jp["only"].begin(); it != jp["only"].end(); ++it) {
        if (!p.allows(it.key()))
          throw std::runtime_error(p.path + ": 'only' names undeclared '" + it.key() + "'");
        add_components(p, it.key(), *it);
      }
    }
    t.profiles.push_back(std::move(p));
  }
  return t;
}

const ProfileTable& profile_table() {
  static const ProfileTable table = parse_profile_table(kInteractionProfilesJson);
  return table;
}

const InteractionProfile* find_profile(const std::string& path) {
  for (const auto& p : profile_table().profiles)
    if (p.path == path) return &p;
  return nullptr;
}

bool is_top_level_user_path(const std::string& path) {
  for (const auto& u : profile_table().top_level_user_paths)
    if (u == path) return true;
  return false;
}

bool split_user_path(const std::string& full, std::string& user_path, std::string& component) {
  for (const auto& u : profile_table().top_level_user_paths)
    if (is_parent_of(u, full)) {
      user_path = u;
      component = full.substr(u.size() + 1);
      return true;
    }
  return false;
}

bool type_compatible(XrActionType action, ComponentType source) {
  switch (action) {
    case XR_ACTION_TYPE_BOOLEAN_INPUT:
    case XR_ACTION_TYPE_FLOAT_INPUT:
      return source == ComponentType::kBoolean || source == ComponentType::kFloating;
    case XR_ACTION_TYPE_VECTOR2F_INPUT:
      return source == ComponentType::kVector2f;
    case XR_ACTION_TYPE_POSE_INPUT:
      return source == ComponentType::kPose;
    case XR_ACTION_TYPE_VIBRATION_OUTPUT:
      return source == ComponentType::kVibration;
    default:
      return false;
  }
}

}  // namespace wifixr::sim
