// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A mesh simplified for drawing while the view moves (the level-of-detail
// proxy, interactors/LevelOfDetail.h): vertices snapped into the cells of a
// grid, one point per occupied cell at the mean of its vertices, and each
// triangle whose corners land in three different cells kept once. The
// classic vertex clustering (Rossignac and Borrel 1993); what
// vtkQuadricClustering does with a mean instead of each cell's quadric-optimal
// point, in one pass over flat arrays: at 10M triangles it took 820 ms
// through VTK's filter, so a drag right after opening a big mesh drew full
// frames until the proxy came.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace qv {

struct ClusterGrid {
  std::array<double, 3> origin{}; // the grid's lowest corner
  std::array<double, 3> cell{};   // cell sizes (> 0)
  std::array<int, 3> divisions{}; // cells along each axis (>= 1)
};

struct ClusteredMesh {
  std::vector<float> points;            // x y z per cluster
  std::vector<std::uint32_t> triangles; // cluster triples
  std::vector<std::size_t> sourceFace;  // per triangle: the input face it came from
};

// `faces` as offsets + connectivity (VTK's cell array layout; offsets has
// faceCount + 1 entries). Polygons are fanned from their first corner. A
// corner index outside [0, nv) is skipped with its face. Runs the vertex
// pass on two threads.
template <typename Id>
ClusteredMesh clusterVertices(const float* points, std::size_t nv, const Id* offsets,
                              const Id* connectivity, std::size_t faceCount,
                              const ClusterGrid& grid);

// The area of triangle a b c.
double triangleArea(const double a[3], const double b[3], const double c[3]);

// The area of those faces (polygons fanned from their first corner), for
// sizing the grid; corners outside [0, nv) are skipped with their face.
template <typename Id>
double surfaceArea(const float* points, std::size_t nv, const Id* offsets, const Id* connectivity,
                   std::size_t faceCount);

} // namespace qv
