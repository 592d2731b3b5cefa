// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/DirectBuild.h"

#include "mesh/TriangleMeshBuilder.h"

#include <cstring>

namespace qv {

bool directCandidate(const MeshFileScan& scan) {
  const MeshArrays& a = scan.arrays;
  // Degenerate faces take OpenMesh's path, which drops them and says so (as
  // it re-adds non-manifold ones: buildTriangleMesh refuses those).
  return scan.degenerateFaces == 0 && scan.nonManifoldEdges == 0 && scan.faces > 0 &&
         a.allTriangles() && a.faceCount() == scan.faces && a.vertexCount() == scan.vertices;
}

bool buildDirect(const MeshFileScan& scan, PolyMesh& mesh) {
  const MeshArrays& a = scan.arrays;
  if (!directCandidate(scan)) {
    return false;
  }
  if (!buildTriangleMesh(a.points.data(), a.vertexCount(), a.faceIndices.data(), a.faceCount(),
                         mesh)) {
    mesh.clear();
    return false;
  }
  const std::size_t nv = mesh.n_vertices();
  if (nv > 0 && a.normals.size() == 3 * nv && mesh.has_vertex_normals()) {
    std::memcpy(mesh.property(mesh.vertex_normals_pph()).data_vector()[0].data(), a.normals.data(),
                12 * nv);
  }
  if (nv > 0 && a.colors.size() == 3 * nv && mesh.has_vertex_colors()) {
    std::memcpy(mesh.property(mesh.vertex_colors_pph()).data_vector()[0].data(), a.colors.data(),
                3 * nv);
  }
  return true;
}

} // namespace qv
