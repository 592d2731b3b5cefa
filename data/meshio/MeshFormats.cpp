// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/MeshFormats.h"

#include "meshio/formats/MeshFormatError.h"
#include "meshio/formats/ObjParser.h"
#include "meshio/formats/OffParser.h"
#include "meshio/formats/OmParser.h"
#include "meshio/formats/PlyParser.h"
#include "meshio/formats/StlParser.h"
#include "meshio/formats/VtkParser.h"
#include "meshio/formats/VtkPieces.h"

#include <algorithm>

namespace qv {
namespace {
template <MeshFileScan (*Parse)(std::string_view)>
MeshFileScan anyExtension(std::string_view bytes, const std::string&, const std::string&) {
  return Parse(bytes);
}

MeshFileScan vtkFile(std::string_view bytes, const std::string& extension, const std::string&) {
  return parseVtk(bytes, extension);
}

MeshFileScan multiBlock(std::string_view, const std::string&, const std::string&) {
  throw MeshFormatError("is a multiblock file: each of its blocks opens as an object of its own, "
                        "not as one mesh");
}
} // namespace

const std::vector<MeshFormat>& meshFormats() {
  static const std::vector<MeshFormat> table = {
      {"obj", "Wavefront OBJ mesh", anyExtension<parseObj>, true, true, "model/obj", false, "", "",
       ""},
      {"off", "OFF polygon mesh (Geomview Object File Format)", anyExtension<parseOff>, true, false,
       "model/x-off", true, "", "", ""},
      {"ply", "PLY polygon mesh", anyExtension<parsePly>, true, true, "model/x-ply", true, "ply",
       "0", ""},
      {"stl", "STL mesh", anyExtension<parseStl>, true, true, "model/stl", false, "", "", ""},
      {"om", "OpenMesh binary mesh", anyExtension<parseOm>, true, false, "model/x-openmesh", true,
       "", "", ""},
      {"vtp", "VTK XML polygonal data", vtkFile, true, true, "application/x-vtk-polydata", true,
       "<VTKFile", "0:256", "application/xml"},
      {"vtk", "VTK legacy data", vtkFile, false, true, "application/x-vtk", true, "# vtk DataFile",
       "0", ""},
      // ParaView reads the grids as they are: their Surface representation
      // is the outer surface quatview draws, and the script's Clip of the
      // grid is solid, as quatview's section.
      {"vtu", "VTK XML unstructured grid", vtkFile, true, true,
       "application/x-vtk-unstructured-grid", true, "<VTKFile", "0:256", "application/xml"},
      // The structured kinds likewise.
      {"vti", "VTK XML image data", vtkFile, false, true, "application/x-vtk-image-data", true,
       "<VTKFile", "0:256", "application/xml"},
      {"vts", "VTK XML structured grid", vtkFile, false, true, "application/x-vtk-structured-grid",
       true, "<VTKFile", "0:256", "application/xml"},
      {"vtr", "VTK XML rectilinear grid", vtkFile, false, true,
       "application/x-vtk-rectilinear-grid", true, "<VTKFile", "0:256", "application/xml"},
      // Parallel files: the pieces are merged into one object
      // (VtkPieces.h); the hand-off gives ParaView the merged grid (.vtu),
      // whose surface has no faces between pieces.
      {"pvtu", "VTK XML parallel unstructured grid", parseVtkParallel, false, false,
       "application/x-vtk-parallel-unstructured-grid", true, "<VTKFile", "0:256",
       "application/xml"},
      {"pvtp", "VTK XML parallel polygonal data", parseVtkParallel, false, false,
       "application/x-vtk-parallel-polydata", true, "<VTKFile", "0:256", "application/xml"},
      {"pvts", "VTK XML parallel structured grid", parseVtkParallel, false, false,
       "application/x-vtk-parallel-structured-grid", true, "<VTKFile", "0:256", "application/xml"},
      {"pvti", "VTK XML parallel image data", parseVtkParallel, false, false,
       "application/x-vtk-parallel-image-data", true, "<VTKFile", "0:256", "application/xml"},
      {"pvtr", "VTK XML parallel rectilinear grid", parseVtkParallel, false, false,
       "application/x-vtk-parallel-rectilinear-grid", true, "<VTKFile", "0:256", "application/xml"},
      // Each block an object of its own, opened from its own file.
      {"vtm", "VTK XML multiblock dataset", multiBlock, false, false,
       "application/x-vtk-multiblock", true, "<VTKFile", "0:256", "application/xml"},
  };
  return table;
}

std::string formatPhrase(const std::function<bool(const MeshFormat&)>& keep) {
  std::vector<std::string> exts;
  for (const MeshFormat& f : meshFormats()) {
    if (keep(f)) {
      exts.push_back("." + std::string(f.extension));
    }
  }
  std::string s;
  for (std::size_t i = 0; i < exts.size(); ++i) {
    s += (i == 0 ? "" : (i + 1 == exts.size() ? " and " : ", ")) + exts[i];
  }
  return s;
}

bool isMultiBlockExtension(std::string_view extension) {
  return extension == "vtm";
}

MeshFileScan parseMeshBytes(const std::string& extension, std::string_view bytes,
                            const std::string& path) {
  const MeshFormat* f = findMeshFormat(extension);
  if (f == nullptr) {
    throw MeshFormatError("has no parser for format '" + extension + "'");
  }
  return f->parse(bytes, extension, path);
}

const MeshFormat* findMeshFormat(std::string_view extension) {
  const auto& t = meshFormats();
  const auto it = std::find_if(t.begin(), t.end(),
                               [&](const MeshFormat& f) { return extension == f.extension; });
  return it == t.end() ? nullptr : &*it;
}

} // namespace qv
