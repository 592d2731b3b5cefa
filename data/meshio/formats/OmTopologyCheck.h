// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include "mesh/Mesh.h"

namespace qv {

// After OpenMesh restored a .om file: checks that the halfedge structure is
// consistent (next is a permutation, cycles keep their face, vertices own
// their outgoing halfedge, no edge is a loop), so circulators terminate. The
// handles are range-checked before use. Throws MeshFormatError.
void checkOmTopology(const PolyMesh& mesh);

} // namespace qv
