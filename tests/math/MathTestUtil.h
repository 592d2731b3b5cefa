// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Shared helpers of the math-core tests: a seeded random source, conversions
// from VTK's row-major matrices and [w,x,y,z] quaternions, and comparisons
// that print both operands on failure. Nothing here calls the code under test,
// so the helpers stay an independent reference.
#include "math/MathTypes.h"

#include <vtkMatrix4x4.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <random>
#include <sstream>
#include <string>

namespace qvtest {

using qv::Mat3;
using qv::Mat4;
using qv::Quat;
using qv::Vec3;

using qv::kPi;
constexpr std::uint32_t kSeed = 20240611u; // fixed: failures must reproduce
constexpr int kSamples = 5000;             // random inputs per property test

inline double degrees(double rad) {
  return rad * 180.0 / kPi;
}
inline double radians(double deg) {
  return deg * kPi / 180.0;
}

// A seeded random source of the inputs the tests need.
class Rng {
public:
  explicit Rng(std::uint32_t seed = kSeed) : gen_(seed) {}

  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(gen_);
  }
  double gauss() { return normal_(gen_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(gen_); }

  Vec3 vec(double range) {
    return Vec3(uniform(-range, range), uniform(-range, range), uniform(-range, range));
  }

  // Uniform on the unit sphere (normalized Gaussian).
  Vec3 unitVector() {
    for (;;) {
      const Vec3 v(gauss(), gauss(), gauss());
      const double len = std::sqrt(glm::dot(v, v));
      if (len > 1e-6) {
        return v / len;
      }
    }
  }

  // Uniform on S^3, i.e. a uniformly random rotation; either sign of w.
  Quat unitQuat() {
    for (;;) {
      const Quat q(gauss(), gauss(), gauss(), gauss());
      const double len = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
      if (len > 1e-6) {
        return Quat(q.w / len, q.x / len, q.y / len, q.z / len);
      }
    }
  }

  // A rotation by at most maxAngle (radians) about a random axis, built with GLM.
  Quat smallRotation(double maxAngle) {
    return glm::angleAxis(uniform(0.0, maxAngle), unitVector());
  }

  // Rotation * translation built with GLM only (the independent reference).
  Mat4 rigid(double range) {
    return glm::translate(Mat4(1.0), vec(range)) * glm::mat4_cast(unitQuat());
  }

  std::mt19937& engine() { return gen_; }

private:
  std::mt19937 gen_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

// ---- conversions to and from VTK's conventions (independent of qv code) ----

// vtkMatrix4x4 is row-major: Element[row][col]. GLM is m[col][row].
inline Mat4 fromVtk(const vtkMatrix4x4* m) {
  Mat4 out(1.0);
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      out[c][r] = m->GetElement(r, c);
    }
  }
  return out;
}

inline void toVtk(const Mat4& m, vtkMatrix4x4* out) {
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      out->SetElement(r, c, m[c][r]);
    }
  }
}

// VTK orders quaternions [w, x, y, z].
inline std::array<double, 4> toVtkQuat(const Quat& q) {
  return {q.w, q.x, q.y, q.z};
}
inline Quat fromVtkQuat(const double q[4]) {
  return Quat(q[0], q[1], q[2], q[3]);
}

// ---- comparisons ----

inline double maxAbs(const Mat4& a, const Mat4& b) {
  double d = 0.0;
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      d = std::max(d, std::abs(a[c][r] - b[c][r]));
    }
  }
  return d;
}
inline double maxAbs(const Mat3& a, const Mat3& b) {
  double d = 0.0;
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) {
      d = std::max(d, std::abs(a[c][r] - b[c][r]));
    }
  }
  return d;
}
inline double maxAbs(const Vec3& a, const Vec3& b) {
  return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}
inline double maxAbs(const Quat& a, const Quat& b) {
  return std::max(
      {std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z), std::abs(a.w - b.w)});
}
// Distance between two quaternions as rotations: q and -q are the same one.
inline double maxAbsUpToSign(const Quat& a, const Quat& b) {
  return std::min(maxAbs(a, b), maxAbs(a, Quat(-b.w, -b.x, -b.y, -b.z)));
}

inline double length(const Quat& q) {
  return std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
}

inline bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
inline bool finite(const Quat& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

inline std::string str(const Vec3& v) {
  std::ostringstream os;
  os.precision(17);
  os << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return os.str();
}
inline std::string str(const Quat& q) {
  std::ostringstream os;
  os.precision(17);
  os << "(x=" << q.x << ", y=" << q.y << ", z=" << q.z << ", w=" << q.w << ")";
  return os.str();
}
// Printed row by row, the way the reference writes matrices.
template <int N> std::string strMat(const glm::mat<N, N, double>& m) {
  std::ostringstream os;
  os.precision(17);
  for (int r = 0; r < N; ++r) {
    os << "\n  [";
    for (int c = 0; c < N; ++c) {
      os << (c ? ", " : "") << m[c][r];
    }
    os << "]";
  }
  return os.str();
}
inline std::string str(const Mat3& m) {
  return strMat<3>(m);
}
inline std::string str(const Mat4& m) {
  return strMat<4>(m);
}

// EXPECT_TRUE(near(a, b, tol)) prints both values and the difference on failure.
template <class T> testing::AssertionResult near(const T& actual, const T& expected, double tol) {
  const double d = maxAbs(actual, expected);
  if (d <= tol) { // false for NaN
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "max |difference| " << d << " > " << tol << "\n actual:   " << str(actual)
         << "\n expected: " << str(expected);
}

inline ::testing::AssertionResult nearUpToSign(const Quat& actual, const Quat& expected,
                                               double tol) {
  const double d = maxAbsUpToSign(actual, expected);
  if (d <= tol) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "max |difference| (up to sign) " << d << " > " << tol << "\n actual:   " << str(actual)
         << "\n expected: " << str(expected);
}

inline ::testing::AssertionResult isUnit(const Quat& q, double tol) {
  const double n = length(q);
  if (finite(q) && std::abs(n - 1.0) <= tol) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "|q| - 1 = " << (n - 1.0) << " (tol " << tol << ") for " << str(q);
}

inline ::testing::AssertionResult isUnit(const Vec3& v, double tol) {
  const double n = std::sqrt(glm::dot(v, v));
  if (finite(v) && std::abs(n - 1.0) <= tol) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "|v| - 1 = " << (n - 1.0) << " (tol " << tol << ") for " << str(v);
}

} // namespace qvtest
