// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include "meshio/formats/MeshFileScan.h"

#include <string_view>

namespace qv {

// Reads a Wavefront OBJ file. The common file (ObjChunks.h) is parsed once,
// in parallel chunks, into flat arrays the direct build takes; any other
// goes to parseObjLines.
MeshFileScan parseObj(std::string_view bytes);

// Checks an OBJ text line by line, naming the line of any problem, and
// rewrites it as plain v/vn/f lines with absolute indices for OpenMesh's
// reader: OpenMesh 9.0 writes out of bounds for out-of-range normal or
// texture indices, skips unparsable vertices (shifting every later index)
// and opens mtllib files relative to its working directory. Numbers in
// messages are 1-based, as OBJ counts. `text` has passed checkedText.
MeshFileScan parseObjLines(std::string_view text);

} // namespace qv
