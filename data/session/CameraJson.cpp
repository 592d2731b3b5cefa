// SPDX-License-Identifier: BSD-3-Clause
#include "session/CameraJson.h"

#include "math/Quaternion.h"

#include <cmath>

namespace qv {

nlohmann::json vec3ToJson(const Vec3& v) {
  return nlohmann::json::array({v.x, v.y, v.z});
}

nlohmann::json cameraStateToJson(const CameraState& s) {
  return {{"q_rot", {s.qRot.x, s.qRot.y, s.qRot.z, s.qRot.w}},
          {"center", vec3ToJson(s.center)},
          {"z_eye", s.zEye},
          {"t", vec3ToJson(s.t)},
          {"view_angle", s.viewAngle},
          {"parallel", s.parallel}};
}

const nlohmann::json& requireField(const nlohmann::json& j, const char* key,
                                   const std::string& where) {
  if (!j.is_object()) {
    throw JsonFieldError(where + ": expected an object");
  }
  const auto it = j.find(key);
  if (it == j.end()) {
    throw JsonFieldError(where + "." + key + ": missing");
  }
  return *it;
}

double requireNumber(const nlohmann::json& j, const std::string& where) {
  if (!j.is_number()) {
    throw JsonFieldError(where + ": expected a number, got " + std::string(j.type_name()));
  }
  const double v = j.get<double>();
  if (!std::isfinite(v)) {
    throw JsonFieldError(where + ": must be finite");
  }
  return v;
}

Vec3 requireVec3(const nlohmann::json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 3) {
    throw JsonFieldError(where + ": expected an array of 3 numbers");
  }
  return Vec3(requireNumber(j[0], where + "[0]"), requireNumber(j[1], where + "[1]"),
              requireNumber(j[2], where + "[2]"));
}

bool requireBool(const nlohmann::json& j, const std::string& where) {
  if (!j.is_boolean()) {
    throw JsonFieldError(where + ": expected true or false");
  }
  return j.get<bool>();
}

std::string requireString(const nlohmann::json& j, const std::string& where) {
  if (!j.is_string()) {
    throw JsonFieldError(where + ": expected a string");
  }
  return j.get<std::string>();
}

CameraState cameraStateFromJson(const nlohmann::json& j, const std::string& where) {
  CameraState s;
  const auto& q = requireField(j, "q_rot", where);
  if (!q.is_array() || q.size() != 4) {
    throw JsonFieldError(where + ".q_rot: expected [x, y, z, w]");
  }
  const Quat raw(requireNumber(q[3], where + ".q_rot[3]"), requireNumber(q[0], where + ".q_rot[0]"),
                 requireNumber(q[1], where + ".q_rot[1]"),
                 requireNumber(q[2], where + ".q_rot[2]"));
  if (!(quatNorm(raw) > 1e-12)) {
    throw JsonFieldError(where + ".q_rot: must not be zero");
  }
  // A quaternion already of unit norm is kept bit for bit, so files round-trip.
  s.qRot = std::abs(quatNorm(raw) - 1.0) < 1e-14 ? raw : renormalize(raw);
  s.center = requireVec3(requireField(j, "center", where), where + ".center");
  s.zEye = requireNumber(requireField(j, "z_eye", where), where + ".z_eye");
  if (!(s.zEye > 0.0)) {
    throw JsonFieldError(where + ".z_eye: must be positive");
  }
  s.t = requireVec3(requireField(j, "t", where), where + ".t");
  if (!(s.zEye + s.t.z > 0.0)) {
    throw JsonFieldError(where +
                         ".t: z_eye + t[2] must be positive (the eye would be at or behind L)");
  }
  s.viewAngle = requireNumber(requireField(j, "view_angle", where), where + ".view_angle");
  if (!(s.viewAngle > 0.0 && s.viewAngle < 180.0)) {
    throw JsonFieldError(where + ".view_angle: must be between 0 and 180 degrees");
  }
  s.parallel = requireBool(requireField(j, "parallel", where), where + ".parallel");
  return s;
}

} // namespace qv
