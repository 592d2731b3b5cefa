// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Builds OpenMesh's halfedge structure for a triangle mesh in O(n), instead
// of add_face per triangle (whose per-face searches cost as much as VTK's
// whole PLY read: docs/performance.md). Only for the simple case: manifold
// and consistently oriented. Anything else returns false and the caller
// builds the mesh the usual way, so OpenMesh's own handling of non-manifold
// input (faces re-added on copies, with warnings) is kept.
#include "mesh/Mesh.h"

#include <cstddef>
#include <cstdint>

namespace qv {

// `points`: nv packed float triples; `tris`: nf triples of vertex indices,
// each < nv, no triangle with a repeated vertex. The result has the vertices
// and faces in the given order, each face's halfedge at the edge leaving its
// first corner's predecessor as add_face leaves it, and boundary vertices'
// halfedges on the boundary. Edge order differs from add_face's.
// False (mesh left cleared) for: an edge of more than two triangles, two
// triangles against each other's orientation, a vertex whose triangles form
// more than one fan, a repeated corner or an index out of range.
bool buildTriangleMesh(const float* points, std::size_t nv, const std::uint32_t* tris,
                       std::size_t nf, PolyMesh& mesh);

} // namespace qv
