// SPDX-License-Identifier: BSD-3-Clause
// Hostile parallel (.pvtu, .pvts) and multiblock (.vtm) files: they name
// other files, so their cases are about those names (missing, outside the
// folder, devices, repeated, of another kind) as well as their own XML.
#include "HostileCases.h"
#include "meshio/MeshLoadError.h"
#include "meshio/MeshLoader.h"
#include "scene/FileObjects.h"
#include "scene/SessionScene.h"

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

std::string pvd(const std::string& dataSets, const std::string& type = "Collection") {
  return kXml + "<VTKFile type=\"" + type + "\" version=\"0.1\"><Collection>" + dataSets +
         "</Collection></VTKFile>\n";
}

std::string step(const std::string& time, const std::string& file) {
  return "<DataSet timestep=\"" + time + "\" part=\"0\" file=\"" + file + "\"/>";
}

std::string fileSeries(const std::string& files, const std::string& version = "1.0") {
  return "{\"file-series-version\": \"" + version + "\", \"files\": [" + files + "]}\n";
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
      // Time series (issue 31): a step missing or broken is one step's
      // problem (the others load: tests/series); these leave nothing to show.
      {"pvd-every-step-missing.pvd", "time series whose step files are all missing",
       pvd(step("0", "gone_0.vtp") + step("1", "gone_1.vtp")),
       "no step of the series can be loaded (names 'gone_0.vtp', which does not exist)"},
      with({"pvd-step-outside.pvd", "time series whose one step is ../../x.vtp",
            pvd(step("0", "../../x.vtp")), "names '../../x.vtp', which is outside its folder"},
           {}),
      with({"pvd-step-broken.pvd", "time series whose one step is not a mesh",
            pvd(step("0", "bad.vtp")), "no step of the series can be loaded"},
           {{"bad.vtp", kXml + "<VTKFile type=\"PolyData\"><PolyData></VTKFile>", ""}}),
      with({"pvd-step-is-a-pvd.pvd", "time series whose step is another .pvd",
            pvd(step("0", "inner.pvd")), "no step of the series can be loaded"},
           {{"inner.pvd", pvd(step("0", "a.vtp")), ""}}),
      {"pvd-timestep-not-a-number.pvd", "time series with timestep=\"soon\"",
       pvd(step("soon", "a.vtp")), "has timestep 'soon', which is not a finite number"},
      {"pvd-timestep-nan.pvd", "time series with timestep=\"nan\"", pvd(step("nan", "a.vtp")),
       "which is not a finite number"},
      {"pvd-no-datasets.pvd", "time series listing no dataset", pvd(""),
       "its <Collection> names no dataset file"},
      {"pvd-wrong-root.pvd", "a .pvd whose root says PolyData", pvd(step("0", "a.vtp"), "PolyData"),
       "the root must be <VTKFile type=\"Collection\"> in a .pvd file"},
      {"pvd-10001-steps.pvd", "time series naming 10,001 steps",
       pvd(repeated(step("0", "a.vtp"), 10001)), "more than 10000 datasets"},
      {"pvd-deep-nesting.pvd", "time series of 300 nested elements",
       pvd(repeated("<a>", 300) + repeated("</a>", 300)), "its elements nest more than 256 deep"},
      {"series-not-json.vtp.series", "file-series listing that is not JSON", "{\"files\": [",
       "is not JSON"},
      {"series-version-2.vtp.series", "file-series listing of version 2.0", fileSeries("", "2.0"),
       "has no \"file-series-version\": \"1.0\""},
      {"series-time-string.vtp.series", "file-series step whose time is a string",
       fileSeries("{\"name\": \"a.vtp\", \"time\": \"0\"}"), "has no finite \"time\" number"},
      {"series-no-name.vtp.series", "file-series step without a name", fileSeries("{\"time\": 0}"),
       "file 1 of \"files\" has no \"name\" string"},
      {"series-every-step-missing.vtp.series", "file-series listing of missing files",
       fileSeries("{\"name\": \"gone.vtp\", \"time\": 0}"), "no step of the series can be loaded"},
      {"series-10001-files.vtp.series", "file-series listing of 10,001 files",
       fileSeries(repeated("{\"name\": \"a.vtp\", \"time\": 0},", 10000) +
                  "{\"name\": \"a.vtp\", \"time\": 0}"),
       "lists more than 10000 files"},
  };
}

void openAsTheAppDoes(const std::string& path) {
  for (const qv::MeshEntry& object : qv::objectsInFile(path)) {
    qv::openSessionMesh(object); // a mesh, or a series' first step that loads
  }
}

} // namespace qvtest
