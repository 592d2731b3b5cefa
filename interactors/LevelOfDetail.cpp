#include "LevelOfDetail.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkQuadricClustering.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace qv {

vtkIdType drawnTriangles(vtkPolyData* mesh) {
  vtkCellArray* polys = mesh ? mesh->GetPolys() : nullptr;
  return polys ? polys->GetNumberOfConnectivityIds() - 2 * polys->GetNumberOfCells() : 0;
}

namespace {
// The surface area, fanning each polygon from its first corner.
double surfaceArea(vtkPolyData* mesh) {
  vtkPoints* pts = mesh->GetPoints();
  vtkCellArray* polys = mesh->GetPolys();
  if (!pts || !polys) {
    return 0.0;
  }
  double area = 0.0;
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  auto it = vtk::TakeSmartPointer(polys->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell()) {
    it->GetCurrentCell(n, ids);
    double a[3], b[3], c[3];
    pts->GetPoint(ids[0], a);
    for (vtkIdType k = 1; k + 1 < n; ++k) {
      pts->GetPoint(ids[k], b);
      pts->GetPoint(ids[k + 1], c);
      const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      const double x = u[1] * v[2] - u[2] * v[1], y = u[2] * v[0] - u[0] * v[2],
                   z = u[0] * v[1] - u[1] * v[0];
      area += 0.5 * std::sqrt(x * x + y * y + z * z);
    }
  }
  return area;
}
} // namespace

vtkSmartPointer<vtkPolyData> makeLodProxy(vtkPolyData* full, vtkIdType triangleBudget,
                                          bool copyCellData) {
  double b[6];
  full->GetBounds(b);
  const std::array<double, 3> extent = {b[1] - b[0], b[3] - b[2], b[5] - b[4]};
  const double largest = std::max({extent[0], extent[1], extent[2], 1e-300});
  // Clustering leaves about two triangles per grid cell the surface crosses,
  // and a surface of area A crosses about A / h^2 cells of side h: so
  // h = sqrt(2 A / budget). A grid never finer than the budget allows along
  // the largest side bounds it for degenerate (zero-area) input.
  const double budget = static_cast<double>(std::max<vtkIdType>(triangleBudget, 8));
  const double area = surfaceArea(full);
  const double h = std::max(std::sqrt(2.0 * area / budget), largest / std::sqrt(budget));
  int divisions[3];
  for (int i = 0; i < 3; ++i) {
    divisions[i] =
        std::max(1, static_cast<int>(std::ceil(extent[static_cast<std::size_t>(i)] / h)));
  }
  auto cluster = vtkSmartPointer<vtkQuadricClustering>::New();
  cluster->SetInputData(full);
  cluster->SetNumberOfDivisions(divisions);
  cluster->AutoAdjustNumberOfDivisionsOff();
  cluster->UseInputPointsOff(); // quadric-optimal positions: a smoother proxy
  cluster->SetCopyCellData(copyCellData);
  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
  normals->SetInputConnection(cluster->GetOutputPort());
  normals->SplittingOff(); // smooth shading, like the full mesh
  normals->ConsistencyOff();
  normals->Update();
  auto proxy = vtkSmartPointer<vtkPolyData>::New();
  proxy->ShallowCopy(normals->GetOutput());
  return proxy;
}

} // namespace qv
