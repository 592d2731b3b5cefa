#include "mesh/MeshBridge.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>

#include <cstring>
#include <limits>
#include <stdexcept>

namespace qv {
namespace {

static_assert(sizeof(PolyMesh::Point) == 3 * sizeof(float), "points must be packed floats");

vtkSmartPointer<vtkFloatArray> floatTriples(const float* data, vtkIdType n, const char* name) {
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(n);
  if (name) {
    array->SetName(name);
  }
  if (n > 0) {
    std::memcpy(array->GetPointer(0), data, static_cast<std::size_t>(n) * 3 * sizeof(float));
  }
  return array;
}

template <typename IdArray> vtkSmartPointer<vtkCellArray> buildPolys(const PolyMesh& mesh) {
  using Id = typename IdArray::ValueType;
  auto offsets = vtkSmartPointer<IdArray>::New();
  auto connectivity = vtkSmartPointer<IdArray>::New();
  offsets->SetNumberOfValues(static_cast<vtkIdType>(mesh.n_faces()) + 1);
  // Each face has as many corners as halfedges; n_halfedges bounds the total.
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(mesh.n_halfedges()));
  Id* off = offsets->GetPointer(0);
  Id* con = connectivity->GetPointer(0);
  Id at = 0;
  vtkIdType f = 0;
  off[0] = 0;
  for (const auto fh : mesh.faces()) {
    for (const auto vh : mesh.fv_range(fh)) {
      con[at++] = static_cast<Id>(vh.idx());
    }
    off[++f] = at;
  }
  // Deleted faces (after garbage collection there are none) leave a tail.
  offsets->SetNumberOfValues(f + 1);
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(at));
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->SetData(offsets, connectivity);
  return polys;
}

template <typename IdArray>
vtkSmartPointer<vtkCellArray> flatTriangles(const std::uint32_t* tri, std::size_t nf) {
  using Id = typename IdArray::ValueType;
  auto offsets = vtkSmartPointer<IdArray>::New();
  auto connectivity = vtkSmartPointer<IdArray>::New();
  offsets->SetNumberOfValues(static_cast<vtkIdType>(nf) + 1);
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(3 * nf));
  Id* off = offsets->GetPointer(0);
  for (std::size_t f = 0; f <= nf; ++f) {
    off[f] = static_cast<Id>(3 * f);
  }
  Id* con = connectivity->GetPointer(0);
  for (std::size_t i = 0; i < 3 * nf; ++i) {
    con[i] = static_cast<Id>(tri[i]);
  }
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->SetData(offsets, connectivity);
  return polys;
}

vtkSmartPointer<vtkUnsignedCharArray> colorTriples(const unsigned char* data, vtkIdType n) {
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetName("Colors");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(n);
  std::memcpy(colors->GetPointer(0), data, static_cast<std::size_t>(n) * 3);
  return colors;
}

} // namespace

vtkSmartPointer<vtkPolyData> toPolyData(const float* points, std::size_t nv,
                                        const std::uint32_t* triangles, std::size_t nf,
                                        const float* normals, const unsigned char* colors) {
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  const auto n = static_cast<vtkIdType>(nv);
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetData(floatTriples(points, n, nullptr));
  polyData->SetPoints(pts);
  // As the mesh's: 32-bit ids while its halfedges (2 per triangle side) fit.
  if (6 * nf < static_cast<std::size_t>(std::numeric_limits<vtkTypeInt32>::max())) {
    polyData->SetPolys(flatTriangles<vtkTypeInt32Array>(triangles, nf));
  } else {
    polyData->SetPolys(flatTriangles<vtkTypeInt64Array>(triangles, nf));
  }
  if (normals != nullptr && n > 0) {
    polyData->GetPointData()->SetNormals(floatTriples(normals, n, "Normals"));
  }
  if (colors != nullptr && n > 0) {
    polyData->GetPointData()->SetScalars(colorTriples(colors, n));
  }
  return polyData;
}

vtkSmartPointer<vtkPolyData> toPolyData(const PolyMesh& mesh) {
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  const auto nv = static_cast<vtkIdType>(mesh.n_vertices());
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(floatTriples(nv > 0 ? mesh.points()[0].data() : nullptr, nv, nullptr));
  polyData->SetPoints(points);

  if (mesh.n_halfedges() < static_cast<std::size_t>(std::numeric_limits<vtkTypeInt32>::max())) {
    polyData->SetPolys(buildPolys<vtkTypeInt32Array>(mesh));
  } else {
    polyData->SetPolys(buildPolys<vtkTypeInt64Array>(mesh));
  }

  if (mesh.has_vertex_normals() && nv > 0) {
    polyData->GetPointData()->SetNormals(
        floatTriples(mesh.vertex_normals()[0].data(), nv, "Normals"));
  }
  if (mesh.has_vertex_colors() && nv > 0) {
    polyData->GetPointData()->SetScalars(colorTriples(mesh.vertex_colors()[0].data(), nv));
  }
  return polyData;
}

void updatePolyDataGeometry(const PolyMesh& mesh, vtkPolyData* polyData) {
  const auto nv = static_cast<vtkIdType>(mesh.n_vertices());
  if (!polyData || !polyData->GetPoints() || polyData->GetNumberOfPoints() != nv) {
    throw std::logic_error("updatePolyDataGeometry: the polydata does not match the mesh");
  }
  if (nv == 0) {
    return;
  }
  auto* pts = vtkFloatArray::SafeDownCast(polyData->GetPoints()->GetData());
  if (!pts) {
    throw std::logic_error("updatePolyDataGeometry: points are not float");
  }
  std::memcpy(pts->GetPointer(0), mesh.points()[0].data(),
              static_cast<std::size_t>(nv) * 3 * sizeof(float));
  pts->Modified();
  polyData->GetPoints()->Modified();
  if (mesh.has_vertex_normals()) {
    polyData->GetPointData()->SetNormals(
        floatTriples(mesh.vertex_normals()[0].data(), nv, "Normals"));
  }
  polyData->Modified();
}

} // namespace qv
