// SPDX-License-Identifier: BSD-3-Clause
#include "mesh/Mesh.h"

#include "mesh/FlatNormals.h"

#include <cstring>
#include <vector>

namespace qv {

void computeNormals(PolyMesh& mesh) {
  if (!mesh.has_face_normals()) {
    mesh.request_face_normals();
  }
  if (!mesh.has_vertex_normals()) {
    mesh.request_vertex_normals();
  }
  // The faces as flat corners, in face order (as toPolyData lists them), so
  // the normals are those a file's flat arrays give (FlatNormals.h).
  std::vector<std::uint32_t> corners;
  corners.reserve(mesh.n_faces() * 3);
  std::vector<std::size_t> offsets;
  std::vector<PolyMesh::FaceHandle> order;
  order.reserve(mesh.n_faces());
  for (const auto fh : mesh.faces()) {
    const std::size_t first = corners.size();
    const auto start = mesh.halfedge_handle(fh);
    auto h = start;
    do {
      corners.push_back(static_cast<std::uint32_t>(mesh.to_vertex_handle(h).idx()));
      h = mesh.next_halfedge_handle(h);
    } while (h != start && corners.size() - first <= mesh.n_halfedges());
    if (offsets.empty() && corners.size() - first != 3) {
      for (std::size_t f = 0; f <= order.size(); ++f) {
        offsets.push_back(3 * f);
      }
    }
    if (!offsets.empty()) {
      offsets.push_back(corners.size());
    }
    order.push_back(fh);
  }
  const std::size_t nv = mesh.n_vertices();
  const FlatNormals n = computeFlatNormals(
      nv > 0 ? mesh.points()[0].data() : nullptr, nv,
      {corners.data(), offsets.empty() ? nullptr : offsets.data(), order.size()}, true);
  if (nv > 0) {
    std::memcpy(mesh.property(mesh.vertex_normals_pph()).data_vector()[0].data(), n.vertex.data(),
                n.vertex.size() * sizeof(float));
  }
  for (std::size_t f = 0; f < order.size(); ++f) {
    mesh.set_normal(order[f],
                    PolyMesh::Normal(n.face[3 * f], n.face[3 * f + 1], n.face[3 * f + 2]));
  }
}

} // namespace qv
