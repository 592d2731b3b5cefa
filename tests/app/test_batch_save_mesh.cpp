// SPDX-License-Identifier: BSD-3-Clause
// --save-mesh (issue 29): batch writes the meshes as they are at the end,
// moved by their matrices, with every array and the computed field they are
// coloured by (.vtp), one file per mesh into a folder, and says what another
// format could not keep.
#include "BatchHarness.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkHexahedron.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <glm/glm.hpp>

#include <fstream>
#include <gtest/gtest.h>
#include <iterator>

using namespace qvtest;

namespace {

// A 2 x 1 x 1 box as OFF: faces of area 1 and 2.
const char* kBox = "OFF\n8 6 0\n0 0 0\n2 0 0\n2 1 0\n0 1 0\n0 0 1\n2 0 1\n2 1 1\n0 1 1\n"
                   "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";

nlohmann::json info(const std::string& path) {
  const RunResult r = runQuatview({"--info", path});
  EXPECT_EQ(r.exitCode, 0) << r.out;
  return nlohmann::json::parse(r.out.substr(0, r.out.rfind(']') + 1))[0];
}

const nlohmann::json* arrayNamed(const nlohmann::json& i, const std::string& name) {
  for (const auto& a : i["arrays"]) {
    if (a["name"] == name) {
      return &a;
    }
  }
  return nullptr;
}

} // namespace

TEST(BatchSaveMesh, TheColouringsComputedFieldIsSavedWithTheMesh) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  writeText(dir.file("box.off"), kBox);
  const RunResult r = runQuatview(
      {"--batch", dir.file("box.off"), "--color-by", "area", "--save-mesh", dir.file("out.vtp")});
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const nlohmann::json saved = info(dir.file("out.vtp"));
  EXPECT_EQ(saved["faces"], 6);
  const nlohmann::json* area = arrayNamed(saved, "area");
  ASSERT_NE(area, nullptr) << saved.dump();
  EXPECT_EQ((*area)["association"], "cell");
  EXPECT_EQ((*area)["range"][0], 1.0);
  EXPECT_EQ((*area)["range"][1], 2.0);
  // PLY keeps it as a face property, which reads back as a cell array.
  const RunResult ply = runQuatview(
      {"--batch", dir.file("box.off"), "--color-by", "area", "--save-mesh", dir.file("out.ply")});
  ASSERT_EQ(ply.exitCode, 0) << ply.out;
  EXPECT_EQ(ply.out.find("keeps"), std::string::npos) << ply.out;
  const nlohmann::json plyInfo = info(dir.file("out.ply"));
  EXPECT_EQ(plyInfo["faces"], 6);
  ASSERT_NE(arrayNamed(plyInfo, "area"), nullptr) << plyInfo.dump();
  EXPECT_EQ((*arrayNamed(plyInfo, "area"))["association"], "cell");
  EXPECT_EQ((*arrayNamed(plyInfo, "area"))["range"], (*area)["range"]);
  // A format without arrays keeps the geometry and says so.
  const RunResult obj = runQuatview(
      {"--batch", dir.file("box.off"), "--color-by", "area", "--save-mesh", dir.file("out.obj")});
  ASSERT_EQ(obj.exitCode, 0) << obj.out;
  EXPECT_NE(obj.out.find("out.obj keeps the geometry only, not its arrays (area): .vtp and .vtu "
                         "keep them"),
            std::string::npos)
      << obj.out;
  EXPECT_EQ(info(dir.file("out.obj"))["faces"], 6);
}

// The round trip: a computed curvature saved as a PLY property
// reads back as a point array with the same range (to the stored precision).
TEST(BatchSaveMesh, ACurvatureSavedToPlyReadsBackAsAPointArray) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  writeText(dir.file("box.off"), kBox);
  const RunResult r = runQuatview({"--batch", dir.file("box.off"), "--color-by", "mean-curvature",
                                   "--save-mesh", dir.file("curved.ply")});
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const RunResult computed =
      runQuatview({"--info", dir.file("box.off"), "--color-by", "mean-curvature"});
  const nlohmann::json expected =
      nlohmann::json::parse(computed.out.substr(0, computed.out.rfind(']') + 1))[0];
  const nlohmann::json saved = info(dir.file("curved.ply"));
  const nlohmann::json *a = arrayNamed(expected, "mean-curvature"),
                       *b = arrayNamed(saved, "mean-curvature");
  ASSERT_NE(a, nullptr) << expected.dump();
  ASSERT_NE(b, nullptr) << saved.dump();
  EXPECT_EQ((*b)["association"], "point");
  EXPECT_EQ((*a)["range"], (*b)["range"]);
}

// p over the box, a drag, p again: the saved vertices are the moved ones.
TEST(BatchSaveMesh, AnObjectMovedInTheViewIsSavedWhereItIsDrawn) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  writeText(dir.file("box.off"), kBox);
  EventLogBuilder log;
  log.key('p', 400, 300).drag("Left", 400, 300, 470, 340, 6).key('p', 400, 300);
  const std::string logPath = dir.file("move.log");
  writeText(logPath, log.text());
  const RunResult r =
      runQuatview({"--batch", "--size", "800x600", dir.file("box.off"), "--play-events", logPath,
                   "--dump-state", dir.file("s.json"), "--save-mesh", dir.file("moved.vtp")});
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const nlohmann::json state = readJson(dir.file("s.json"));
  const nlohmann::json& m = state["objects"][0]["matrix"];
  glm::dmat4 x(1.0);
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 4; ++col) {
      x[col][row] = m[row * 4 + col].get<double>(); // the dump is row-major
    }
  }
  ASSERT_NE(x, glm::dmat4(1.0)) << "the drag did not move the box";
  glm::dvec3 lo(1e300), hi(-1e300);
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 p = glm::dvec3(x * glm::dvec4(c & 1 ? 2 : 0, c & 2 ? 1 : 0, c & 4 ? 1 : 0, 1));
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const nlohmann::json b = info(dir.file("moved.vtp"))["bounds"];
  for (int a = 0; a < 3; ++a) { // .vtp stores float points
    EXPECT_NEAR(b[2 * a].get<double>(), lo[a], 1e-6);
    EXPECT_NEAR(b[2 * a + 1].get<double>(), hi[a], 1e-6);
  }
}

TEST(BatchSaveMesh, SeveralMeshesGoToAFolderOneFileEach) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  writeText(dir.file("a.off"), kBox);
  writeText(dir.file("b.off"), kBox);
  const RunResult r = runQuatview(
      {"--batch", dir.file("a.off"), dir.file("b.off"), "--save-mesh", dir.file("out") + "/"});
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_EQ(info(dir.file("out/a.vtp"))["faces"], 6);
  EXPECT_EQ(info(dir.file("out/b.vtp"))["faces"], 6);
  // Names that make the same file name still get a file each.
  writeText(dir.file("a b.off"), kBox);
  writeText(dir.file("a_b.off"), kBox);
  const RunResult same = runQuatview(
      {"--batch", dir.file("a b.off"), dir.file("a_b.off"), "--save-mesh", dir.file("same") + "/"});
  ASSERT_EQ(same.exitCode, 0) << same.out;
  EXPECT_EQ(info(dir.file("same/a_b.vtp"))["faces"], 6);
  EXPECT_EQ(info(dir.file("same/a_b-2.vtp"))["faces"], 6);
  const RunResult one = runQuatview(
      {"--batch", dir.file("a.off"), dir.file("b.off"), "--save-mesh", dir.file("one.vtp")});
  EXPECT_EQ(one.exitCode, 1);
  EXPECT_NE(one.out.find("names one file for 2 meshes: give a folder (DIR/)"), std::string::npos)
      << one.out;
  const RunResult window = runQuatview({dir.file("a.off"), "--save-mesh", dir.file("w.vtp")});
  EXPECT_EQ(window.exitCode, 2);
  EXPECT_NE(window.out.find("--save-mesh work with --batch"), std::string::npos) << window.out;
}

// A .vtu with point and cell arrays saved as .vtp reads back with the same
// arrays and ranges (--info of both).
TEST(BatchSaveMesh, AGridSavedAsVtpKeepsItsArrays) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> pts;
  for (int i = 0; i < 12; ++i) {
    pts->InsertNextPoint(i / 4, (i / 2) % 2, i % 2);
  }
  grid->SetPoints(pts);
  for (int h = 0; h < 2; ++h) {
    const vtkIdType b = 4 * h;
    const vtkIdType ids[8] = {b, b + 4, b + 6, b + 2, b + 1, b + 5, b + 7, b + 3};
    grid->InsertNextCell(VTK_HEXAHEDRON, 8, ids);
  }
  vtkNew<vtkDoubleArray> t;
  t->SetName("temperature");
  for (int i = 0; i < 12; ++i) {
    t->InsertNextValue(10.0 * i - 3.25);
  }
  grid->GetPointData()->AddArray(t);
  vtkNew<vtkDoubleArray> mat;
  mat->SetName("mat");
  mat->InsertNextValue(1);
  mat->InsertNextValue(7);
  grid->GetCellData()->AddArray(mat);
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetInputData(grid);
  writer->SetFileName(dir.file("grid.vtu").c_str());
  ASSERT_EQ(writer->Write(), 1);
  const nlohmann::json before = info(dir.file("grid.vtu"));
  for (const char* target : {"saved.vtp", "saved.vtu", "saved.ply"}) {
    SCOPED_TRACE(target);
    const RunResult r =
        runQuatview({"--batch", dir.file("grid.vtu"), "--save-mesh", dir.file(target)});
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_EQ(r.out.find("keeps"), std::string::npos) << r.out;
    const nlohmann::json after = info(dir.file(target));
    EXPECT_EQ(after["faces"], before["faces"]);
    EXPECT_EQ(after["area"], before["area"]);
    for (const char* name : {"temperature", "mat"}) {
      const nlohmann::json *a = arrayNamed(before, name), *b = arrayNamed(after, name);
      ASSERT_NE(a, nullptr) << name;
      ASSERT_NE(b, nullptr) << name;
      EXPECT_EQ((*a)["association"], (*b)["association"]) << name;
      EXPECT_EQ((*a)["range"], (*b)["range"]) << name;
    }
  }
  // A .vtu written by quatview is zlib-compressed, as ParaView writes them.
  std::ifstream vtu(dir.file("saved.vtu"));
  const std::string head((std::istreambuf_iterator<char>(vtu)), std::istreambuf_iterator<char>());
  EXPECT_NE(head.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
  EXPECT_NE(head.find("type=\"UnstructuredGrid\""), std::string::npos);
}

// A vector array has no PLY property: the .ply says so, .vtp keeps it.
TEST(BatchSaveMesh, APlySaysWhichVectorArraysItCannotKeep) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  writeText(dir.file("tri.vtk"), "# vtk DataFile Version 3.0\nv\nASCII\nDATASET POLYDATA\n"
                                 "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2\n"
                                 "POINT_DATA 3\nVECTORS flow float\n1 0 0 0 1 0 0 0 1\n"
                                 "SCALARS p float 1\nLOOKUP_TABLE default\n1 2 3\n");
  const RunResult r =
      runQuatview({"--batch", dir.file("tri.vtk"), "--save-mesh", dir.file("tri.ply")});
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("tri.ply keeps the scalar arrays only, not (flow): .vtp and .vtu keep them"),
            std::string::npos)
      << r.out;
  const nlohmann::json saved = info(dir.file("tri.ply"));
  EXPECT_NE(arrayNamed(saved, "p"), nullptr) << saved.dump();
  EXPECT_EQ(arrayNamed(saved, "flow"), nullptr);
}

// A screenshot of the file as it opens builds no halfedge mesh, unless the
// run also saves the mesh: then it is built behind the frame and saved.
TEST(BatchSaveMesh, AScreenshotAndASaveTogetherBuildTheMesh) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  // Triangles, so the file is drawn from its arrays before its build.
  writeText(dir.file("tris.off"), "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 3 2\n");
  const RunResult r = runQuatview({"--batch", dir.file("tris.off"), "--screenshot",
                                   dir.file("shot.png"), "--save-mesh", dir.file("out.ply")});
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_TRUE(std::ifstream(dir.file("shot.png")).good());
  EXPECT_EQ(info(dir.file("out.ply"))["faces"], 2);
}
