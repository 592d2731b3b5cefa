// SPDX-License-Identifier: BSD-3-Clause
#include "mesh/MeshTransform.h"

#include "math/Transforms.h"

#include <cmath>
#include <stdexcept>
#include <thread>
#include <vector>

namespace qv {
namespace {

// Runs body(begin, end) over [0, n) in two halves on two threads when n is
// large (this machine has two cores; the loop is memory-bound, and one core
// alone cannot fill the memory bandwidth), else on this thread.
template <typename Body> void splitInTwo(std::size_t n, const Body& body) {
  constexpr std::size_t kParallelFrom = 200'000;
  if (n < kParallelFrom || std::thread::hardware_concurrency() < 2) {
    body(std::size_t(0), n);
    return;
  }
  std::thread other([&] { body(n / 2, n); });
  body(0, n / 2);
  other.join();
}

// x applied to n packed float triples in place, in double precision.
void transformPoints(const Mat4& x, float* p, std::size_t n) {
  splitInTwo(n, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      float* v = p + 3 * i;
      const double px = v[0], py = v[1], pz = v[2];
      v[0] = static_cast<float>(x[0][0] * px + x[1][0] * py + x[2][0] * pz + x[3][0]);
      v[1] = static_cast<float>(x[0][1] * px + x[1][1] * py + x[2][1] * pz + x[3][1]);
      v[2] = static_cast<float>(x[0][2] * px + x[1][2] * py + x[2][2] * pz + x[3][2]);
    }
  });
}

// Normals by the inverse transpose, renormalized; a zero normal stays zero.
// In float: a unit normal needs no more, and this loop is the costly one.
void transformNormals(const Mat3& m, float* p, std::size_t n) {
  float a[3][3];
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) {
      a[c][r] = static_cast<float>(m[c][r]);
    }
  }
  splitInTwo(n, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      float* v = p + 3 * i;
      const float nx = v[0], ny = v[1], nz = v[2];
      const float x = a[0][0] * nx + a[1][0] * ny + a[2][0] * nz;
      const float y = a[0][1] * nx + a[1][1] * ny + a[2][1] * nz;
      const float z = a[0][2] * nx + a[1][2] * ny + a[2][2] * nz;
      const float len2 = x * x + y * y + z * z;
      if (len2 > 0.0f && std::isfinite(len2)) {
        const float inv = 1.0f / std::sqrt(len2);
        v[0] = x * inv;
        v[1] = y * inv;
        v[2] = z * inv;
      }
    }
  });
}

} // namespace

PolyMesh withFacesReversed(const PolyMesh& mesh) {
  PolyMesh out;
  if (mesh.has_vertex_normals()) {
    out.request_vertex_normals();
  }
  if (mesh.has_vertex_colors()) {
    out.request_vertex_colors();
  }
  if (mesh.has_face_normals()) {
    out.request_face_normals();
  }
  out.reserve(mesh.n_vertices(), mesh.n_edges(), mesh.n_faces());
  for (const auto vh : mesh.vertices()) {
    const auto nv = out.add_vertex(mesh.point(vh));
    if (mesh.has_vertex_normals()) {
      out.set_normal(nv, mesh.normal(vh));
    }
    if (mesh.has_vertex_colors()) {
      out.set_color(nv, mesh.color(vh));
    }
  }
  std::vector<PolyMesh::VertexHandle> corners;
  for (const auto fh : mesh.faces()) {
    corners.clear();
    for (const auto vh : mesh.fv_range(fh)) {
      corners.insert(corners.begin(), PolyMesh::VertexHandle(vh.idx()));
    }
    const auto nf = out.add_face(corners);
    if (nf.is_valid() && mesh.has_face_normals()) {
      out.set_normal(nf, mesh.normal(fh));
    }
  }
  return out;
}

void applyTransform(PolyMesh& mesh, const Mat4& x) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (!std::isfinite(x[c][r])) {
        throw std::invalid_argument("applyTransform: the matrix has a non-finite entry");
      }
    }
  }
  if (!isAffine(x)) {
    throw std::invalid_argument("applyTransform: the matrix is not affine");
  }
  const Mat3 a = linearPart(x);
  const double det = glm::determinant(a);
  if (!(std::fabs(det) > 1e-300)) {
    throw std::invalid_argument("applyTransform: the matrix is singular");
  }
  const Mat3 normalMatrix = glm::transpose(glm::inverse(a));

  // Straight over OpenMesh's contiguous property arrays (per vertex through the
  // handle API it cost ~10x a copy of the same bytes: tests/bench, apply rows).
  static_assert(sizeof(PolyMesh::Point) == 3 * sizeof(float), "points must be packed floats");
  if (mesh.n_vertices() > 0) {
    // OpenMesh has only const accessors for these arrays; the properties'
    // own vectors are writable.
    transformPoints(x, mesh.property(mesh.points_pph()).data_vector()[0].data(), mesh.n_vertices());
    if (mesh.has_vertex_normals()) {
      transformNormals(normalMatrix,
                       mesh.property(mesh.vertex_normals_pph()).data_vector()[0].data(),
                       mesh.n_vertices());
    }
  }
  if (mesh.has_face_normals() && mesh.n_faces() > 0) {
    transformNormals(normalMatrix, mesh.property(mesh.face_normals_pph()).data_vector()[0].data(),
                     mesh.n_faces());
  }
  if (det < 0.0) {
    mesh = withFacesReversed(mesh);
  }
}

} // namespace qv
