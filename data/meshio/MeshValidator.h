#pragma once
// Chooses the validator for a format. Each one parses the whole file, throws
// MeshFormatError with a specific one-line problem, and returns the counts the
// loader compares with what OpenMesh made of the canonical copy.
#include "meshio/formats/MeshFileScan.h"

#include <string>
#include <string_view>

namespace qv {

// `format` is a lower-case extension: obj, off, ply, stl or om.
MeshFileScan validateMeshBytes(const std::string& format, std::string_view bytes);

} // namespace qv
