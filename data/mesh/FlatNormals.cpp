// SPDX-License-Identifier: BSD-3-Clause
#include "mesh/FlatNormals.h"

#include "mesh/TwoHalves.h"

#include <cmath>

namespace qv {
namespace {

// Faces from this many up are summed in two halves.
constexpr std::size_t kHalvesFrom = 200'000;

struct Corners {
  const std::uint32_t* begin;
  std::size_t n;
};

Corners cornersOf(const FaceCorners& faces, std::size_t f) {
  if (faces.offsets == nullptr) {
    return {faces.corners + 3 * f, 3};
  }
  return {faces.corners + faces.offsets[f], faces.offsets[f + 1] - faces.offsets[f]};
}

// The unit normal of face f (zero when degenerate), in float as OpenMesh.
void faceNormal(const float* points, std::size_t nv, Corners c, float out[3]) {
  out[0] = out[1] = out[2] = 0.0f;
  for (std::size_t i = 0; i < c.n; ++i) {
    if (c.begin[i] >= nv) {
      return;
    }
  }
  float n[3] = {0.0f, 0.0f, 0.0f};
  if (c.n == 3) {
    const float* a = points + 3 * std::size_t(c.begin[0]);
    const float* b = points + 3 * std::size_t(c.begin[1]);
    const float* d = points + 3 * std::size_t(c.begin[2]);
    const float u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const float v[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    n[0] = u[1] * v[2] - u[2] * v[1];
    n[1] = u[2] * v[0] - u[0] * v[2];
    n[2] = u[0] * v[1] - u[1] * v[0];
  } else {
    for (std::size_t i = 0; i < c.n; ++i) { // Newell
      const float* p = points + 3 * std::size_t(c.begin[i]);
      const float* q = points + 3 * std::size_t(c.begin[(i + 1) % c.n]);
      n[0] += (p[1] - q[1]) * (p[2] + q[2]);
      n[1] += (p[2] - q[2]) * (p[0] + q[0]);
      n[2] += (p[0] - q[0]) * (p[1] + q[1]);
    }
  }
  const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (len > 0.0f && std::isfinite(len)) {
    out[0] = n[0] / len;
    out[1] = n[1] / len;
    out[2] = n[2] / len;
  }
}

// Faces [begin, end): their normals into `face` (when not null) and added to
// the vertex sums in `sum`.
void sumRange(const float* points, std::size_t nv, const FaceCorners& faces, std::size_t begin,
              std::size_t end, float* sum, float* face) {
  for (std::size_t f = begin; f < end; ++f) {
    const Corners c = cornersOf(faces, f);
    float n[3];
    faceNormal(points, nv, c, n);
    if (face != nullptr) {
      face[3 * f] = n[0];
      face[3 * f + 1] = n[1];
      face[3 * f + 2] = n[2];
    }
    if (n[0] == 0.0f && n[1] == 0.0f && n[2] == 0.0f) {
      continue;
    }
    for (std::size_t i = 0; i < c.n; ++i) {
      float* s = sum + 3 * std::size_t(c.begin[i]);
      s[0] += n[0];
      s[1] += n[1];
      s[2] += n[2];
    }
  }
}

} // namespace

FlatNormals computeFlatNormals(const float* points, std::size_t nv, const FaceCorners& faces,
                               bool faceNormals) {
  FlatNormals out;
  out.vertex.assign(3 * nv, 0.0f);
  if (faceNormals) {
    out.face.resize(3 * faces.faces);
  }
  float* face = faceNormals ? out.face.data() : nullptr;
  const std::size_t nf = faces.faces;
  if (nf < kHalvesFrom) {
    sumRange(points, nv, faces, 0, nf, out.vertex.data(), face);
  } else {
    std::vector<float> second(3 * nv, 0.0f);
    auto lower = [&] {
      sumRange(points, nv, faces, 0, nf / 2, out.vertex.data(), face);
    };
    auto upper = [&] {
      sumRange(points, nv, faces, nf / 2, nf, second.data(), face);
    };
    runBothHalves(lower, upper);
    for (std::size_t i = 0; i < out.vertex.size(); ++i) {
      out.vertex[i] += second[i];
    }
  }
  for (std::size_t v = 0; v < nv; ++v) {
    float* n = out.vertex.data() + 3 * v;
    const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len > 0.0f && std::isfinite(len)) {
      n[0] /= len;
      n[1] /= len;
      n[2] /= len;
    } else {
      n[0] = n[1] = n[2] = 0.0f;
    }
  }
  return out;
}

} // namespace qv
