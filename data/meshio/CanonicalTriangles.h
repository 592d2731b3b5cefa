#pragma once
// The fast way from a validated file to an OpenMesh mesh: what a validator
// produced (MeshFileScan: the canonical binary PLY copy, parsed here in one
// pass; for STL the validator's merged vertices and triangles) is handed to
// buildTriangleMesh, instead of OpenMesh's reader parsing the copy again and
// adding face by face.
#include "mesh/Mesh.h"
#include "meshio/formats/MeshFileScan.h"

namespace qv {

// Builds `mesh` (with the vertex normals and colours the scan says the copy
// holds, when the mesh has them requested); takes the scan's STL arrays.
// scan.canonical is left as it is for the fallback. False, mesh
// cleared, whenever this path does not apply: not PLY or STL, a face that is
// not a triangle, degenerate or non-manifold input (scan counts, or what
// buildTriangleMesh finds), or bytes not in the expected layout. The caller
// then reads the copy with OpenMesh as before.
bool buildFromCanonical(MeshFileScan& scan, PolyMesh& mesh);

} // namespace qv
