// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The fast way from a validated file to an OpenMesh mesh: the arrays a PLY or
// STL parser read (once) go to buildTriangleMesh, instead of OpenMesh's
// reader parsing a copy and adding face by face.
#include "mesh/Mesh.h"
#include "meshio/formats/MeshFileScan.h"

namespace qv {

// Builds `mesh` (with the file's vertex normals and colours, when the mesh has
// them requested). Leaves scan.arrays as they are, for the fallback. False,
// mesh cleared, whenever this path does not apply: no arrays (OBJ, OFF, OM), a
// face that is not a triangle, degenerate or non-manifold input (scan counts,
// or what buildTriangleMesh finds). The caller then has OpenMesh read the
// canonical copy (CanonicalCopy.h).
bool buildDirect(const MeshFileScan& scan, PolyMesh& mesh);

// Whether the scan is one buildDirect may take: flat triangles, none
// degenerate, no edge of more than two faces counted, the counts agreeing.
bool directCandidate(const MeshFileScan& scan);

} // namespace qv
