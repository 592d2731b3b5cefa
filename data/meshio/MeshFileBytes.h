// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A mesh file's bytes, read for its parser: whole, or, for a binary STL,
// in chunks the parser takes as they come.
#include "meshio/formats/MeshFileScan.h"

#include <string>

namespace qv {

// parseMeshBytes(format, the file's bytes), but a binary STL is read a
// chunk at a time (BinaryStlStream): the same scan without the whole file in
// memory. Throws MeshLoadError naming the file (cannot be opened, empty,
// changed while read), MeshFormatError for its content.
MeshFileScan scanMeshFile(const std::string& path, const std::string& format);

} // namespace qv
