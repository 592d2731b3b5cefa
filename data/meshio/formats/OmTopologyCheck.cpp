// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/formats/OmTopologyCheck.h"

#include "meshio/formats/MeshFileScan.h"

#include <string>
#include <vector>

namespace qv {

void checkOmTopology(const PolyMesh& mesh) {
  using HH = PolyMesh::HalfedgeHandle;
  const std::size_t nh = mesh.n_halfedges();
  const std::size_t nv = mesh.n_vertices();
  const std::size_t nf = mesh.n_faces();
  auto bad = [](const std::string& what) {
    throw MeshFormatError("OM topology is inconsistent: " + what);
  };
  std::vector<unsigned char> isNext(nh, 0);
  for (std::size_t i = 0; i < nh; ++i) {
    const HH h(static_cast<int>(i));
    const int next = mesh.next_halfedge_handle(h).idx();
    if (next < 0 || static_cast<std::size_t>(next) >= nh) {
      bad("halfedge " + std::to_string(i) + " has no valid next halfedge");
    }
    if (isNext[static_cast<std::size_t>(next)]++) {
      bad("halfedge " + std::to_string(next) + " is the next of two halfedges");
    }
    const int to = mesh.to_vertex_handle(h).idx();
    if (to < 0 || static_cast<std::size_t>(to) >= nv) {
      bad("halfedge " + std::to_string(i) + " points to no valid vertex");
    }
    const int face = mesh.face_handle(h).idx();
    if (face >= static_cast<int>(nf)) {
      bad("halfedge " + std::to_string(i) + " belongs to no valid face");
    }
  }
  for (std::size_t i = 0; i < nh; ++i) {
    const HH h(static_cast<int>(i));
    const HH next = mesh.next_halfedge_handle(h);
    if (mesh.to_vertex_handle(mesh.opposite_halfedge_handle(next)) != mesh.to_vertex_handle(h)) {
      bad("halfedge " + std::to_string(i) + " does not end where its next halfedge starts");
    }
    if (mesh.face_handle(next) != mesh.face_handle(h)) {
      bad("halfedge " + std::to_string(i) + " and its next halfedge belong to different faces");
    }
    if (mesh.to_vertex_handle(h) == mesh.to_vertex_handle(mesh.opposite_halfedge_handle(h))) {
      bad("edge " + std::to_string(i / 2) + " connects a vertex to itself");
    }
  }
  for (std::size_t f = 0; f < nf; ++f) {
    const int he = mesh.halfedge_handle(PolyMesh::FaceHandle(static_cast<int>(f))).idx();
    if (he < 0 || static_cast<std::size_t>(he) >= nh ||
        mesh.face_handle(HH(he)).idx() != static_cast<int>(f)) {
      bad("face " + std::to_string(f) + " does not own its halfedge");
    }
  }
  for (std::size_t v = 0; v < nv; ++v) {
    const HH he = mesh.halfedge_handle(PolyMesh::VertexHandle(static_cast<int>(v)));
    if (!he.is_valid()) {
      continue;
    }
    if (static_cast<std::size_t>(he.idx()) >= nh ||
        mesh.to_vertex_handle(mesh.opposite_halfedge_handle(he)).idx() != static_cast<int>(v)) {
      bad("vertex " + std::to_string(v) + " does not own its outgoing halfedge");
    }
  }
}

} // namespace qv
