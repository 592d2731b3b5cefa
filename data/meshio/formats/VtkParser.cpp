// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/formats/VtkParser.h"

#include "meshio/formats/TextScan.h"
#include "meshio/formats/VtkLegacyReader.h"
#include "meshio/formats/VtkMessageCapture.h"
#include "meshio/formats/VtkPrecheck.h"
#include "meshio/formats/VtkSurface.h"

#include <vtkAlgorithm.h>
#include <vtkCellTypes.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkErrorCode.h>
#include <vtkImageData.h>
#include <vtkPolyData.h>
#include <vtkRectilinearGrid.h>
#include <vtkSmartPointer.h>
#include <vtkStructuredGrid.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLRectilinearGridReader.h>
#include <vtkXMLStructuredGridReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <string>

namespace qv {
namespace {

// How many points a cell of a fixed-size type has; -1 for the variable ones
// (polygons, strips, poly-vertices, poly-lines: at least `minimum`), 0 for
// types quatview does not take apart (polyhedra, higher-order cells).
int pointsOfType(int type, int& minimum) {
  minimum = 1;
  switch (type) {
  case VTK_VERTEX:
    return 1;
  case VTK_POLY_VERTEX:
    return -1;
  case VTK_LINE:
    return 2;
  case VTK_POLY_LINE:
    minimum = 2;
    return -1;
  case VTK_TRIANGLE:
    return 3;
  case VTK_TRIANGLE_STRIP:
    minimum = 3;
    return -1;
  case VTK_POLYGON:
    minimum = 3;
    return -1;
  case VTK_POLYHEDRON: // its faces stream is checked before VTK reads it (VtkPrecheck.h)
    minimum = 4;
    return -1;
  case VTK_PIXEL:
    return 4;
  case VTK_QUAD:
    return 4;
  case VTK_TETRA:
    return 4;
  case VTK_VOXEL:
    return 8;
  case VTK_HEXAHEDRON:
    return 8;
  case VTK_WEDGE:
    return 6;
  case VTK_PYRAMID:
    return 5;
  case VTK_PENTAGONAL_PRISM:
    return 10;
  case VTK_HEXAGONAL_PRISM:
    return 12;
  case VTK_QUADRATIC_EDGE:
    return 3;
  case VTK_QUADRATIC_TRIANGLE:
    return 6;
  case VTK_QUADRATIC_QUAD:
    return 8;
  case VTK_QUADRATIC_TETRA:
    return 10;
  case VTK_QUADRATIC_HEXAHEDRON:
    return 20;
  case VTK_QUADRATIC_WEDGE:
    return 15;
  case VTK_QUADRATIC_PYRAMID:
    return 13;
  default:
    return 0;
  }
}

// An unstructured grid's cells, checked before the surface filter walks
// them: ids in range, one known type per cell, as many points as the type has.
void checkGrid(vtkUnstructuredGrid* grid) {
  const long long np = grid->GetNumberOfPoints();
  if (np == 0) {
    throw MeshFormatError("contains no points");
  }
  vtkCellArray* cells = grid->GetCells();
  const vtkIdType nc = cells ? cells->GetNumberOfCells() : 0;
  if (nc == 0) {
    throw MeshFormatError("has no cells (" +
                          counted(static_cast<std::size_t>(np), "point", "points") +
                          " and nothing joining them)");
  }
  checkCellArray(cells, np, "cells");
  vtkUnsignedCharArray* types = grid->GetCellTypesArray();
  if (types == nullptr || types->GetNumberOfTuples() != nc) {
    throw MeshFormatError("has " + std::to_string(nc) + " cells but " +
                          std::to_string(types ? types->GetNumberOfTuples() : 0) + " cell types");
  }
  for (vtkIdType c = 0; c < nc; ++c) {
    const int type = types->GetValue(c);
    int minimum = 1;
    const int expected = pointsOfType(type, minimum);
    const vtkIdType n = cells->GetCellSize(c);
    if (expected == 0) {
      throw MeshFormatError("cell " + std::to_string(c) + " has VTK cell type " +
                            std::to_string(type) + ", which quatview does not read");
    }
    if (type == VTK_POLYHEDRON && grid->GetFaces() == nullptr) {
      throw MeshFormatError("cell " + std::to_string(c) +
                            " is a polyhedron without its faces stream (quatview reads "
                            "polyhedra from .vtu files)");
    }
    if ((expected > 0 && n != expected) || (expected < 0 && n < minimum)) {
      throw MeshFormatError("cell " + std::to_string(c) + " of type " + std::to_string(type) +
                            " has " + counted(static_cast<std::size_t>(n), "point", "points"));
    }
  }
}

// Runs a reader and returns what it made; throws with its first error.
template <typename Reader> vtkSmartPointer<vtkDataObject> run(Reader* reader) {
  VtkMessageCapture messages;
  messages.watch(reader);
  reader->Update();
  if (messages.failed()) {
    throw MeshFormatError("VTK's reader refused it: " + messages.error());
  }
  if (reader->GetErrorCode() != 0) {
    throw MeshFormatError("VTK's reader could not read it (" +
                          std::string(vtkErrorCode::GetStringFromErrorCode(
                              static_cast<unsigned long>(reader->GetErrorCode()))) +
                          ")");
  }
  vtkSmartPointer<vtkDataObject> out = reader->GetOutputDataObject(0);
  if (out == nullptr) {
    throw MeshFormatError("VTK's reader made nothing of it");
  }
  return out;
}

template <typename Reader>
vtkSmartPointer<vtkDataObject> readXml(std::string_view bytes, const std::string& ext) {
  checkXmlVtkCounts(bytes);
  checkXmlVtkStructure(bytes, ext);
  auto reader = vtkSmartPointer<Reader>::New();
  reader->ReadFromInputStringOn();
  reader->SetInputString(std::string(bytes));
  return run(reader.Get());
}

// The outer surface of a grid, its point and cell data passed on (as
// ParaView's Extract Surface). VTK 9.1 leaks one byte per call here, the
// helper vtkGeometryFilter characterises the grid with (found by fuzzing;
// vtkGeometryFilter itself does the same): tests/sanitizer/lsan.supp.
vtkSmartPointer<vtkPolyData> outerSurface(vtkDataSet* grid) {
  auto filter = vtkSmartPointer<vtkDataSetSurfaceFilter>::New();
  filter->SetInputData(grid);
  VtkMessageCapture messages;
  filter->Update();
  if (messages.failed()) {
    throw MeshFormatError("VTK could not take its outer surface: " + messages.error());
  }
  return filter->GetOutput();
}

// Whether a grid has cells of three dimensions (a lattice at least two
// points deep in each direction; a tetrahedron, hexahedron, ... or
// polyhedron in an unstructured grid), which a plane cuts into faces.
bool hasVolume(vtkDataSet* data) {
  if (auto* image = vtkImageData::SafeDownCast(data)) {
    return image->GetDataDimension() == 3;
  }
  if (auto* grid = vtkStructuredGrid::SafeDownCast(data)) {
    return grid->GetDataDimension() == 3;
  }
  if (auto* rect = vtkRectilinearGrid::SafeDownCast(data)) {
    return rect->GetDataDimension() == 3;
  }
  auto* grid = vtkUnstructuredGrid::SafeDownCast(data);
  vtkUnsignedCharArray* types = grid ? grid->GetCellTypesArray() : nullptr;
  for (vtkIdType c = 0; types != nullptr && c < types->GetNumberOfTuples(); ++c) {
    switch (types->GetValue(c)) {
    case VTK_TETRA:
    case VTK_VOXEL:
    case VTK_HEXAHEDRON:
    case VTK_WEDGE:
    case VTK_PYRAMID:
    case VTK_PENTAGONAL_PRISM:
    case VTK_HEXAGONAL_PRISM:
    case VTK_QUADRATIC_TETRA:
    case VTK_QUADRATIC_HEXAHEDRON:
    case VTK_QUADRATIC_WEDGE:
    case VTK_QUADRATIC_PYRAMID:
    case VTK_POLYHEDRON:
      return true;
    default:
      break;
    }
  }
  return false;
}

// The structured kinds by the name the legacy format gives them, or nullptr.
const char* latticeName(vtkDataObject* data) {
  if (vtkImageData::SafeDownCast(data) != nullptr) {
    return "structured points";
  }
  if (vtkStructuredGrid::SafeDownCast(data) != nullptr) {
    return "structured grid";
  }
  if (vtkRectilinearGrid::SafeDownCast(data) != nullptr) {
    return "rectilinear grid";
  }
  return nullptr;
}

} // namespace

vtkSmartPointer<vtkDataObject> readVtkDataObject(std::string_view bytes, const std::string& ext,
                                                 MeshFileScan& scan) {
  vtkSmartPointer<vtkDataObject> data;
  if (ext == "vtk") {
    bool binary = false;
    data = readLegacyVtk(bytes, binary, scan.warnings);
    scan.detail = binary ? "binary legacy VTK" : "ASCII legacy VTK";
  } else if (ext == "vtp") {
    data = readXml<vtkXMLPolyDataReader>(bytes, ext);
    scan.detail = "VTK XML polydata";
  } else if (ext == "vti") {
    data = readXml<vtkXMLImageDataReader>(bytes, ext);
    scan.detail = "VTK XML image data";
  } else if (ext == "vts") {
    data = readXml<vtkXMLStructuredGridReader>(bytes, ext);
    scan.detail = "VTK XML structured grid";
  } else if (ext == "vtr") {
    data = readXml<vtkXMLRectilinearGridReader>(bytes, ext);
    scan.detail = "VTK XML rectilinear grid";
  } else {
    data = readXml<vtkXMLUnstructuredGridReader>(bytes, ext);
    scan.detail = "VTK XML unstructured grid";
  }
  if (ext == "vtk") {
    if (vtkPolyData::SafeDownCast(data) != nullptr) {
      scan.detail += " polydata";
    } else if (vtkUnstructuredGrid::SafeDownCast(data) != nullptr) {
      scan.detail += " unstructured grid";
    } else if (const char* kind = latticeName(data)) {
      scan.detail += std::string(" ") + kind;
    }
  }
  return data;
}

void checkVtkDataObject(vtkDataObject* data) {
  if (auto* polyData = vtkPolyData::SafeDownCast(data)) {
    checkPolyDataCells(polyData);
  } else if (auto* grid = vtkUnstructuredGrid::SafeDownCast(data)) {
    checkGrid(grid);
  } else if (latticeName(data) == nullptr) {
    throw MeshFormatError(std::string("holds a ") + data->GetClassName() +
                          ", not a dataset quatview reads");
  }
}

void scanVtkDataObject(vtkDataObject* data, MeshFileScan& scan) {
  checkVtkDataObject(data);
  vtkSmartPointer<vtkPolyData> surface = vtkPolyData::SafeDownCast(data);
  if (surface == nullptr && hasVolume(vtkDataSet::SafeDownCast(data))) {
    scan.volume = vtkDataSet::SafeDownCast(data);
  }
  if (surface == nullptr) {
    scan.detail += ", its outer surface";
    surface = outerSurface(vtkDataSet::SafeDownCast(data));
    checkPolyDataCells(surface);
  }
  scanPolyData(surface, scan);
}

MeshFileScan parseVtk(std::string_view bytes, const std::string& ext) {
  MeshFileScan scan;
  const vtkSmartPointer<vtkDataObject> data = readVtkDataObject(bytes, ext, scan);
  scanVtkDataObject(data, scan);
  return scan;
}

} // namespace qv
