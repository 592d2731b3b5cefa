// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// PLY as quatview writes it: positions, normals and colours as OpenMesh's
// writer names them (x y z, nx ny nz, red green blue), and every scalar
// point or face array as a property of its own ("property double
// mean_curvature"), as MeshLab and CloudCompare write per-vertex quality and
// scalar fields. OpenMesh 9.0's writer keeps no such properties.
#include "fields/FieldArray.h"
#include "mesh/Mesh.h"

#include <ostream>
#include <string>
#include <vector>

namespace qv {

struct PlyWriteOptions {
  bool binary = true; // little-endian
  bool normals = true;
  bool colors = true;
};

// The property name a field is written under: its name with blanks and
// anything but printable ASCII made '_' ("" when it cannot be one: a
// vector array, a name x, nx, red, ... already takes).
std::string plyPropertyName(const FieldArray& field);

// Writes the mesh with the fields that have a property name and one tuple
// per vertex or face of `mesh`. Returns false when the stream failed.
bool writePly(const PolyMesh& mesh, std::ostream& out, const PlyWriteOptions& options,
              const FieldList& fields);

} // namespace qv
