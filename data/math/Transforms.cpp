// SPDX-License-Identifier: BSD-3-Clause
#include "math/Transforms.h"

#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <cmath>

namespace qv {
namespace {
// Set row r, column c of a column-major GLM matrix.
void set(Mat4& m, int r, int c, double v) {
  m[c][r] = v;
}
} // namespace

Mat4 translation(const Vec3& t) {
  Mat4 m(1.0);
  set(m, 0, 3, t.x);
  set(m, 1, 3, t.y);
  set(m, 2, 3, t.z);
  return m;
}

Mat4 rotationX(double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  Mat4 m(1.0);
  set(m, 1, 1, c);
  set(m, 1, 2, -s);
  set(m, 2, 1, s);
  set(m, 2, 2, c);
  return m;
}

Mat4 rotationY(double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  Mat4 m(1.0);
  set(m, 0, 0, c);
  set(m, 0, 2, s);
  set(m, 2, 0, -s);
  set(m, 2, 2, c);
  return m;
}

Mat4 rotationZ(double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  Mat4 m(1.0);
  set(m, 0, 0, c);
  set(m, 0, 1, -s);
  set(m, 1, 0, s);
  set(m, 1, 1, c);
  return m;
}

Mat4 scaling(const Vec3& s) {
  Mat4 m(1.0);
  set(m, 0, 0, s.x);
  set(m, 1, 1, s.y);
  set(m, 2, 2, s.z);
  return m;
}

int shearRow(ShearPair pair) {
  switch (pair) {
  case ShearPair::XY:
  case ShearPair::XZ:
    return 0;
  case ShearPair::YX:
  case ShearPair::YZ:
    return 1;
  case ShearPair::ZX:
  case ShearPair::ZY:
    return 2;
  }
  return 0;
}

int shearColumn(ShearPair pair) {
  switch (pair) {
  case ShearPair::YX:
  case ShearPair::ZX:
    return 0;
  case ShearPair::XY:
  case ShearPair::ZY:
    return 1;
  case ShearPair::XZ:
  case ShearPair::YZ:
    return 2;
  }
  return 0;
}

Mat4 shearing(ShearPair pair, double k) {
  Mat4 m(1.0);
  set(m, shearRow(pair), shearColumn(pair), k);
  return m;
}

std::string_view shearPairName(ShearPair pair) {
  switch (pair) {
  case ShearPair::XY:
    return "xy";
  case ShearPair::XZ:
    return "xz";
  case ShearPair::YX:
    return "yx";
  case ShearPair::YZ:
    return "yz";
  case ShearPair::ZX:
    return "zx";
  case ShearPair::ZY:
    return "zy";
  }
  return "";
}

std::optional<ShearPair> shearPairFromName(std::string_view name) {
  for (ShearPair p : kAllShearPairs) {
    if (shearPairName(p) == name) {
      return p;
    }
  }
  return std::nullopt;
}

Mat4 compose(const Mat4& outer, const Mat4& inner) {
  return outer * inner;
}

Mat3 linearPart(const Mat4& x) {
  return Mat3(x);
}

Vec3 translationPart(const Mat4& x) {
  return Vec3(x[3]);
}

Mat4 affine(const Mat3& a, const Vec3& t) {
  Mat4 m(a);
  m[3] = Vec4(t, 1.0);
  return m;
}

bool isAffine(const Mat4& x, double tol) {
  return std::abs(x[0][3]) <= tol && std::abs(x[1][3]) <= tol && std::abs(x[2][3]) <= tol &&
         std::abs(x[3][3] - 1.0) <= tol;
}

bool isOrthonormal(const Mat3& a, double tol) {
  const Mat3 ata = glm::transpose(a) * a;
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) {
      const double expected = (r == c) ? 1.0 : 0.0;
      if (!(std::abs(ata[c][r] - expected) <= tol)) { // also false for NaN
        return false;
      }
    }
  }
  return true;
}

Mat4 inverseGeneral(const Mat4& x) {
  return glm::inverse(x);
}

std::optional<Mat4> inverseOrthonormal(const Mat4& x, double tol) {
  const Mat3 a = linearPart(x);
  if (!isAffine(x, tol) || !isOrthonormal(a, tol)) {
    return std::nullopt;
  }
  // (9.1): rows of the inverse are the columns of A, translation -(t . column_i).
  const Vec3 t = translationPart(x);
  Mat4 inv(1.0);
  for (int i = 0; i < 3; ++i) {
    const Vec3 column = a[i];
    for (int j = 0; j < 3; ++j) {
      set(inv, i, j, column[j]);
    }
    set(inv, i, 3, -glm::dot(t, column));
  }
  return inv;
}

Mat4 inverseAffine(const Mat4& x) {
  if (auto fast = inverseOrthonormal(x)) {
    return *fast;
  }
  return inverseGeneral(x);
}

Vec3 transformPoint(const Mat4& x, const Vec3& p) {
  return Vec3(x * Vec4(p, 1.0));
}

Vec3 transformVector(const Mat4& x, const Vec3& v) {
  return Vec3(x * Vec4(v, 0.0));
}

std::array<double, 16> toRowMajor(const Mat4& x) {
  std::array<double, 16> out{};
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      out[static_cast<std::size_t>(4 * r + c)] = x[c][r];
    }
  }
  return out;
}

Mat4 fromRowMajor(const std::array<double, 16>& rows) {
  Mat4 m(1.0);
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      m[c][r] = rows[static_cast<std::size_t>(4 * r + c)];
    }
  }
  return m;
}

double maxAbsDifference(const Mat4& a, const Mat4& b) {
  double d = 0.0;
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      d = std::max(d, std::abs(a[c][r] - b[c][r]));
    }
  }
  return d;
}

} // namespace qv
