// @brief Path file parser and time-based sampling.
#include "path_script.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "common/parse.hpp"
#include "common/read_file.hpp"
#include "pose_math.hpp"

namespace wifixr::sim {
namespace {

bool parse_floats(const std::string& text, float* out, size_t n) {
  size_t start = 0;
  for (size_t i = 0; i < n; ++i) {
    size_t comma = text.find(',', start);
    bool last = i + 1 == n;
    if (last != (comma == std::string::npos)) return false;
    std::string part = text.substr(start, last ? std::string::npos : comma - start);
    const auto v = parse_number<double>(part);
    if (!v) return false;
    out[i] = static_cast<float>(*v);
    start = comma + 1;
  }
  return true;
}

// Applies one key=value to `st`; returns an empty string or the reason it failed.
std::string apply(TrackedState& st, const std::string& key, const std::string& value) {
  size_t dot = key.find('.');
  if (dot == std::string::npos) return "key '" + key + "' has no '<part>.' prefix";
  std::string part = key.substr(0, dot), field = key.substr(dot + 1);
  XrPosef* pose = nullptr;
  HandInput* hand = nullptr;
  if (part == "head") {
    pose = &st.head_pose_stage;
  } else if (part == "left" || part == "right") {
    hand = &st.hands[part == "left" ? 0 : 1];
    pose = &hand->grip_pose_stage;
  } else {
    return "unknown part '" + part + "' (expected head, left or right)";
  }
  float v[4];
  if (field == "pos") {
    if (!parse_floats(value, v, 3)) return "'" + key + "' needs x,y,z numbers, got '" + value + "'";
    pose->position = {v[0], v[1], v[2]};
    return {};
  }
  if (field == "rot") {
    if (!parse_floats(value, v, 4)) return "'" + key + "' needs x,y,z,w numbers, got '" + value + "'";
    XrQuaternionf q{v[0], v[1], v[2], v[3]};
    if (std::abs(quat_norm(q) - 1.0f) > 0.01f) return "'" + key + "' is not a unit quaternion";
    pose->orientation = quat_normalized(q);
    return {};
  }
  if (field == "yaw_deg") {
    if (!parse_floats(value, v, 1)) return "'" + key + "' needs one number, got '" + value + "'";
    pose->orientation = quat_axis_angle({0, 1, 0}, v[0] * 3.14159265358979f / 180.0f);
    return {};
  }
  if (!hand) return "unknown head field '" + field + "'";
  if (field == "trigger" || field == "squeeze") {
    if (!parse_floats(value, v, 1) || v[0] < 0.0f || v[0] > 1.0f)
      return "'" + key + "' needs a number in [0, 1], got '" + value + "'";
    (field == "trigger" ? hand->trigger : hand->squeeze) = v[0];
    return {};
  }
  if (field == "stick") {
    if (!parse_floats(value, v, 2) || std::abs(v[0]) > 1.0f || std::abs(v[1]) > 1.0f)
      return "'" + key + "' needs x,y in [-1, 1], got '" + value + "'";
    hand->stick = {v[0], v[1]};
    return {};
  }
  bool* button = nullptr;
  if (field == "select")
    button = &hand->select;
  else if (field == "menu")
    button = &hand->menu;
  else if (field == "system")
    button = &hand->system;
  else if (field == "a")
    button = &hand->a;
  else if (field == "b")
    button = &hand->b;
  else if (field == "x")
    button = &hand->x;
  else if (field == "y")
    button = &hand->y;
  else if (field == "stick_click")
    button = &hand->stick_click;
  else if (field == "trigger_touch")
    button = &hand->trigger_touch;
  else if (field == "stick_touch")
    button = &hand->stick_touch;
  if (!button) return "unknown controller field '" + field + "'";
  if (value != "0" && value != "1") return "'" + key + "' needs 0 or 1, got '" + value + "'";
  *button = value == "1";
  return {};
}

}  // namespace

bool load_path_script(const std::string& path, const TrackedState& rest, std::vector<PathSample>& out,
                      std::string& error) {
  out.clear();
  // Regular files only, capped (a FIFO or /dev/zero as --path read forever).
  auto text = wifixr::read_file(path, "path file");
  if (!text.ok()) {
    error = text.error().message();
    return false;
  }
  std::istringstream in(std::move(text.value()));
  TrackedState cur = rest;
  std::string line;
  size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream tokens(line);
    std::string tok;
    if (!(tokens >> tok)) continue;
    auto where = path + ":" + std::to_string(line_no) + ": ";
    const double t = parse_number<double>(tok).value_or(-1.0);
    if (t < 0) {
      error = where + "the line must start with a time in seconds >= 0, got '" + tok + "'";
      return false;
    }
    if (!out.empty() && t < out.back().t_s) {
      error = where + "time " + tok + " is earlier than the previous sample's";
      return false;
    }
    while (tokens >> tok) {
      size_t eq = tok.find('=');
      if (eq == std::string::npos || eq == 0) {
        error = where + "expected key=value, got '" + tok + "'";
        return false;
      }
      if (auto why = apply(cur, tok.substr(0, eq), tok.substr(eq + 1)); !why.empty()) {
        error = where + why;
        return false;
      }
    }
    out.push_back({t, cur});
  }
  if (in.bad()) {
    error = path + ": read error";
    return false;
  }
  if (out.empty()) {
    error = path + ": the path file has no samples";
    return false;
  }
  return true;
}

TrackedState sample_by_time(const std::vector<PathSample>& samples, double t_s) {
  if (samples.empty()) return {};
  if (t_s <= samples.front().t_s) return samples.front().state;
  if (t_s >= samples.back().t_s) return samples.back().state;
  size_t i = 1;
  while (samples[i].t_s < t_s) ++i;
  const PathSample& a = samples[i - 1];
  const PathSample& b = samples[i];
  float f = b.t_s > a.t_s ? static_cast<float>((t_s - a.t_s) / (b.t_s - a.t_s)) : 1.0f;
  TrackedState s = a.state;  // buttons keep the earlier sample's values
  s.head_pose_stage = pose_lerp(a.state.head_pose_stage, b.state.head_pose_stage, f);
  for (size_t h = 0; h < 2; ++h) {
    const HandInput& ha = a.state.hands[h];
    const HandInput& hb = b.state.hands[h];
    s.hands[h].grip_pose_stage = pose_lerp(ha.grip_pose_stage, hb.grip_pose_stage, f);
    s.hands[h].trigger = ha.trigger + (hb.trigger - ha.trigger) * f;
    s.hands[h].squeeze = ha.squeeze + (hb.squeeze - ha.squeeze) * f;
    s.hands[h].stick = {ha.stick.x + (hb.stick.x - ha.stick.x) * f,
                        ha.stick.y + (hb.stick.y - ha.stick.y) * f};
  }
  return s;
}

}  // namespace wifixr::sim
