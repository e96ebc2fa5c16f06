/// @brief Rigid-transform helpers on XrPosef: T_A_B maps points of frame B into frame A.
#pragma once

#include <openxr/openxr.h>

#include <cmath>

namespace wifixr::sim {

inline XrQuaternionf quat_mul(const XrQuaternionf& a, const XrQuaternionf& b) {
  return {a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
}

inline XrQuaternionf quat_conj(const XrQuaternionf& q) {
  return {-q.x, -q.y, -q.z, q.w};
}

inline XrVector3f quat_rotate(const XrQuaternionf& q, const XrVector3f& v) {
  XrQuaternionf p{v.x, v.y, v.z, 0.0f};
  XrQuaternionf r = quat_mul(quat_mul(q, p), quat_conj(q));
  return {r.x, r.y, r.z};
}

inline float quat_norm(const XrQuaternionf& q) {
  return std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
}

inline XrQuaternionf quat_normalized(const XrQuaternionf& q) {
  float n = quat_norm(q);
  if (n <= 0.0f) return {0, 0, 0, 1};
  return {q.x / n, q.y / n, q.z / n, q.w / n};
}

/// Rotation of `angle_rad` about a unit axis.
inline XrQuaternionf quat_axis_angle(XrVector3f axis, float angle_rad) {
  float s = std::sin(angle_rad * 0.5f);
  return {axis.x * s, axis.y * s, axis.z * s, std::cos(angle_rad * 0.5f)};
}

/// True when the quaternion is unit length within the tolerance OpenXR runtimes commonly use.
inline bool quat_is_unit(const XrQuaternionf& q) {
  return std::abs(quat_norm(q) - 1.0f) < 1e-3f;
}

inline XrVector3f vec_add(XrVector3f a, XrVector3f b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}

/// T_A_C = T_A_B * T_B_C.
inline XrPosef pose_mul(const XrPosef& a_b, const XrPosef& b_c) {
  XrPosef out;
  out.orientation = quat_mul(a_b.orientation, b_c.orientation);
  out.position = vec_add(a_b.position, quat_rotate(a_b.orientation, b_c.position));
  return out;
}

inline XrPosef pose_inverse(const XrPosef& p) {
  XrPosef out;
  out.orientation = quat_conj(p.orientation);
  XrVector3f t = quat_rotate(out.orientation, p.position);
  out.position = {-t.x, -t.y, -t.z};
  return out;
}

inline XrPosef pose_identity() {
  XrPosef p;
  p.orientation = {0, 0, 0, 1};
  p.position = {0, 0, 0};
  return p;
}

/// Normalised linear interpolation of rotations, linear of positions; t in [0, 1].
inline XrPosef pose_lerp(const XrPosef& a, const XrPosef& b, float t) {
  XrQuaternionf qb = b.orientation;
  float dot =
      a.orientation.x * qb.x + a.orientation.y * qb.y + a.orientation.z * qb.z + a.orientation.w * qb.w;
  if (dot < 0) qb = {-qb.x, -qb.y, -qb.z, -qb.w};
  XrPosef out;
  out.orientation = quat_normalized(
      {a.orientation.x + (qb.x - a.orientation.x) * t, a.orientation.y + (qb.y - a.orientation.y) * t,
       a.orientation.z + (qb.z - a.orientation.z) * t, a.orientation.w + (qb.w - a.orientation.w) * t});
  out.position = {a.position.x + (b.position.x - a.position.x) * t,
                  a.position.y + (b.position.y - a.position.y) * t,
                  a.position.z + (b.position.z - a.position.z) * t};
  return out;
}

}  // namespace wifixr::sim
