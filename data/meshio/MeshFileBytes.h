#pragma once
// A mesh file's bytes, read for its validator: whole, or, for a binary STL,
// in chunks the validator takes as they come.
#include "meshio/formats/MeshFileScan.h"

#include <string>

namespace qv {

// The whole file. Throws MeshLoadError naming it (cannot be opened, empty,
// changed while read).
std::string readMeshFile(const std::string& path);

// validateMeshBytes(format, readMeshFile(path)), but a binary STL is read a
// chunk at a time (BinaryStlStream): the same scan without the whole file in
// memory. Throws MeshLoadError for the file, MeshFormatError for its content.
MeshFileScan scanMeshFile(const std::string& path, const std::string& format);

} // namespace qv
