// SPDX-License-Identifier: BSD-3-Clause
#include "FlatSurface.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>

#include <algorithm>
#include <limits>

namespace qv {

// Only polygons are split: a surface with free points, lines or strips is
// drawn as it is, as are ids past 32 bits.
bool splittable(vtkPolyData* s) {
  return s != nullptr && s->GetPolys() != nullptr && s->GetNumberOfPolys() > 0 &&
         s->GetNumberOfVerts() == 0 && s->GetNumberOfLines() == 0 && s->GetNumberOfStrips() == 0 &&
         s->GetPoints() != nullptr &&
         s->GetNumberOfPoints() < std::numeric_limits<std::uint32_t>::max();
}

FlatSurface flatten(vtkPolyData* s, bool withPoints) {
  FlatSurface f;
  const vtkIdType nv = withPoints ? s->GetNumberOfPoints() : 0;
  f.points.resize(3 * static_cast<std::size_t>(nv));
  vtkDataArray* xyz = s->GetPoints()->GetData();
  if (nv == 0) {
    // only the polygons
  } else if (auto* floats = vtkFloatArray::SafeDownCast(xyz)) {
    std::copy_n(floats->GetPointer(0), f.points.size(), f.points.begin());
  } else {
    for (vtkIdType i = 0; i < nv; ++i) {
      double p[3];
      xyz->GetTuple(i, p);
      for (int c = 0; c < 3; ++c) {
        f.points[3 * static_cast<std::size_t>(i) + c] = static_cast<float>(p[c]);
      }
    }
  }
  vtkCellArray* polys = s->GetPolys();
  vtkDataArray* conn = polys->GetConnectivityArray();
  const vtkIdType corners = conn->GetNumberOfTuples();
  f.corners.resize(static_cast<std::size_t>(corners));
  // Plain copies of VTK's two storages (ids fit: splittable); a virtual call
  // a corner was a tenth of a second at 5M triangles.
  if (auto* narrow = vtkTypeInt32Array::FastDownCast(conn)) {
    std::copy_n(narrow->GetPointer(0), corners, f.corners.begin());
  } else if (auto* wide = vtkTypeInt64Array::FastDownCast(conn)) {
    std::copy_n(wide->GetPointer(0), corners, f.corners.begin());
  } else {
    for (vtkIdType c = 0; c < corners; ++c) {
      f.corners[static_cast<std::size_t>(c)] = static_cast<std::uint32_t>(conn->GetComponent(c, 0));
    }
  }
  f.faces = static_cast<std::size_t>(polys->GetNumberOfCells());
  if (polys->IsHomogeneous() != 3) {
    vtkDataArray* offsets = polys->GetOffsetsArray();
    f.offsets.resize(f.faces + 1);
    for (std::size_t i = 0; i <= f.faces; ++i) {
      f.offsets[i] = static_cast<std::size_t>(offsets->GetComponent(static_cast<vtkIdType>(i), 0));
    }
  }
  return f;
}

} // namespace qv
