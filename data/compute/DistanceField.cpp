// SPDX-License-Identifier: BSD-3-Clause
// computeDistance (issue 15): each vertex of one mesh to the closest point of
// another mesh's surface, both placed in the world by their matrices.
#include "compute/DistanceField.h"

#include "compute/ComputedFields.h"
#include "compute/FanTriangles.h"
#include "compute/Parallel.h"

#include <vtkCellArray.h>
#include <vtkGenericCell.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStaticCellLocator.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace qv {
namespace {

// A point placed by an (affine) placement matrix.
Vec3 place(const Mat4& m, const PolyMesh::Point& p) {
  return Vec3(m * Vec4(double(p[0]), double(p[1]), double(p[2]), 1.0));
}

// `mesh`'s fan triangles with its points placed by `matrix`, in doubles so
// the world coordinates do not round a second time.
vtkSmartPointer<vtkPolyData> worldTriangles(const PolyMesh& mesh, const Mat4& matrix) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.n_vertices()));
  for (std::size_t i = 0; i < mesh.n_vertices(); ++i) {
    const Vec3 w = place(matrix, mesh.point(PolyMesh::VertexHandle(static_cast<int>(i))));
    points->SetPoint(static_cast<vtkIdType>(i), w.x, w.y, w.z);
  }
  vtkNew<vtkCellArray> cells;
  cells->AllocateEstimate(static_cast<vtkIdType>(mesh.n_faces()), 3);
  for (std::size_t f = 0; f < mesh.n_faces(); ++f) {
    compute::forEachFanTriangle(mesh, PolyMesh::FaceHandle(static_cast<int>(f)),
                                [&cells](int a, int b, int c) {
                                  const vtkIdType ids[3] = {a, b, c};
                                  cells->InsertNextCell(3, ids);
                                });
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(cells);
  return poly;
}

} // namespace

} // namespace qv

namespace qv::compute {

FieldArray distanceField(const PolyMesh& from, const Mat4& fromMatrix, const PolyMesh& to,
                         const Mat4& toMatrix, int threads) {
  if (to.n_faces() == 0) {
    throw std::invalid_argument(
        "distance: the target mesh has no faces, so there is no surface to measure to");
  }
  const vtkSmartPointer<vtkPolyData> surface = worldTriangles(to, toMatrix);
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(surface);
  locator->BuildLocator();
  // vtkPolyData::GetCell(id, vtkGenericCell*) is thread safe once its cells
  // are built from one thread, and the static locator's queries keep their
  // state on the stack; each worker has a generic cell of its own, made here.
  surface->BuildCells();
  threads = std::max(1, threads);
  std::vector<vtkSmartPointer<vtkGenericCell>> cells;
  for (int t = 0; t < threads; ++t) {
    cells.push_back(vtkSmartPointer<vtkGenericCell>::New());
  }

  FieldArray field;
  field.name = "distance";
  field.association = FieldAssociation::Point;
  field.components = 1;
  field.values.resize(from.n_vertices());
  parallelFor(from.n_vertices(), threads, [&](Range range, int index) {
    vtkGenericCell* cell = cells[static_cast<std::size_t>(index)];
    for (std::size_t i = range.begin; i < range.end; ++i) {
      const Vec3 p = place(fromMatrix, from.point(PolyMesh::VertexHandle(static_cast<int>(i))));
      const double x[3] = {p.x, p.y, p.z};
      double closest[3];
      vtkIdType cellId = -1;
      int subId = 0;
      double dist2 = 0.0;
      locator->FindClosestPoint(x, closest, cell, cellId, subId, dist2);
      field.values[i] = cellId >= 0 ? std::sqrt(dist2) : std::numeric_limits<double>::quiet_NaN();
    }
  });
  return field;
}

} // namespace qv::compute

namespace qv {

FieldArray computeDistance(const PolyMesh& from, const Mat4& fromMatrix, const PolyMesh& to,
                           const Mat4& toMatrix) {
  return compute::distanceField(from, fromMatrix, to, toMatrix,
                                compute::defaultThreadCount(from.n_vertices()));
}

} // namespace qv
