#include "MeshTransform.h"

#include "Transforms.h"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace qv {
namespace {

PolyMesh::Normal transformNormal(const Mat3& normalMatrix, const PolyMesh::Normal& n) {
  const Vec3 m = normalMatrix * Vec3(n[0], n[1], n[2]);
  const double len = glm::length(m);
  if (!(len > 0.0) || !std::isfinite(len)) {
    return n; // a zero normal stays zero
  }
  const Vec3 u = m / len;
  return {static_cast<float>(u.x), static_cast<float>(u.y), static_cast<float>(u.z)};
}

// The same mesh with every face's vertex order reversed; vertex handles and
// vertex and face properties quatview uses are kept.
PolyMesh reversed(const PolyMesh& mesh) {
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

} // namespace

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

  for (const auto vh : mesh.vertices()) {
    const auto& p = mesh.point(vh);
    const Vec3 q = transformPoint(x, Vec3(p[0], p[1], p[2]));
    mesh.set_point(vh, PolyMesh::Point(static_cast<float>(q.x), static_cast<float>(q.y),
                                       static_cast<float>(q.z)));
    if (mesh.has_vertex_normals()) {
      mesh.set_normal(vh, transformNormal(normalMatrix, mesh.normal(vh)));
    }
  }
  if (mesh.has_face_normals()) {
    for (const auto fh : mesh.faces()) {
      mesh.set_normal(fh, transformNormal(normalMatrix, mesh.normal(fh)));
    }
  }
  if (det < 0.0) {
    mesh = reversed(mesh);
  }
}

} // namespace qv
