// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include "meshio/formats/MeshFileScan.h"

#include <string_view>

namespace qv {

// Walks the chunks of an OpenMesh .om file the way OpenMesh 9.0's reader does
// and checks every size and every stored handle: the reader writes through
// handles taken from the file (a next-halfedge of -1 writes before its array)
// and circulates forever on inconsistent topology. The canonical copy is the
// file itself; OmTopologyCheck.h checks the mesh OpenMesh restores from it.
// Numbers in messages are 0-based.
MeshFileScan parseOm(std::string_view bytes);

} // namespace qv
