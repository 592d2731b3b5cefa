// SPDX-License-Identifier: BSD-3-Clause
// Hostile parallel (.pvtu, .pvts) and multiblock (.vtm) files: they name
// other files, so their cases are about those names (missing, outside the
// folder, devices, repeated, of another kind) as well as their own XML.
#include "HostileCases.h"
#include "meshio/MeshLoadError.h"
#include "meshio/MeshLoader.h"
#include "scene/FileObjects.h"

namespace qvtest {
namespace {

const std::string kXml = "<?xml version=\"1.0\"?>\n";

// An ASCII .vtu of one tetrahedron; `last` is its fourth point index.
std::string tetraVtu(int last = 3) {
  return kXml +
         "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\"><UnstructuredGrid>"
         "<Piece NumberOfPoints=\"4\" NumberOfCells=\"1\"><Points><DataArray type=\"Float32\" "
         "NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0 0 0 1</DataArray></Points>"
         "<Cells><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2 " +
         std::to_string(last) +
         "</DataArray><DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">4</DataArray>"
         "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">10</DataArray></Cells>"
         "</Piece></UnstructuredGrid></VTKFile>\n";
}

std::string triangleVtp() {
  return kXml + "<VTKFile type=\"PolyData\" version=\"0.1\"><PolyData><Piece NumberOfPoints=\"3\" "
                "NumberOfPolys=\"1\"><Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" "
                "format=\"ascii\">0 0 0 1 0 0 0 1 0</DataArray></Points><Polys><DataArray "
                "type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2</DataArray><DataArray "
                "type=\"Int32\" Name=\"offsets\" format=\"ascii\">3</DataArray></Polys></Piece>"
                "</PolyData></VTKFile>\n";
}

std::string pvtu(const std::string& pieces, const std::string& type = "PUnstructuredGrid") {
  return kXml + "<VTKFile type=\"" + type + "\" version=\"0.1\"><" + type +
         " GhostLevel=\"0\"><PPoints><PDataArray type=\"Float32\" NumberOfComponents=\"3\"/>"
         "</PPoints>" +
         pieces + "</" + type + "></VTKFile>\n";
}

std::string piece(const std::string& source) {
  return "<Piece Source=\"" + source + "\"/>";
}

std::string vtm(const std::string& blocks) {
  return kXml + "<VTKFile type=\"vtkMultiBlockDataSet\" version=\"1.0\"><vtkMultiBlockDataSet>" +
         blocks + "</vtkMultiBlockDataSet></VTKFile>\n";
}

std::string dataSet(const std::string& name, const std::string& file) {
  return "<DataSet index=\"0\" name=\"" + name + "\" file=\"" + file + "\"/>";
}

std::string repeated(const std::string& s, int n) {
  std::string out;
  out.reserve(s.size() * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    out += s;
  }
  return out;
}

HostileCase with(HostileCase c, std::vector<CompanionFile> companions) {
  c.companions = std::move(companions);
  return c;
}

} // namespace

std::vector<HostileCase> collectionCases() {
  const auto tetra = CompanionFile{"tetra_0.vtu", tetraVtu(), ""};
  return {
      {"pvtu-missing-piece.pvtu", "parallel grid naming a piece file that is not there",
       pvtu(piece("gone_0.vtu")), "piece 0 names 'gone_0.vtu', which does not exist"},
      with({"pvtu-second-piece-missing.pvtu", "parallel grid, its second piece is not there",
            pvtu(piece("tetra_0.vtu") + piece("tetra_1.vtu")),
            "piece 1 names 'tetra_1.vtu', which does not exist"},
           {tetra}),
      {"pvtu-piece-outside.pvtu", "parallel grid naming ../outside.vtu",
       pvtu(piece("../outside.vtu")), "which is outside its folder"},
      {"pvtu-piece-absolute.pvtu", "parallel grid naming /etc/passwd", pvtu(piece("/etc/passwd")),
       "names '/etc/passwd', which is outside its folder"},
      with({"pvtu-piece-device.pvtu", "parallel grid whose piece is a link to /dev/zero",
            pvtu(piece("zero.vtu")), "names 'zero.vtu', which is a device"},
           {{"zero.vtu", "", "/dev/zero"}}),
      with({"pvtu-piece-folder.pvtu", "parallel grid whose piece is a folder",
            pvtu(piece("here.vtu")), "names 'here.vtu', which is a folder"},
           {{"here.vtu", "", "."}}),
      with({"pvtu-piece-twice.pvtu", "parallel grid naming one piece twice",
            pvtu(piece("tetra_0.vtu") + piece("./tetra_0.vtu")), "is named twice"},
           {tetra}),
      with({"pvtu-piece-of-another-kind.pvtu", "parallel grid whose piece is polydata",
            pvtu(piece("triangle.vtp")),
            "piece 0 ('triangle.vtp'): VTK XML structure: the root must be <VTKFile "
            "type=\"UnstructuredGrid\">"},
           {{"triangle.vtp", triangleVtp(), ""}}),
      with({"pvtu-piece-index-equal-to-count.pvtu",
            "parallel grid whose piece's tetrahedron refers to point 4 of 4",
            pvtu(piece("bad_0.vtu")),
            "piece 0 ('bad_0.vtu'): one of its cells refers to point 4 but there are 4 points"},
           {{"bad_0.vtu", tetraVtu(4), ""}}),
      {"pvtu-no-pieces.pvtu", "parallel grid naming no piece", pvtu(""),
       "<PUnstructuredGrid> holds no <Piece>"},
      {"pvtu-piece-without-source.pvtu", "parallel grid with a Piece naming no file",
       pvtu("<Piece/>"), "Piece 0 names no Source file"},
      with({"pvtu-10001-pieces.pvtu", "parallel grid naming 10,001 pieces",
            pvtu(repeated(piece("tetra_0.vtu"), 10001)), "more than 10000 pieces"},
           {tetra}),
      {"pvtu-wrong-root.pvtu", "a .pvtu whose root says PPolyData",
       pvtu(piece("a.vtp"), "PPolyData"),
       "the root must be <VTKFile type=\"PUnstructuredGrid\"> in a .pvtu file"},
      {"pvtu-deep-nesting.pvtu", "parallel grid of 100,000 nested elements",
       "<VTKFile type=\"PUnstructuredGrid\">" + repeated("<a>", 100000) + repeated("</a>", 100000) +
           "</VTKFile>\n",
       "its elements nest more than 256 deep"},
      with({"pvts-piece-is-a-grid.pvts", "parallel structured grid whose piece is a .vtu",
            pvtu(piece("tetra_0.vtu"), "PStructuredGrid"),
            "the root must be <VTKFile type=\"StructuredGrid\"> in a .vts file"},
           {tetra}),
      {"vtm-missing-block.vtm", "multiblock naming a block file that is not there",
       vtm(dataSet("wall", "case/wall.vtp")),
       "block 'wall' names 'case/wall.vtp', which does not exist"},
      {"vtm-block-outside.vtm", "multiblock naming ../../x.vtp",
       vtm("<Block name=\"fluid\">" + dataSet("inlet", "../../x.vtp") + "</Block>"),
       "block 'fluid/inlet' names '../../x.vtp', which is outside its folder"},
      with({"vtm-block-device.vtm", "multiblock whose block is a link to /dev/null",
            vtm(dataSet("null", "null.vtp")), "block 'null' names 'null.vtp', which is a device"},
           {{"null.vtp", "", "/dev/null"}}),
      with({"vtm-nested-vtm.vtm", "multiblock whose block is another .vtm",
            vtm(dataSet("inner", "inner.vtm")), "names another multiblock file"},
           {{"inner.vtm", vtm(dataSet("a", "a.vtp")), ""}}),
      {"vtm-only-empty-blocks.vtm", "multiblock whose blocks name no file",
       vtm("<Block name=\"a\"><DataSet index=\"0\" name=\"empty\"/></Block>"),
       "its blocks name no dataset file"},
      {"vtm-wrong-root.vtm", "a .vtm whose root says UnstructuredGrid",
       kXml + "<VTKFile type=\"UnstructuredGrid\"><vtkMultiBlockDataSet/></VTKFile>\n",
       "the root must be <VTKFile type=\"vtkMultiBlockDataSet\">"},
      {"vtm-10001-blocks.vtm", "multiblock naming 10,001 datasets",
       vtm(repeated(dataSet("b", "b.vtp"), 10001)), "more than 10000 datasets"},
      {"vtm-deep-blocks.vtm", "multiblock of 300 nested blocks",
       vtm(repeated("<Block>", 300) + repeated("</Block>", 300)),
       "its elements nest more than 256 deep"},
  };
}

void openAsTheAppDoes(const std::string& path) {
  for (const qv::MeshEntry& object : qv::objectsInFile(path)) {
    qv::loadMesh(object.path);
  }
}

} // namespace qvtest
