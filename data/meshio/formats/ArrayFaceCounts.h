// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What the loader needs to know of the faces a parser read into
// MeshArrays (PLY, STL, VTK), counted from the arrays themselves. Nothing is
// kept while the file is read: FaceList's edge list (8 bytes an edge, grown
// face by face) had been the parsers' largest block and most of their
// page faults, for a count the loader needs only when the direct build
// refuses the mesh (countNonManifoldEdges then runs once, over the arrays).
#include "meshio/formats/MeshFileScan.h"

#include <cstddef>

namespace qv {

// Sets scan.faces, degenerateFaces and unreferencedVertices from
// scan.arrays and marks the non-manifold edges as countable from them.
// `shortFaces`: face records of fewer than 3 corners, which the arrays leave
// out (every reader drops them). A face is degenerate, as OpenMesh's importer
// sees it, when it lists a vertex twice; only the others use their vertices.
void countArrayFaces(MeshFileScan& scan, std::size_t shortFaces);

// Edges (unordered vertex pairs) used by more than two of the arrays' faces
// that are not degenerate.
std::size_t countNonManifoldEdges(const MeshArrays& arrays);

} // namespace qv
