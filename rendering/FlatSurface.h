// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A polydata's points and polygons as flat arrays, copied (a worker must not
// read the scene's polydata while a bake writes into it), for the plain
// functions of data/ that take arrays: the feature split, thresholds, free
// points.
#include "mesh/FlatNormals.h"

#include <cstddef>
#include <cstdint>
#include <vector>

class vtkPolyData;

namespace qv {

struct FlatSurface {
  std::vector<float> points;
  std::vector<std::uint32_t> corners;
  std::vector<std::size_t> offsets; // empty: all triangles
  std::size_t faces = 0;
  FaceCorners view() const {
    return {corners.data(), offsets.empty() ? nullptr : offsets.data(), faces};
  }
};

// Only polygons, and ids within 32 bits: a surface with free points, lines
// or strips is drawn as it is.
bool splittable(vtkPolyData* s);

// `withPoints`: the points too (else only the polygons).
FlatSurface flatten(vtkPolyData* s, bool withPoints = true);

} // namespace qv
