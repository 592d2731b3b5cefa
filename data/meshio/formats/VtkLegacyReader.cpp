// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/formats/VtkLegacyReader.h"

#include "meshio/formats/MeshFormatError.h"
#include "meshio/formats/TextScan.h"
#include "meshio/formats/VtkLegacyCursor.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRectilinearGrid.h>
#include <vtkStructuredGrid.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

namespace qv {
namespace {

using namespace vtklegacy;

// A count or offset that must be a whole number in [0, limit).
vtkIdType cellIndex(double v, long long limit, const std::string& what) {
  if (!(v >= 0.0) || v >= static_cast<double>(limit) || v != std::floor(v)) {
    throw MeshFormatError("legacy VTK " + what + " has an invalid count or offset " +
                          std::to_string(v));
  }
  return static_cast<vtkIdType>(v);
}

// A point id as read; anything that is no whole number in range becomes -1,
// which checkCellArray reports ("refers to point -1").
vtkIdType pointId(double v) {
  const bool whole = v >= 0.0 && v < 9.0e15 && v == std::floor(v);
  return whole ? static_cast<vtkIdType>(v) : -1;
}

// METADATA (component names, information keys): text lines up to an empty one.
void skipMetadata(VtkLegacyCursor& c) {
  c.line(); // the rest of the METADATA line
  while (!c.atEnd() && !c.line().empty()) {
  }
}

// The integer type of an OFFSETS or CONNECTIVITY section (any width).
std::string integerType(VtkLegacyCursor& c, const std::string& what) {
  const std::string type = VtkLegacyCursor::known(c.token(), what);
  if (!isIntegerType(type)) {
    throw MeshFormatError("legacy VTK " + what + " has data type " + qv::quoted(type) +
                          ": offsets and point ids are integers");
  }
  return type;
}

// A cell section: "n size" then the cells as "k i1 .. ik" (before 5.0), or
// "OFFSETS type" + n values and "CONNECTIVITY type" + size values (5.0 on,
// where n counts offsets). Point ids are checked later against the points.
vtkSmartPointer<vtkCellArray> readCells(VtkLegacyCursor& c, const std::string& what) {
  const long long n = c.count(what), size = c.count(what);
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  std::vector<double> v;
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  if (upper(c.peek()) == "OFFSETS") {
    c.token();
    c.values(integerType(c, what + " OFFSETS"), n, what + " OFFSETS", v);
    offsets->SetNumberOfValues(static_cast<vtkIdType>(n));
    for (long long i = 0; i < n; ++i) {
      offsets->SetValue(static_cast<vtkIdType>(i),
                        cellIndex(v[static_cast<std::size_t>(i)], size + 1, what + " OFFSETS"));
    }
    if (upper(c.token()) != "CONNECTIVITY") {
      throw MeshFormatError("legacy VTK " + what + ": CONNECTIVITY must follow OFFSETS");
    }
    c.values(integerType(c, what + " CONNECTIVITY"), size, what + " CONNECTIVITY", v);
    connectivity->SetNumberOfValues(static_cast<vtkIdType>(size));
    for (long long i = 0; i < size; ++i) {
      connectivity->SetValue(static_cast<vtkIdType>(i), pointId(v[static_cast<std::size_t>(i)]));
    }
    if (n == 0) {
      offsets->InsertNextValue(0);
    }
  } else {
    c.values("int", size, what, v);
    offsets->InsertNextValue(0);
    std::size_t at = 0;
    for (long long k = 0; k < n; ++k) {
      if (at >= v.size()) {
        throw MeshFormatError("legacy VTK " + what + " lists fewer than its " + std::to_string(n) +
                              " cells");
      }
      const double size = v[at++];
      const vtkIdType m = cellIndex(size, static_cast<long long>(v.size() - at) + 1, what);
      for (vtkIdType j = 0; j < m; ++j) {
        connectivity->InsertNextValue(pointId(v[at++]));
      }
      offsets->InsertNextValue(connectivity->GetNumberOfValues());
    }
  }
  // Offsets must start at 0 and run forward to the end (checkCellArray checks
  // the ids against the points).
  if (offsets->GetNumberOfValues() == 0 || offsets->GetValue(0) != 0) {
    throw MeshFormatError("legacy VTK " + what + " offsets do not start at 0");
  }
  for (vtkIdType i = 1; i < offsets->GetNumberOfValues(); ++i) {
    if (offsets->GetValue(i) < offsets->GetValue(i - 1)) {
      throw MeshFormatError("legacy VTK " + what + " offsets run backwards at cell " +
                            std::to_string(i - 1));
    }
  }
  if (offsets->GetValue(offsets->GetNumberOfValues() - 1) != connectivity->GetNumberOfValues()) {
    throw MeshFormatError("legacy VTK " + what + " offsets do not end at its " +
                          std::to_string(connectivity->GetNumberOfValues()) + " point ids");
  }
  cells->SetData(offsets, connectivity);
  return cells;
}

vtkSmartPointer<vtkDoubleArray> makeArray(const std::string& name, int components,
                                          const std::vector<double>& values) {
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name.c_str());
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(
      static_cast<vtkIdType>(values.size() / static_cast<std::size_t>(components)));
  std::copy(values.begin(), values.end(), a->GetPointer(0));
  return a;
}

// Steps over an array quatview does not take (a type it does not read, a
// shape it does not draw), with a warning that names it and why, as
// ParaView drops such an array and keeps the rest. False when the rest of
// the file cannot be found (a binary array of a type whose size is unknown).
bool skipArray(VtkLegacyCursor& c, const std::string& label, const std::string& why,
               std::string_view typeName, long long count, std::vector<std::string>& warnings) {
  const std::string type = VtkLegacyCursor::canonical(typeName);
  if (!c.skipValues(count, type.empty() ? 0 : typeSize(type), label)) {
    warnings.push_back(label + " is not read (" + why +
                       "), nor is anything after it: its binary size is unknown");
    return false;
  }
  warnings.push_back(label + " is not read (" + why + "); the rest of the file is");
  return true;
}

// Why an array's type is not read, or "" when it is.
std::string unreadType(std::string_view typeName) {
  if (!VtkLegacyCursor::canonical(typeName).empty()) {
    return "";
  }
  return "its data type " + qv::quoted(lower(typeName)) + " is not one quatview reads";
}

// comps x tuples values, refused when the product could overflow.
long long valueCount(long long comps, long long tuples, const std::string& what) {
  if (comps > 0 && tuples > std::numeric_limits<long long>::max() / comps) {
    throw MeshFormatError("legacy VTK " + what + " is too large");
  }
  return comps * tuples;
}

// POINT_DATA n or CELL_DATA n: attributes until the next section. False
// when an array that cannot be stepped over ends the reading.
bool readAttributes(VtkLegacyCursor& c, vtkDataSetAttributes* data, long long n,
                    const std::string& where, bool binary, std::vector<std::string>& warnings) {
  std::vector<double> v;
  while (!c.atEnd()) {
    const std::string key = upper(c.peek());
    if (key == "POINT_DATA" || key == "CELL_DATA") {
      return true;
    }
    c.token();
    if (key == "METADATA") {
      skipMetadata(c);
      continue;
    }
    const std::string what = where + " " + key;
    if (key == "SCALARS") {
      const std::string name(c.token());
      const std::string type(c.token());
      long long comps = 1;
      if (std::isdigit(static_cast<unsigned char>(c.peek().empty() ? 'x' : c.peek()[0]))) {
        comps = c.count(what);
      }
      if (upper(c.peek()) == "LOOKUP_TABLE") {
        c.token();
        c.token(); // the table's name; the values follow
      }
      const std::string label = "legacy VTK " + what + " " + qv::quoted(name);
      std::string why = unreadType(type);
      if (why.empty() && (comps < 1 || comps > 16)) {
        why = std::to_string(comps) + " components (1 to 16 are read)";
      }
      if (!why.empty()) {
        if (!skipArray(c, label, why, type, valueCount(comps, n, what), warnings)) {
          return false;
        }
        continue;
      }
      c.values(type, n * comps, what + " " + qv::quoted(name), v);
      data->AddArray(makeArray(name, static_cast<int>(comps), v));
    } else if (key == "COLOR_SCALARS") {
      const std::string name(c.token());
      const long long comps = c.count(what);
      if (comps < 1 || comps > 4) {
        throw MeshFormatError("legacy VTK " + what + " has " + std::to_string(comps) +
                              " components (1 to 4 are read)");
      }
      c.values(binary ? "unsigned_char" : "float", n * comps, what, v);
      auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
      colors->SetName(name.c_str());
      colors->SetNumberOfComponents(static_cast<int>(comps));
      colors->SetNumberOfTuples(static_cast<vtkIdType>(n));
      for (std::size_t i = 0; i < v.size(); ++i) {
        const double x = binary ? v[i] : v[i] * 255.0;
        colors->SetValue(static_cast<vtkIdType>(i),
                         static_cast<unsigned char>(x >= 0 ? (x <= 255 ? x + 0.5 : 255) : 0));
      }
      data->SetScalars(colors);
    } else if (key == "LOOKUP_TABLE") {
      c.token();
      const long long size = c.count(what);
      c.values(binary ? "unsigned_char" : "float", size * 4, what, v); // not kept
    } else if (key == "VECTORS" || key == "NORMALS" || key == "TENSORS" || key == "TENSORS6" ||
               key == "GLOBAL_IDS" || key == "PEDIGREE_IDS" || key == "TEXTURE_COORDINATES") {
      const std::string name(c.token());
      long long comps = key == "TENSORS"                                 ? 9
                        : key == "TENSORS6"                              ? 6
                        : (key == "GLOBAL_IDS" || key == "PEDIGREE_IDS") ? 1
                                                                         : 3;
      if (key == "TEXTURE_COORDINATES") {
        comps = c.count(what);
      }
      const std::string type(c.token());
      const std::string label = "legacy VTK " + what + " " + qv::quoted(name);
      std::string why = unreadType(type);
      if (why.empty() && (comps < 1 || comps > 3) && key == "TEXTURE_COORDINATES") {
        why = "dimension " + std::to_string(comps) + " (1 to 3 are read)";
      }
      if (!why.empty()) {
        if (!skipArray(c, label, why, type, valueCount(comps, n, what), warnings)) {
          return false;
        }
        continue;
      }
      c.values(type, n * comps, what + " " + qv::quoted(name), v);
      auto a = makeArray(name, static_cast<int>(comps), v);
      data->AddArray(a);
      if (key == "NORMALS") {
        data->SetNormals(a);
      }
    } else if (key == "FIELD") {
      c.token(); // the field's name
      const long long arrays = c.count(what);
      for (long long k = 0; k < arrays; ++k) {
        const std::string name(c.token());
        if (upper(name) == "NULL_ARRAY") {
          continue;
        }
        const long long comps = c.count(what + " " + qv::quoted(name));
        const long long tuples = c.count(what + " " + qv::quoted(name));
        const std::string type(c.token());
        const std::string label = "legacy VTK " + what + " array " + qv::quoted(name);
        std::string why = unreadType(type);
        if (why.empty() && (comps < 1 || comps > 1024 || tuples != n)) {
          why = std::to_string(tuples) + " tuples of " + std::to_string(comps) + " for " +
                std::to_string(n) + (where == "POINT_DATA" ? " points" : " cells");
        }
        if (!why.empty()) {
          if (!skipArray(c, label, why, type, valueCount(comps, tuples, what), warnings)) {
            return false;
          }
          continue;
        }
        c.values(type, tuples * comps, what + " " + qv::quoted(name), v);
        data->AddArray(makeArray(name, static_cast<int>(comps), v));
      }
    } else {
      throw MeshFormatError("legacy VTK " + where + " has an unknown section " + qv::quoted(key));
    }
  }
  return true;
}

// A number of a header line (SPACING, ORIGIN): text in ASCII and binary files.
double number(VtkLegacyCursor& c, const std::string& what) {
  const std::string_view t = c.token();
  double x = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), x);
  if (r.ec != std::errc() || r.ptr != t.data() + t.size() || !std::isfinite(x)) {
    throw MeshFormatError("legacy VTK " + what + " has an invalid number " + qv::quoted(t));
  }
  return x;
}

// The DIMENSIONS of a structured dataset, held to what the file can back:
// its arrays are checked against the file's bytes as they are read, and a
// grid without any (whose outer surface VTK would still make) may not
// outgrow 16 faces per byte (DIMENSIONS 100000 100000 100000 in a header
// alone is refused, not allocated).
struct StructuredShape {
  int dims[3] = {0, 0, 0};
  long long points = 0, cells = 0;
  bool known = false, backed = false;

  void read(VtkLegacyCursor& c) {
    for (int& d : dims) {
      // Not bounded by the bytes as a count is: a dimension needs no data
      // of its own (the arrays and the surface are bounded below).
      const std::string_view t = c.token();
      long long n = 0;
      if (!parseInteger(t, n) || n < 1 || n > std::numeric_limits<int>::max()) {
        throw MeshFormatError("legacy VTK DIMENSIONS has an invalid size " + qv::quoted(t));
      }
      d = static_cast<int>(n);
    }
    const double p = static_cast<double>(dims[0]) * dims[1] * dims[2];
    if (p > 9.0e15) {
      throw MeshFormatError("legacy VTK DIMENSIONS " + shapeText() + " is too large");
    }
    points = static_cast<long long>(p);
    cells = 1;
    for (int d : dims) {
      cells *= std::max(d - 1, 1);
    }
    known = true;
  }
  std::string shapeText() const {
    return std::to_string(dims[0]) + " " + std::to_string(dims[1]) + " " + std::to_string(dims[2]);
  }
  void finish(const std::string& type, std::size_t bytes, bool hasPoints, bool hasCoordinates) {
    if (!known) {
      throw MeshFormatError("legacy VTK " + type + " has no DIMENSIONS");
    }
    if (type == "STRUCTURED_GRID" && !hasPoints) {
      throw MeshFormatError("legacy VTK STRUCTURED_GRID has no POINTS");
    }
    if (!hasCoordinates) {
      throw MeshFormatError("legacy VTK RECTILINEAR_GRID lacks X_, Y_ or Z_COORDINATES");
    }
    const double faces =
        2.0 * (static_cast<double>(dims[0]) * dims[1] + static_cast<double>(dims[1]) * dims[2] +
               static_cast<double>(dims[0]) * dims[2]);
    const double room = 16.0 * (static_cast<double>(bytes) + 4096.0);
    // A structured grid's points are in the file; an image's and a
    // rectilinear grid's are implied by a few numbers.
    if (!backed && type != "STRUCTURED_GRID" && faces > room) {
      throw MeshFormatError("legacy VTK " + type + " of DIMENSIONS " + shapeText() +
                            " holds no data, and its outer surface alone would be " +
                            std::to_string(static_cast<long long>(faces)) +
                            " faces, more than its " + std::to_string(bytes) +
                            " bytes can stand for");
    }
  }
};

} // namespace

vtkSmartPointer<vtkDataSet> readLegacyVtk(std::string_view bytes, bool& binary,
                                          std::vector<std::string>& warnings) {
  VtkLegacyCursor c(bytes);
  if (c.line().substr(0, 22) != "# vtk DataFile Version") {
    throw MeshFormatError("is not a legacy VTK file: it does not start with "
                          "'# vtk DataFile Version'");
  }
  c.line(); // the title
  std::string mode = upper(c.line());
  while (!mode.empty() && isSpace(mode.back())) {
    mode.pop_back();
  }
  if (mode != "ASCII" && mode != "BINARY") {
    throw MeshFormatError("legacy VTK: the third line must be ASCII or BINARY, not " +
                          qv::quoted(mode));
  }
  binary = mode == "BINARY";
  c.setBinary(binary); // values may be binary from here on; keywords stay text
  if (upper(c.token()) != "DATASET") {
    throw MeshFormatError("legacy VTK: the fourth line must be DATASET <type>");
  }
  const std::string type = upper(c.token());
  vtkSmartPointer<vtkDataSet> out;
  vtkSmartPointer<vtkPolyData> poly;
  vtkSmartPointer<vtkUnstructuredGrid> grid;
  vtkSmartPointer<vtkImageData> image;
  vtkSmartPointer<vtkStructuredGrid> structured;
  vtkSmartPointer<vtkRectilinearGrid> rectilinear;
  if (type == "POLYDATA") {
    out = poly = vtkSmartPointer<vtkPolyData>::New();
  } else if (type == "UNSTRUCTURED_GRID") {
    out = grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  } else if (type == "STRUCTURED_POINTS") {
    out = image = vtkSmartPointer<vtkImageData>::New();
  } else if (type == "STRUCTURED_GRID") {
    out = structured = vtkSmartPointer<vtkStructuredGrid>::New();
  } else if (type == "RECTILINEAR_GRID") {
    out = rectilinear = vtkSmartPointer<vtkRectilinearGrid>::New();
  } else {
    throw MeshFormatError("legacy VTK dataset " + qv::quoted(type) +
                          ": quatview reads POLYDATA, UNSTRUCTURED_GRID, STRUCTURED_POINTS, "
                          "STRUCTURED_GRID and RECTILINEAR_GRID");
  }
  const bool lattice = image || structured || rectilinear;
  StructuredShape shape;
  std::vector<double> v;
  vtkSmartPointer<vtkCellArray> cells;
  bool stopped = false; // an array whose end cannot be found ended the reading
  while (!c.atEnd()) {
    const std::string key = upper(c.token());
    if (lattice && key == "DIMENSIONS") {
      shape.read(c);
      if (image) {
        image->SetDimensions(shape.dims);
      } else if (structured) {
        structured->SetDimensions(shape.dims);
      } else {
        rectilinear->SetDimensions(shape.dims);
      }
    } else if (image && (key == "SPACING" || key == "ASPECT_RATIO" || key == "ORIGIN")) {
      double x[3];
      for (double& xi : x) {
        xi = number(c, key);
      }
      key == "ORIGIN" ? image->SetOrigin(x) : image->SetSpacing(x);
    } else if (rectilinear &&
               (key == "X_COORDINATES" || key == "Y_COORDINATES" || key == "Z_COORDINATES")) {
      const int axis = key[0] - 'X';
      const long long n = c.count(key);
      if (!shape.known || n != shape.dims[axis]) {
        throw MeshFormatError("legacy VTK " + key + " lists " + std::to_string(n) +
                              " values for a dimension of " +
                              std::to_string(shape.known ? shape.dims[axis] : 0));
      }
      c.values(std::string(c.token()), n, key, v);
      auto coords = vtkSmartPointer<vtkDoubleArray>::New();
      coords->SetNumberOfValues(static_cast<vtkIdType>(n));
      std::copy(v.begin(), v.end(), coords->GetPointer(0));
      axis == 0   ? rectilinear->SetXCoordinates(coords)
      : axis == 1 ? rectilinear->SetYCoordinates(coords)
                  : rectilinear->SetZCoordinates(coords);
    } else if (key == "POINTS") {
      const long long n = c.count(key);
      const std::string t(c.token());
      c.values(t, 3 * n, "POINTS", v);
      auto points = vtkSmartPointer<vtkPoints>::New();
      points->SetDataTypeToDouble();
      points->SetNumberOfPoints(static_cast<vtkIdType>(n));
      for (long long i = 0; i < n; ++i) {
        points->SetPoint(static_cast<vtkIdType>(i), &v[3 * static_cast<std::size_t>(i)]);
      }
      if (poly) {
        poly->SetPoints(points);
      } else if (grid) {
        grid->SetPoints(points);
      } else if (structured && shape.known && n == shape.points) {
        structured->SetPoints(points);
      } else {
        throw MeshFormatError("legacy VTK " + type + " POINTS lists " + std::to_string(n) +
                              " points for DIMENSIONS of " + std::to_string(shape.points));
      }
    } else if (poly && (key == "VERTICES" || key == "LINES" || key == "POLYGONS" ||
                        key == "TRIANGLE_STRIPS")) {
      cells = readCells(c, key);
      if (key == "VERTICES") {
        poly->SetVerts(cells);
      } else if (key == "LINES") {
        poly->SetLines(cells);
      } else if (key == "POLYGONS") {
        poly->SetPolys(cells);
      } else {
        poly->SetStrips(cells);
      }
    } else if (grid && key == "CELLS") {
      cells = readCells(c, key);
    } else if (grid && key == "CELL_TYPES") {
      const long long n = c.count(key);
      c.values("int", n, key, v);
      if (!cells || cells->GetNumberOfCells() != n) {
        throw MeshFormatError("legacy VTK CELL_TYPES lists " + std::to_string(n) + " types for " +
                              std::to_string(cells ? cells->GetNumberOfCells() : 0) + " cells");
      }
      auto types = vtkSmartPointer<vtkUnsignedCharArray>::New();
      types->SetNumberOfValues(static_cast<vtkIdType>(n));
      for (long long i = 0; i < n; ++i) {
        const double t = v[static_cast<std::size_t>(i)];
        if (t == VTK_POLYHEDRON) { // its faces come in a layout of their own
          throw MeshFormatError("legacy VTK CELL_TYPES: cell " + std::to_string(i) +
                                " is a polyhedron (42), which quatview reads from .vtu files");
        }
        types->SetValue(static_cast<vtkIdType>(i),
                        static_cast<unsigned char>(t >= 0 && t <= 255 ? t : 0));
      }
      grid->SetCells(types, cells);
    } else if (key == "POINT_DATA" || key == "CELL_DATA") {
      const long long n = c.count(key);
      if (lattice && n != (key == "POINT_DATA" ? shape.points : shape.cells)) {
        throw MeshFormatError("legacy VTK " + type + " " + key + " " + std::to_string(n) +
                              " does not match its DIMENSIONS (" + std::to_string(shape.points) +
                              " points, " + std::to_string(shape.cells) + " cells)");
      }
      shape.backed = shape.backed || lattice;
      if (!readAttributes(c,
                          key == "POINT_DATA"
                              ? static_cast<vtkDataSetAttributes*>(out->GetPointData())
                              : out->GetCellData(),
                          n, key, binary, warnings)) {
        break; // the geometry and the arrays before are kept
      }
    } else if (key == "FIELD") {
      // Field data of the dataset itself (times, cycles): read to be skipped.
      c.token();
      const long long arrays = c.count(key);
      for (long long k = 0; k < arrays; ++k) {
        const std::string name(c.token());
        if (upper(name) == "NULL_ARRAY") {
          continue;
        }
        const long long comps = c.count(key), tuples = c.count(key);
        const std::string t(c.token());
        const std::string label = "legacy VTK FIELD array " + qv::quoted(name);
        const std::string type = VtkLegacyCursor::canonical(t);
        if (!c.skipValues(valueCount(comps, tuples, label), type.empty() ? 0 : typeSize(type),
                          label)) {
          warnings.push_back(label + " has the data type " + std::string(t) +
                             ", whose binary size is unknown: nothing after it is read");
          stopped = true; // the checks below still run
          break;
        }
      }
      if (stopped) {
        break;
      }
    } else if (key == "METADATA") {
      skipMetadata(c);
    } else {
      throw MeshFormatError("legacy VTK " + type + " has an unknown section " + qv::quoted(key));
    }
  }
  if (grid && grid->GetNumberOfCells() == 0 && cells && cells->GetNumberOfCells() > 0) {
    throw MeshFormatError("legacy VTK CELLS without CELL_TYPES");
  }
  if (lattice) {
    shape.finish(type, bytes.size(), structured != nullptr && structured->GetPoints() != nullptr,
                 rectilinear == nullptr ||
                     (rectilinear->GetXCoordinates() && rectilinear->GetYCoordinates() &&
                      rectilinear->GetZCoordinates()));
  }
  return out;
}

} // namespace qv
