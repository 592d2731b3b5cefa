#pragma once
// The fast way from a validated file to an OpenMesh mesh: the canonical copy
// a validator wrote (MeshFileScan, binary PLY or STL in a layout we fix) is
// parsed here in one pass and handed to buildTriangleMesh, instead of
// OpenMesh's reader parsing it again and adding face by face.
#include "Mesh.h"
#include "MeshFileScan.h"

namespace qv {

// Builds `mesh` (with the vertex normals and colours the scan says the copy
// holds, when the mesh has them requested) from scan.canonical. False, mesh
// cleared, whenever this path does not apply: not PLY or STL, a face that is
// not a triangle, degenerate or non-manifold input (scan counts, or what
// buildTriangleMesh finds), or bytes not in the expected layout. The caller
// then reads the copy with OpenMesh as before.
bool buildFromCanonical(const MeshFileScan& scan, PolyMesh& mesh);

} // namespace qv
