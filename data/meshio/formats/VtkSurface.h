// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A VTK dataset's surface as flat arrays (MeshArrays) and fields: polygons
// kept, strips cut into triangles, vertices and lines left out with a
// warning; point and cell arrays carried over (cell values follow the faces
// made from each cell). The polydata must have passed checkPolyDataCells.
#include "meshio/formats/MeshFileScan.h"

class vtkCellArray;
class vtkPolyData;

namespace qv {

// Throws MeshFormatError when a cell lists a point that does not exist or
// its offsets do not run forward; `what` names the cells ("polygons").
void checkCellArray(vtkCellArray* cells, long long points, const char* what);
void checkPolyDataCells(vtkPolyData* polyData);

// Fills scan.arrays, scan.fields, the counts and the warnings.
void scanPolyData(vtkPolyData* polyData, MeshFileScan& scan);

} // namespace qv
