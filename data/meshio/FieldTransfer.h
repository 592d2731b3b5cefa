// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Carries a file's arrays onto the mesh OpenMesh built from it: point values
// to their vertices (and to the copies OpenMesh makes of non-manifold ones),
// cell values to the faces it kept, in order.
#include "fields/FieldArray.h"
#include "mesh/Mesh.h"

#include <cstddef>
#include <string>
#include <vector>

namespace qv {

// For each vertex OpenMesh added beyond the file's `fileVertices`, the file
// vertex at the same position (-1 when none): the copies it makes of
// non-manifold vertices take that vertex's attributes.
std::vector<int> duplicateOrigins(const PolyMesh& mesh, std::size_t fileVertices);

// `faceKept[f]` says whether the reader keeps face f of the file's faces (a
// face of fewer than 3 distinct corners is dropped). Throws MeshFormatError
// when an array's length does not match what it is an array of. Cell arrays
// that cannot be matched to the faces are dropped with a warning.
FieldList transferFields(FieldList fields, const std::vector<bool>& faceKept,
                         std::size_t fileVertices, const PolyMesh& mesh,
                         const std::vector<int>& origins, std::vector<std::string>& warnings);

} // namespace qv
