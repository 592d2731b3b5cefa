// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The mesh type quatview holds its geometry in: a polygonal OpenMesh mesh, so
// quads and larger faces stay what the file says they are.
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

namespace qv {

struct MeshTraits : public OpenMesh::DefaultTraits {
  // Float points, like the files and like VTK's points: half the memory of
  // doubles, and the bridge to VTK can copy them in one block.
  using Point = OpenMesh::Vec3f;
  using Normal = OpenMesh::Vec3f;
  using Color = OpenMesh::Vec3uc;
};

using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<MeshTraits>;

// Computes face and vertex normals (requesting the properties if needed),
// over the mesh's arrays in face order (mesh/FlatNormals.h).
void computeNormals(PolyMesh& mesh);

} // namespace qv
