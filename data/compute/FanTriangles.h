// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A polygonal mesh's faces as triangle fans (issue 15): how the computed
// fields split a polygon, the same way everywhere (curvature, quality, area,
// the distance's target surface). Internal to compute/.
#include "mesh/Mesh.h"

namespace qv::compute {

// Calls fn(a, b, c) for the fan triangles (v0, vi, vi+1) of a face, as vertex
// indices, in the face's orientation; v0 is the vertex the face's halfedge
// points to. A face of n vertices gives n - 2 triangles. Reads OpenMesh's
// halfedge arrays directly (no circulator objects).
template <class Fn>
void forEachFanTriangle(const PolyMesh& mesh, PolyMesh::FaceHandle face, Fn&& fn) {
  const PolyMesh::HalfedgeHandle first = mesh.halfedge_handle(face);
  const int v0 = mesh.to_vertex_handle(first).idx();
  PolyMesh::HalfedgeHandle h = mesh.next_halfedge_handle(first);
  int previous = mesh.to_vertex_handle(h).idx();
  for (h = mesh.next_halfedge_handle(h); h != first; h = mesh.next_halfedge_handle(h)) {
    const int current = mesh.to_vertex_handle(h).idx();
    fn(v0, previous, current);
    previous = current;
  }
}

} // namespace qv::compute
