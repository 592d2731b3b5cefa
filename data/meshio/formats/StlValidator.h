#pragma once
#include "meshio/formats/MeshFileScan.h"

#include <string_view>

namespace qv {

// Checks an STL file, ASCII or binary, and rewrites it as a binary STL whose
// size is exactly 84 + 50 * triangles: OpenMesh 9.0 takes any other size for
// ASCII and silently returns 0 faces. Vertices are merged by exact position,
// as OpenMesh's reader does, so the counts can be compared after loading.
// Numbers in messages are 0-based.
MeshFileScan validateStl(std::string_view bytes);

} // namespace qv
