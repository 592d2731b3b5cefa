// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Value types of the math core. Double precision throughout: the tests hold the
// formulas to 1e-12, and a camera multiplied for hours must not drift.
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace qv {
using Vec3 = glm::dvec3;
using Vec4 = glm::dvec4;
using Mat3 = glm::dmat3; // GLM is column-major: m[col][row]
using Mat4 = glm::dmat4;
// Stored as GLM's (x, y, z, w); the reference writes q = (q_v, q_w) = (q_x, q_y, q_z, q_w).
using Quat = glm::dquat;
// One pi for all of quatview's code.
inline constexpr double kPi = 3.14159265358979323846;
} // namespace qv
