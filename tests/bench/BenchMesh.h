// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Meshes the benchmark programs share: a loaded input (cached per process)
// and the grid built straight into OpenMesh.
#include "BenchInputs.h"
#include "mesh/Mesh.h"
#include "meshio/MeshLoader.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace qvbench {

// The PLY input of a size, loaded once per process through qv::loadMesh (so
// it has the face and vertex normals quatview computes). Benchmarks may
// recompute its normals, nothing else.
inline qv::PolyMesh& loadedPly(const GridSize& g) {
  static std::map<std::string, std::unique_ptr<qv::LoadedMesh>> cache;
  auto& slot = cache[g.name];
  if (!slot) {
    slot = std::make_unique<qv::LoadedMesh>(qv::loadMesh(inputPath(inputDir(), g, "ply")));
  }
  return *slot->mesh;
}

// The grid added face by face (OpenMesh's own way to build a mesh).
inline void buildGrid(const GridSize& g, qv::PolyMesh& mesh) {
  std::vector<float> points;
  std::vector<std::uint32_t> triangles;
  gridArrays(g, points, triangles);
  mesh.clear();
  mesh.reserve(g.vertices(), g.vertices() + g.triangles(), g.triangles());
  for (std::size_t i = 0; i < g.vertices(); ++i) {
    mesh.add_vertex(qv::PolyMesh::Point(points[3 * i], points[3 * i + 1], points[3 * i + 2]));
  }
  for (std::size_t t = 0; t < g.triangles(); ++t) {
    mesh.add_face(qv::PolyMesh::VertexHandle(static_cast<int>(triangles[3 * t])),
                  qv::PolyMesh::VertexHandle(static_cast<int>(triangles[3 * t + 1])),
                  qv::PolyMesh::VertexHandle(static_cast<int>(triangles[3 * t + 2])));
  }
}

// Bytes an OpenMesh mesh holds: its connectivity arrays and every property.
inline std::size_t openMeshBytes(const qv::PolyMesh& m) {
  std::size_t bytes = m.n_vertices() * sizeof(qv::PolyMesh::Vertex) +
                      m.n_edges() * sizeof(qv::PolyMesh::Edge) +
                      m.n_faces() * sizeof(qv::PolyMesh::Face);
  auto sum = [&bytes](auto begin, auto end) {
    for (auto it = begin; it != end; ++it) {
      if (*it) {
        bytes += (*it)->size_of();
      }
    }
  };
  sum(m.vprops_begin(), m.vprops_end());
  sum(m.hprops_begin(), m.hprops_end());
  sum(m.eprops_begin(), m.eprops_end());
  sum(m.fprops_begin(), m.fprops_end());
  sum(m.mprops_begin(), m.mprops_end());
  return bytes;
}

} // namespace qvbench
