// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include "meshio/formats/MeshFileScan.h"

#include <string_view>

namespace qv {

// Checks a PLY file (ASCII or binary, either byte order) and reads its
// vertices, faces and triangle strips (as triangles) into scan.arrays, once. OpenMesh's reader,
// when the loader needs it, sees only a canonical copy written from them: OpenMesh 9.0 trusts
// header counts (bad_alloc), writes out of bounds for out-of-range face indices with face colours,
// mis-skips list properties of other elements, returns partial meshes for truncated files and reads
// tristrips as 0 faces. Numbers in messages are 0-based, as PLY indices count.
MeshFileScan parsePly(std::string_view bytes);

} // namespace qv
