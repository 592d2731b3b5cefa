// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The bytes OpenMesh's reader gets when the direct build does not apply
// (polygons, degenerate or non-manifold faces): in the one layout of each
// format that OpenMesh 9.0 reads correctly. Written only then, so a plain
// triangle mesh never holds a second copy of itself.
#include "meshio/formats/MeshFileScan.h"

#include <string>

namespace qv {

// PLY: binary little-endian, float x y z [nx ny nz] [uchar r g b], faces as
// "list int int vertex_indices". STL: binary, zero facet normals (OpenMesh
// computes its own), corners from the merged vertices. Other formats: the
// parser's copy, moved out of `scan`.
std::string takeCanonicalCopy(MeshFileScan& scan);

} // namespace qv
