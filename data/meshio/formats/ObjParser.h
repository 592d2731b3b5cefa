// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include "meshio/formats/MeshFileScan.h"

#include <string_view>

namespace qv {

// Checks a Wavefront OBJ file and rewrites it as plain v/vn/f lines with
// absolute indices: OpenMesh 9.0 writes out of bounds for out-of-range normal
// or texture indices, skips unparsable vertices (shifting every later index)
// and opens mtllib files relative to its working directory.
// Numbers in messages are 1-based, as OBJ counts.
MeshFileScan parseObj(std::string_view bytes);

} // namespace qv
