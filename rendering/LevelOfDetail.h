// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The level-of-detail proxy a big mesh is drawn with while the mouse drags
// (as ParaView does): the full mesh again as soon as the motion stops.
#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <vector>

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

// Every k-th point of `full` (k so that at most about `maxPoints` remain) as
// vertices, with their normals: what a drag draws of a big mesh in the
// moment before its proxy is made, as vtkLODActor's point-cloud level does.
// Milliseconds to make and to draw, where a frame of the full mesh of 10M
// triangles takes 300-400 ms on llvmpipe.
vtkSmartPointer<vtkPolyData> makePointSample(vtkPolyData* full, vtkIdType maxPoints);

// For a proxy made on a worker thread: what it is made of, copied on the
// calling thread into plain arrays (from operator new, so a big copy lands on
// huge pages: a deep copy of a 10M-triangle polydata into VTK's malloc'd
// arrays took 290 ms of the window's time), so no VTK object is shared with
// the worker. Empty (points and polygons both) when the points are not
// floats: the caller copies the polydata instead.
struct LodSource {
  std::vector<float> points;
  // As the polydata stores its polygons: one pair is filled.
  std::vector<vtkTypeInt32> offsets32, connectivity32;
  std::vector<vtkTypeInt64> offsets64, connectivity64;
  bool empty() const { return points.empty(); }
};
LodSource lodSourceOf(vtkPolyData* full);

// makeLodProxy(full, triangleBudget) for the polydata `source` was copied
// from, made from the copy (any thread).
vtkSmartPointer<vtkPolyData> makeLodProxy(const LodSource& source, vtkIdType triangleBudget);

} // namespace qv
