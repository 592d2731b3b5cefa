// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/formats/VtkSurface.h"

#include "meshio/formats/ArrayFaceCounts.h"
#include "meshio/formats/MeshFormatError.h"
#include "meshio/formats/TextScan.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <limits>

namespace qv {
namespace {

// Offsets and connectivity as plain integers (VTK stores 32 or 64 bits).
long long valueAt(vtkDataArray* a, vtkIdType i) {
  return static_cast<long long>(a->GetComponent(i, 0));
}

// Every array of an attribute set must have one tuple per element.
void checkLengths(vtkFieldData* data, vtkIdType expected, const char* what, const char* per) {
  for (int i = 0; i < data->GetNumberOfArrays(); ++i) {
    vtkAbstractArray* a = data->GetAbstractArray(i);
    if (a == nullptr) {
      continue;
    }
    if (a->GetNumberOfTuples() != expected) {
      const char* name = a->GetName();
      throw MeshFormatError(std::string(what) + " array " + quoted(name ? name : "(unnamed)") +
                            " has " + std::to_string(a->GetNumberOfTuples()) + " values for " +
                            std::to_string(expected) + " " + per);
    }
  }
}

std::string fieldName(vtkAbstractArray* a, const char* kind, int index) {
  const char* name = a->GetName();
  if (name != nullptr && name[0] != '\0') {
    return name;
  }
  return std::string("unnamed ") + kind + " array " + std::to_string(index + 1);
}

// Empty fields for the numeric arrays of `data`, except those drawn as the
// normals or colours; counts in `ignored` the arrays that are not numeric.
std::vector<vtkDataArray*> takeArrays(vtkFieldData* data, const vtkAbstractArray* skipA,
                                      const vtkAbstractArray* skipB, FieldAssociation association,
                                      FieldList& fields, std::size_t& ignored) {
  std::vector<vtkDataArray*> sources;
  for (int i = 0; i < data->GetNumberOfArrays(); ++i) {
    vtkAbstractArray* abstract = data->GetAbstractArray(i);
    auto* a = vtkDataArray::SafeDownCast(abstract);
    if (abstract == nullptr || abstract == skipA || abstract == skipB) {
      continue;
    }
    if (a == nullptr || a->GetNumberOfComponents() < 1) {
      ++ignored;
      continue;
    }
    FieldArray f;
    f.name = fieldName(a, association == FieldAssociation::Point ? "point" : "cell",
                       static_cast<int>(i));
    f.association = association;
    f.components = a->GetNumberOfComponents();
    fields.push_back(std::move(f));
    sources.push_back(a);
  }
  return sources;
}

void appendTuple(vtkDataArray* a, vtkIdType tuple, FieldArray& f) {
  for (int c = 0; c < f.components; ++c) {
    f.values.push_back(a->GetComponent(tuple, c));
  }
}

// Normals VTK marks as such, if they are three finite components.
vtkDataArray* usableNormals(vtkPolyData* pd) {
  vtkDataArray* n = pd->GetPointData()->GetNormals();
  return (n != nullptr && n->GetNumberOfComponents() == 3) ? n : nullptr;
}

// Colours: unsigned char scalars of 3 or 4 components (what VTK's PLY and
// OBJ readers make), drawn as the file's colours.
vtkUnsignedCharArray* usableColors(vtkPolyData* pd) {
  auto* c = vtkUnsignedCharArray::SafeDownCast(pd->GetPointData()->GetScalars());
  return (c != nullptr && (c->GetNumberOfComponents() == 3 || c->GetNumberOfComponents() == 4))
             ? c
             : nullptr;
}

// "1 line", "2 vertex cells", "2 vertex cells and 1 line".
std::string vertsAndLines(vtkIdType verts, vtkIdType lines) {
  std::string v = counted(static_cast<std::size_t>(verts), "vertex cell", "vertex cells");
  std::string l = counted(static_cast<std::size_t>(lines), "line", "lines");
  return verts == 0 ? l : lines == 0 ? v : v + " and " + l;
}

} // namespace

void checkCellArray(vtkCellArray* cells, long long points, const char* what) {
  if (cells == nullptr || cells->GetNumberOfCells() == 0) {
    return;
  }
  vtkDataArray* offsets = cells->GetOffsetsArray();
  vtkDataArray* connectivity = cells->GetConnectivityArray();
  if (offsets == nullptr || connectivity == nullptr) {
    throw MeshFormatError(std::string("its ") + what + " have no connectivity");
  }
  const vtkIdType nOffsets = offsets->GetNumberOfTuples();
  const long long size = connectivity->GetNumberOfTuples();
  long long previous = 0;
  for (vtkIdType i = 0; i < nOffsets; ++i) {
    const long long o = valueAt(offsets, i);
    if ((i == 0 && o != 0) || o < previous || o > size) {
      throw MeshFormatError(std::string("its ") + what + " are malformed: cell " +
                            std::to_string(i == 0 ? 0 : i - 1) + " has an impossible extent");
    }
    previous = o;
  }
  if (previous != size) {
    throw MeshFormatError(std::string("its ") + what + " list " + std::to_string(size) +
                          " point ids but the cells use " + std::to_string(previous));
  }
  for (vtkIdType j = 0; j < size; ++j) {
    const long long id = valueAt(connectivity, j);
    if (id < 0 || id >= points) {
      throw MeshFormatError(std::string("one of its ") + what + " refers to point " +
                            std::to_string(id) + " but there are " +
                            counted(static_cast<std::size_t>(points), "point", "points"));
    }
  }
}

void checkPolyDataCells(vtkPolyData* pd) {
  vtkPoints* points = pd->GetPoints();
  const long long np = points ? points->GetNumberOfPoints() : 0;
  if (np == 0) {
    throw MeshFormatError("contains no points");
  }
  if (np > std::numeric_limits<int>::max()) {
    throw MeshFormatError("has more points than OpenMesh can index");
  }
  for (vtkIdType i = 0; i < np; ++i) {
    double p[3];
    points->GetPoint(i, p);
    for (double c : p) {
      if (!std::isfinite(c) || std::fabs(c) > std::numeric_limits<float>::max()) {
        throw MeshFormatError("point " + std::to_string(i) +
                              " has a coordinate that is not a finite float");
      }
    }
  }
  checkCellArray(pd->GetVerts(), np, "vertex cells");
  checkCellArray(pd->GetLines(), np, "lines");
  checkCellArray(pd->GetPolys(), np, "polygons");
  checkCellArray(pd->GetStrips(), np, "triangle strips");
  checkLengths(pd->GetPointData(), np, "point", "points");
  checkLengths(pd->GetCellData(), pd->GetNumberOfCells(), "cell", "cells");
}

void scanPolyData(vtkPolyData* pd, MeshFileScan& scan) {
  const vtkIdType np = pd->GetNumberOfPoints();
  const vtkIdType nVerts = pd->GetNumberOfVerts(), nLines = pd->GetNumberOfLines();
  const vtkIdType nPolys = pd->GetNumberOfPolys(), nStrips = pd->GetNumberOfStrips();
  // Points with no cells, or vertex cells, and no surface: a point cloud
  // (scans, particles). Lines alone are neither: refused.
  if (nPolys == 0 && nStrips == 0 && nVerts == 0 && nLines > 0) {
    throw MeshFormatError("has no surface, only " + vertsAndLines(nVerts, nLines));
  }
  scan.vertexCells = nVerts > 0;
  MeshArrays& a = scan.arrays;
  a.points.resize(3 * static_cast<std::size_t>(np));
  for (vtkIdType i = 0; i < np; ++i) {
    double p[3];
    pd->GetPoint(i, p);
    for (int c = 0; c < 3; ++c) {
      a.points[3 * static_cast<std::size_t>(i) + static_cast<std::size_t>(c)] =
          static_cast<float>(p[c]);
    }
  }
  vtkDataArray* normals = usableNormals(pd);
  vtkUnsignedCharArray* colors = usableColors(pd);
  if (normals != nullptr) {
    a.normals.resize(3 * static_cast<std::size_t>(np));
    for (vtkIdType i = 0; i < np; ++i) {
      for (int c = 0; c < 3; ++c) {
        a.normals[3 * static_cast<std::size_t>(i) + static_cast<std::size_t>(c)] =
            static_cast<float>(normals->GetComponent(i, c));
      }
    }
  }
  if (colors != nullptr) {
    a.colors.resize(3 * static_cast<std::size_t>(np));
    for (vtkIdType i = 0; i < np; ++i) {
      for (int c = 0; c < 3; ++c) {
        a.colors[3 * static_cast<std::size_t>(i) + static_cast<std::size_t>(c)] =
            colors->GetValue(i * colors->GetNumberOfComponents() + c);
      }
    }
  }
  scan.normals = normals != nullptr;
  scan.colors = colors != nullptr;

  std::size_t ignored = 0;
  FieldList& fields = scan.fields;
  const std::vector<vtkDataArray*> pointSources =
      takeArrays(pd->GetPointData(), normals, colors, FieldAssociation::Point, fields, ignored);
  for (std::size_t k = 0; k < pointSources.size(); ++k) {
    fields[k].values.reserve(static_cast<std::size_t>(np) *
                             static_cast<std::size_t>(fields[k].components));
    for (vtkIdType i = 0; i < np; ++i) {
      appendTuple(pointSources[k], i, fields[k]);
    }
  }
  const std::size_t firstCell = fields.size();
  // Cell arrays are the faces' (one tuple a face): with no face, nothing
  // carries them (a vertex cell's value is not its point's).
  const bool faces = nPolys + nStrips > 0;
  const std::size_t cellArrays = static_cast<std::size_t>(pd->GetCellData()->GetNumberOfArrays());
  if (!faces && cellArrays > 0) {
    scan.warnings.push_back(counted(cellArrays, "cell array was", "cell arrays were") +
                            " left out: a point cloud has no faces to carry them");
  }
  const std::vector<vtkDataArray*> cellSources =
      faces
          ? takeArrays(pd->GetCellData(), nullptr, nullptr, FieldAssociation::Cell, fields, ignored)
          : std::vector<vtkDataArray*>{};
  if (ignored > 0) {
    scan.warnings.push_back(
        counted(ignored, "array that is not numeric was", "arrays that are not numeric were") +
        " left out");
  }
  // Cell data runs over verts, lines, polys, strips in that order.
  auto addCellValues = [&](vtkIdType cell) {
    for (std::size_t j = 0; j < cellSources.size(); ++j) {
      appendTuple(cellSources[j], cell, fields[firstCell + j]);
    }
  };

  std::size_t shortFaces = 0; // polygons of fewer than 3 points
  std::vector<std::uint32_t> face;
  vtkCellArray* polys = pd->GetPolys();
  vtkDataArray* off = polys->GetOffsetsArray();
  vtkDataArray* con = polys->GetConnectivityArray();
  for (vtkIdType c = 0; c < nPolys; ++c) {
    const long long begin = valueAt(off, c), end = valueAt(off, c + 1);
    face.clear();
    for (long long j = begin; j < end; ++j) {
      face.push_back(static_cast<std::uint32_t>(valueAt(con, j)));
    }
    if (face.size() >= 3) {
      a.addFace(face.data(), face.size());
      addCellValues(nVerts + nLines + c);
    } else {
      ++shortFaces;
    }
  }
  // Strips as (s0 s1 s2), (s2 s1 s3), (s2 s3 s4), ...: every triangle keeps
  // the strip's orientation; the degenerate joins are no faces.
  vtkCellArray* strips = pd->GetStrips();
  off = strips->GetOffsetsArray();
  con = strips->GetConnectivityArray();
  for (vtkIdType c = 0; c < nStrips; ++c) {
    const long long begin = valueAt(off, c), end = valueAt(off, c + 1);
    for (long long j = begin + 2; j < end; ++j) {
      const bool odd = (j - begin - 2) % 2 == 1;
      std::uint32_t tri[3] = {static_cast<std::uint32_t>(valueAt(con, odd ? j - 1 : j - 2)),
                              static_cast<std::uint32_t>(valueAt(con, odd ? j - 2 : j - 1)),
                              static_cast<std::uint32_t>(valueAt(con, j))};
      if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
        continue;
      }
      a.addFace(tri, 3);
      addCellValues(nVerts + nLines + nPolys + c);
    }
  }
  if (nLines > 0) {
    scan.warnings.push_back(vertsAndLines(0, nLines) + (nLines == 1 ? " was" : " were") +
                            " left out: quatview shows surfaces and points");
  }
  scan.vertices = static_cast<std::size_t>(np);
  scan.canonicalExtension = "ply";
  countArrayFaces(scan, shortFaces);
}

} // namespace qv
