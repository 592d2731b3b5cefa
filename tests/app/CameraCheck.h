// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Reading the camera back from a --dump-state document, and projecting world
// points to display pixels with GLM (independently of VTK and of quatview).
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <nlohmann/json.hpp>

namespace qvtest {

inline glm::dvec3 vec3(const nlohmann::json& j) {
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

inline glm::dquat qrot(const nlohmann::json& state) {
  const auto& q = state["camera"]["q_rot"];
  return glm::dquat(q[3].get<double>(), q[0].get<double>(), q[1].get<double>(), q[2].get<double>());
}

// Display coordinates (origin bottom-left) of a world point.
inline glm::dvec2 project(const nlohmann::json& state, const glm::dvec3& world) {
  const auto& c = state["camera"];
  const double w = state["view_size"][0].get<double>(), h = state["view_size"][1].get<double>();
  const glm::dmat4 view =
      glm::lookAt(vec3(c["position"]), vec3(c["focal_point"]), vec3(c["view_up"]));
  glm::dmat4 proj;
  if (c["parallel"].get<bool>()) {
    const double dist = glm::length(vec3(c["position"]) - vec3(c["focal_point"]));
    const double s = dist * std::tan(glm::radians(c["view_angle"].get<double>()) / 2);
    proj = glm::ortho(-s * w / h, s * w / h, -s, s, 0.01, 1e6);
  } else {
    proj = glm::perspective(glm::radians(c["view_angle"].get<double>()), w / h, 0.01, 1e6);
  }
  const glm::dvec4 clip = proj * view * glm::dvec4(world, 1.0);
  const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
  return {(ndc.x + 1) / 2 * w, (ndc.y + 1) / 2 * h};
}

// The projection formula of the trackball issue, written out independently:
// the unit ball vector for display point (px, py) in a w x h view.
inline glm::dvec3 ballVector(double px, double py, double w, double h, double r = 0.8) {
  const double m = std::min(w, h);
  const double x = (2 * px - w) / m, y = (2 * py - h) / m, d2 = x * x + y * y;
  const double z = d2 <= r * r / 2 ? std::sqrt(r * r - d2) : r * r / (2 * std::sqrt(d2));
  return glm::normalize(glm::dvec3(x, y, z));
}

inline double angleBetween(const glm::dvec3& a, const glm::dvec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// Angle of the rotation taking qa to qb.
inline double rotationAngle(const glm::dquat& qa, const glm::dquat& qb) {
  const glm::dquat d = glm::conjugate(qa) * qb;
  return 2 * std::atan2(glm::length(glm::dvec3(d.x, d.y, d.z)), std::abs(d.w));
}

} // namespace qvtest
