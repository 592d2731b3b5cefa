// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Vertex normals split at creases (issue 30), over the same flat arrays as
// FlatNormals. Around each vertex its faces form fans: two faces are in one
// fan when they share an edge at the vertex and their normals differ by at
// most the feature angle (vtkPolyDataNormals' rule, its default 30 degrees,
// also MeshLab's). A vertex on one fan keeps its smooth normal, bit for bit
// what computeFlatNormals gives; a vertex on several (a box's corner, an
// edge of a CAD part) keeps the first fan and gets one copy per other fan,
// each with that fan's normal, so flat faces draw flat and creases sharp.
//
// The split is for drawing only: the copies repeat vertices, the faces keep
// their order and count, so a face id means the same before and after.
#include "mesh/FlatNormals.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace qv {

// Smooth everywhere from this angle up (no edge is sharper than 180).
inline constexpr double kSmoothFeatureAngle = 180.0;
inline constexpr double kDefaultFeatureAngle = 30.0;

struct FeatureSplit {
  // nx ny nz for the nv vertices, then for each copy.
  std::vector<float> normals;
  // The vertex each copy repeats: copy k is drawn as vertex nv + k.
  std::vector<std::uint32_t> copies;
  // The vertices on a crease, in order: their normal is their first fan's.
  // Every other vertex has its smooth normal.
  std::vector<std::uint32_t> creased;
  // The faces' corners re-pointed at the copies, in the input's layout;
  // empty when no vertex was copied (the input's corners stand).
  std::vector<std::uint32_t> corners;
  // Pairs (a, b), a < b: the edges sharper than the angle, the boundary
  // edges (one face) and the non-manifold ones (three or more), as
  // vtkFeatureEdges' defaults draw; filled when asked for.
  std::vector<std::uint32_t> edges;
};

// `featureAngle` in degrees; from kSmoothFeatureAngle up nothing is split
// (normals are the smooth ones). Faces with a corner >= nv are skipped, as
// in computeFlatNormals. Two fixed halves on two threads above a size, so the
// result never depends on the machine's cores.
FeatureSplit splitAtFeatures(const float* points, std::size_t nv, const FaceCorners& faces,
                             double featureAngle, bool wantEdges);

} // namespace qv
