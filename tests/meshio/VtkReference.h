// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Counts, bounds and area of a mesh file as VTK's own readers see it, to
// compare quatview's loader against an independent implementation.
#include "meshio/MeshLoader.h"

#include <array>
#include <cstddef>
#include <string>

class vtkPolyData;

namespace qvtest {

struct MeshSummary {
  std::size_t points = 0;
  std::size_t polygons = 0;
  std::array<double, 6> bounds{}; // xmin, xmax, ymin, ymax, zmin, zmax
  double area = 0.0;
};

// Reads with vtkPLYReader, vtkSTLReader or vtkOBJReader (by extension).
MeshSummary readWithVtk(const std::string& path);
// The numbers of polydata VTK made (a reader's output, a surface filter's).
MeshSummary summaryOf(vtkPolyData* pd);
// The same numbers for a mesh quatview loaded.
MeshSummary summarize(const qv::LoadedMesh& loaded);

} // namespace qvtest
