// SPDX-License-Identifier: BSD-3-Clause
#include "mesh/MeshBridge.h"

#include "mesh/TwoHalves.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace qv {
namespace {

static_assert(sizeof(PolyMesh::Point) == 3 * sizeof(float), "points must be packed floats");

// A VTK array of `tuples` x `components` values, uninitialized. VTK's own
// arrays come from malloc; these from new[] (freed with delete[], which VTK
// supports), so the executable's operator new (app/HugePageNew.cpp) puts a
// big one on huge pages: a 1M-triangle polydata is 28 MB of fresh memory,
// and at 4 KiB a page its faults cost about 70 ms here before a first frame.
template <typename ArrayT> vtkSmartPointer<ArrayT> newArray(vtkIdType tuples, int components) {
  auto array = vtkSmartPointer<ArrayT>::New();
  array->SetNumberOfComponents(components);
  const vtkIdType n = tuples * components;
  if (n > 0) {
    array->SetArray(new typename ArrayT::ValueType[static_cast<std::size_t>(n)], n, 0,
                    ArrayT::VTK_DATA_ARRAY_DELETE);
  }
  return array;
}

vtkSmartPointer<vtkFloatArray> floatTriples(const float* data, vtkIdType n, const char* name) {
  auto array = newArray<vtkFloatArray>(n, 3);
  if (name) {
    array->SetName(name);
  }
  if (data != nullptr && n > 0) { // without data, the caller fills it
    std::memcpy(array->GetPointer(0), data, static_cast<std::size_t>(n) * 3 * sizeof(float));
  }
  return array;
}

// Faces [begin, end) of a triangle mesh at their fixed places (face i's
// corners at 3i), in fv_range's order (to-vertices of h0, next(h0), prev(h0)),
// read from the kernel's halfedge links rather than by circulating: the
// circulator chased five dependent links a face. Here h0's edge record holds
// h0's and its opposite's to-vertex (the latter is prev(h0)'s), so a face
// costs three: the face, h0's edge, next(h0). False at the first face that is
// deleted or not a triangle.
template <typename Id>
bool fillTriangles(const PolyMesh& mesh, std::size_t begin, std::size_t end, Id* off, Id* con) {
  const bool status = mesh.has_face_status();
  for (std::size_t i = begin; i < end; ++i) {
    const PolyMesh::FaceHandle fh(static_cast<int>(i));
    if (status && mesh.status(fh).deleted()) {
      return false;
    }
    const PolyMesh::HalfedgeHandle h0 = mesh.halfedge_handle(fh);
    const PolyMesh::HalfedgeHandle h1 = mesh.next_halfedge_handle(h0);
    if (mesh.next_halfedge_handle(h1) != mesh.prev_halfedge_handle(h0)) {
      return false; // more than three corners
    }
    con[3 * i] = static_cast<Id>(mesh.to_vertex_handle(h0).idx());
    con[3 * i + 1] = static_cast<Id>(mesh.to_vertex_handle(h1).idx());
    con[3 * i + 2] = static_cast<Id>(mesh.from_vertex_handle(h0).idx());
    off[i + 1] = static_cast<Id>(3 * (i + 1));
  }
  return true;
}

// Any polygons, skipping deleted faces; returns the corners written.
template <typename Id> std::size_t fillPolygons(const PolyMesh& mesh, Id* off, Id* con) {
  std::size_t at = 0;
  std::size_t f = 0;
  for (const auto fh : mesh.faces()) { // skips deleted faces
    const PolyMesh::HalfedgeHandle start = mesh.halfedge_handle(fh);
    PolyMesh::HalfedgeHandle h = start;
    do {
      con[at++] = static_cast<Id>(mesh.to_vertex_handle(h).idx());
      h = mesh.next_halfedge_handle(h);
    } while (h != start);
    off[++f] = static_cast<Id>(at);
  }
  return f;
}

// Polygons as offsets + connectivity. A triangle mesh (every mesh a PLY, STL
// or VTK file gives) is filled in two halves at once, and the two halves also
// copy the other blocks (`alsoLower`, `alsoUpper`): connectivity is most of
// the conversion's time, and each face's place is known beforehand.
template <typename IdArray, class AlsoLower, class AlsoUpper>
vtkSmartPointer<vtkCellArray> buildPolys(const PolyMesh& mesh, AlsoLower&& alsoLower,
                                         AlsoUpper&& alsoUpper) {
  using Id = typename IdArray::ValueType;
  const std::size_t nf = mesh.n_faces();
  auto offsets = newArray<IdArray>(static_cast<vtkIdType>(nf) + 1, 1);
  // Sized for triangles, the common case, so nothing is resized after.
  auto connectivity = newArray<IdArray>(static_cast<vtkIdType>(3 * nf), 1);
  Id* off = offsets->GetPointer(0);
  off[0] = 0;
  bool lowerOk = true;
  bool upperOk = true;
  {
    Id* con = connectivity->GetPointer(0);
    runBothHalves(
        [&] {
          lowerOk = fillTriangles(mesh, 0, nf / 2, off, con);
          alsoLower();
        },
        [&] {
          upperOk = fillTriangles(mesh, nf / 2, nf, off, con);
          alsoUpper();
        });
  }
  if (!lowerOk || !upperOk) {
    // Polygons or deleted faces: every face has as many corners as
    // halfedges, so n_halfedges bounds the total.
    connectivity = newArray<IdArray>(static_cast<vtkIdType>(mesh.n_halfedges()), 1);
    const std::size_t faces = fillPolygons(mesh, off, connectivity->GetPointer(0));
    // The tails go. Shrinking may move an array (VTK copies a block it did
    // not allocate): `off` is not read after.
    const auto corners = static_cast<vtkIdType>(off[faces]);
    offsets->SetNumberOfValues(static_cast<vtkIdType>(faces) + 1);
    connectivity->SetNumberOfValues(corners);
  }
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->SetData(offsets, connectivity);
  return polys;
}

template <typename IdArray>
vtkSmartPointer<vtkCellArray> flatTriangles(const std::uint32_t* tri, std::size_t nf) {
  using Id = typename IdArray::ValueType;
  auto offsets = newArray<IdArray>(static_cast<vtkIdType>(nf) + 1, 1);
  auto connectivity = newArray<IdArray>(static_cast<vtkIdType>(3 * nf), 1);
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
  auto colors = newArray<vtkUnsignedCharArray>(n, 3);
  colors->SetName("Colors");
  if (data != nullptr && n > 0) { // without data, the caller fills it
    std::memcpy(colors->GetPointer(0), data, static_cast<std::size_t>(n) * 3);
  }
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
  // Every array is made here, on this thread; the halves only fill them.
  auto pointArray = floatTriples(nullptr, nv, nullptr);
  vtkSmartPointer<vtkFloatArray> normals;
  if (mesh.has_vertex_normals() && nv > 0) {
    normals = floatTriples(nullptr, nv, "Normals");
  }
  vtkSmartPointer<vtkUnsignedCharArray> colors;
  if (mesh.has_vertex_colors() && nv > 0) {
    colors = colorTriples(nullptr, nv);
  }
  const auto floatBytes = static_cast<std::size_t>(nv) * 3 * sizeof(float);
  auto copyPoints = [&] {
    if (nv > 0) {
      std::memcpy(pointArray->GetPointer(0), mesh.points()[0].data(), floatBytes);
    }
  };
  auto copyAttributes = [&] {
    if (normals) {
      std::memcpy(normals->GetPointer(0), mesh.vertex_normals()[0].data(), floatBytes);
    }
    if (colors) {
      std::memcpy(colors->GetPointer(0), mesh.vertex_colors()[0].data(),
                  static_cast<std::size_t>(nv) * 3);
    }
  };
  if (std::max(mesh.n_halfedges(), 3 * mesh.n_faces()) <
      static_cast<std::size_t>(std::numeric_limits<vtkTypeInt32>::max())) {
    polyData->SetPolys(buildPolys<vtkTypeInt32Array>(mesh, copyPoints, copyAttributes));
  } else {
    polyData->SetPolys(buildPolys<vtkTypeInt64Array>(mesh, copyPoints, copyAttributes));
  }
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(pointArray);
  polyData->SetPoints(points);
  if (normals) {
    polyData->GetPointData()->SetNormals(normals);
  }
  if (colors) {
    polyData->GetPointData()->SetScalars(colors);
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
