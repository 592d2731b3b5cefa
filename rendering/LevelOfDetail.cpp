// SPDX-License-Identifier: BSD-3-Clause
#include "LevelOfDetail.h"

#include "mesh/FlatNormals.h"
#include "mesh/MeshBridge.h"
#include "mesh/VertexClustering.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkQuadricClustering.h>
#include <vtkTypeInt32Array.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace qv {

vtkIdType drawnTriangles(vtkPolyData* mesh) {
  vtkCellArray* polys = mesh ? mesh->GetPolys() : nullptr;
  return polys ? polys->GetNumberOfConnectivityIds() - 2 * polys->GetNumberOfCells() : 0;
}

namespace {
// The surface area, fanning each polygon from its first corner, through
// VTK's accessors (any point type).
double vtkSurfaceArea(vtkPolyData* mesh) {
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
      area += triangleArea(a, b, c);
    }
  }
  return area;
}
// vtkQuadricClustering with smooth normals: for points that are not floats
// (a VTK file's doubles), which the flat clustering does not read.
vtkSmartPointer<vtkPolyData> quadricProxy(vtkPolyData* full, std::array<int, 3> divisions,
                                          bool copyCellData) {
  auto cluster = vtkSmartPointer<vtkQuadricClustering>::New();
  cluster->SetInputData(full);
  cluster->SetNumberOfDivisions(divisions.data());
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

// The clustering grid over bounds `b`. Clustering leaves about two triangles
// per grid cell the surface crosses, and a surface of area A crosses about
// A / h^2 cells of side h: so h = sqrt(2 A / budget). A grid never finer
// than the budget allows along the largest side bounds it for degenerate
// (zero-area) input.
ClusterGrid gridFor(const double b[6], double area, vtkIdType triangleBudget) {
  const std::array<double, 3> extent = {b[1] - b[0], b[3] - b[2], b[5] - b[4]};
  const double largest = std::max({extent[0], extent[1], extent[2], 1e-300});
  const double budget = static_cast<double>(std::max<vtkIdType>(triangleBudget, 8));
  const double h = std::max(std::sqrt(2.0 * area / budget), largest / std::sqrt(budget));
  ClusterGrid grid;
  for (std::size_t i = 0; i < 3; ++i) {
    grid.origin[i] = b[2 * i];
    grid.divisions[i] = std::max(1, static_cast<int>(std::ceil(extent[i] / h)));
    grid.cell[i] = extent[i] > 0.0 ? extent[i] / grid.divisions[i] : 1.0;
  }
  return grid;
}

// The bounds of every point (VTK's polydata bounds leave out points no cell
// uses; both flat paths take all, so a copy's proxy is the polydata's).
void pointBounds(const float* points, std::size_t nv, double b[6]) {
  for (std::size_t a = 0; a < 3; ++a) {
    b[2 * a] = nv > 0 ? points[a] : 0.0;
    b[2 * a + 1] = b[2 * a];
  }
  for (std::size_t v = 1; v < nv; ++v) {
    for (std::size_t a = 0; a < 3; ++a) {
      const double x = points[3 * v + a];
      b[2 * a] = std::min(b[2 * a], x);
      b[2 * a + 1] = std::max(b[2 * a + 1], x);
    }
  }
}

// The flat arrays' clusters within bounds `b`.
template <typename Id>
ClusteredMesh clusterArrays(const float* points, std::size_t nv, const Id* offsets,
                            const Id* connectivity, std::size_t nf, const double b[6],
                            vtkIdType triangleBudget) {
  const double area = surfaceArea(points, nv, offsets, connectivity, nf);
  return clusterVertices(points, nv, offsets, connectivity, nf, gridFor(b, area, triangleBudget));
}

// The clusters as a polydata with smooth normals, like the full mesh's.
vtkSmartPointer<vtkPolyData> drawable(const ClusteredMesh& c) {
  const std::size_t np = c.points.size() / 3;
  const std::size_t nt = c.triangles.size() / 3;
  const FlatNormals normals =
      computeFlatNormals(c.points.data(), np, {c.triangles.data(), nullptr, nt}, false);
  return toPolyData(c.points.data(), np, c.triangles.data(), nt, normals.vertex.data(), nullptr);
}
} // namespace

vtkSmartPointer<vtkPolyData> makeLodProxy(vtkPolyData* full, vtkIdType triangleBudget,
                                          bool copyCellData) {
  double b[6];
  auto* points =
      full->GetPoints() ? vtkFloatArray::FastDownCast(full->GetPoints()->GetData()) : nullptr;
  vtkCellArray* polys = full->GetPolys();
  if (points == nullptr || polys == nullptr) {
    // Not floats (a polydata from outside toPolyData): VTK's filter.
    full->GetBounds(b);
    return quadricProxy(full, gridFor(b, vtkSurfaceArea(full), triangleBudget).divisions,
                        copyCellData);
  }
  const auto nv = static_cast<std::size_t>(points->GetNumberOfTuples());
  pointBounds(points->GetPointer(0), nv, b);
  const auto nf = static_cast<std::size_t>(polys->GetNumberOfCells());
  const ClusteredMesh c =
      polys->IsStorage64Bit()
          ? clusterArrays(points->GetPointer(0), nv, polys->GetOffsetsArray64()->GetPointer(0),
                          polys->GetConnectivityArray64()->GetPointer(0), nf, b, triangleBudget)
          : clusterArrays(points->GetPointer(0), nv, polys->GetOffsetsArray32()->GetPointer(0),
                          polys->GetConnectivityArray32()->GetPointer(0), nf, b, triangleBudget);
  vtkSmartPointer<vtkPolyData> proxy = drawable(c);
  if (copyCellData) {
    // Each proxy triangle takes the values of the input face it came from.
    vtkCellData* from = full->GetCellData();
    vtkCellData* to = proxy->GetCellData();
    const auto nt = static_cast<vtkIdType>(c.sourceFace.size());
    to->CopyAllocate(from, nt);
    for (vtkIdType t = 0; t < nt; ++t) {
      to->CopyData(from, static_cast<vtkIdType>(c.sourceFace[static_cast<std::size_t>(t)]), t);
    }
  }
  return proxy;
}

vtkSmartPointer<vtkPolyData> makePointSample(vtkPolyData* full, vtkIdType maxPoints) {
  const vtkIdType np = full->GetNumberOfPoints();
  const vtkIdType stride =
      std::max<vtkIdType>(1, (np + maxPoints - 1) / std::max<vtkIdType>(maxPoints, 1));
  const vtkIdType n = (np + stride - 1) / stride;
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(n);
  vtkDataArray* fullNormals = full->GetPointData()->GetNormals();
  auto normals = vtkSmartPointer<vtkFloatArray>::New();
  if (fullNormals) {
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(n);
    normals->SetName("Normals");
  }
  auto offsets = vtkSmartPointer<vtkTypeInt32Array>::New();
  auto connectivity = vtkSmartPointer<vtkTypeInt32Array>::New();
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i) {
    double p[3];
    full->GetPoint(i * stride, p);
    points->SetPoint(i, p);
    if (fullNormals) {
      normals->SetTuple(i, fullNormals->GetTuple(i * stride));
    }
    offsets->SetValue(i, static_cast<vtkTypeInt32>(i));
    connectivity->SetValue(i, static_cast<vtkTypeInt32>(i));
  }
  offsets->SetValue(n, static_cast<vtkTypeInt32>(n));
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  verts->SetData(offsets, connectivity);
  auto sample = vtkSmartPointer<vtkPolyData>::New();
  sample->SetPoints(points);
  sample->SetVerts(verts);
  if (fullNormals) {
    sample->GetPointData()->SetNormals(normals);
  }
  return sample;
}

LodSource lodSourceOf(vtkPolyData* full) {
  LodSource s;
  auto* points =
      full->GetPoints() ? vtkFloatArray::FastDownCast(full->GetPoints()->GetData()) : nullptr;
  vtkCellArray* polys = full->GetPolys();
  if (points == nullptr || polys == nullptr || points->GetNumberOfTuples() == 0) {
    return s;
  }
  const float* p = points->GetPointer(0);
  s.points.assign(p, p + 3 * points->GetNumberOfTuples());
  auto copy = [](auto* array, auto& to) {
    const auto* v = array->GetPointer(0);
    to.assign(v, v + array->GetNumberOfValues());
  };
  if (polys->IsStorage64Bit()) {
    copy(polys->GetOffsetsArray64(), s.offsets64);
    copy(polys->GetConnectivityArray64(), s.connectivity64);
  } else {
    copy(polys->GetOffsetsArray32(), s.offsets32);
    copy(polys->GetConnectivityArray32(), s.connectivity32);
  }
  return s;
}

vtkSmartPointer<vtkPolyData> makeLodProxy(const LodSource& source, vtkIdType triangleBudget) {
  const std::size_t nv = source.points.size() / 3;
  double b[6];
  pointBounds(source.points.data(), nv, b);
  const bool wide = !source.offsets64.empty();
  const std::size_t nf = (wide ? source.offsets64.size() : source.offsets32.size());
  if (nv == 0 || nf < 2) {
    return drawable(ClusteredMesh{});
  }
  return drawable(wide ? clusterArrays(source.points.data(), nv, source.offsets64.data(),
                                       source.connectivity64.data(), nf - 1, b, triangleBudget)
                       : clusterArrays(source.points.data(), nv, source.offsets32.data(),
                                       source.connectivity32.data(), nf - 1, b, triangleBudget));
}

} // namespace qv
