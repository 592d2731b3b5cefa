#pragma once
// The level-of-detail proxy a big mesh is drawn with while the mouse drags
// (as ParaView does): the full mesh again as soon as the motion stops.
#include <vtkSmartPointer.h>
#include <vtkType.h>

class vtkPolyData;

namespace qv {

// Triangles drawn (a polygon of k corners counts k - 2).
vtkIdType drawnTriangles(vtkPolyData* mesh);

// A simplified copy of `full` with at most about `triangleBudget` triangles
// (vtkQuadricClustering on a grid sized to the bounds, then smooth point
// normals): the same silhouette to within a grid cell, a fraction of the
// cost to draw. Point colours are not carried over; with `copyCellData` the
// cell data is (each proxy triangle takes the values of an input cell it
// came from), which is how a coloured mesh keeps its colours in a drag.
vtkSmartPointer<vtkPolyData> makeLodProxy(vtkPolyData* full, vtkIdType triangleBudget,
                                          bool copyCellData = false);

} // namespace qv
