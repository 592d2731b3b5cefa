// SPDX-License-Identifier: BSD-3-Clause
// Multiblock and parallel files in the window (issue 29): a .vtm opens as one
// object per dataset in the Scene dock, named by its block path, as one undo
// step, from the command line's path (openFilesNow) and File > Open's
// (openFiles, on the loader thread); a .pvtu opens as one object.
#include "BatchHarness.h"
#include "GuiTestUtil.h"
#include "SceneDock.h"

#include <QListWidget>
#include <QSignalSpy>
#include <QUndoStack>

#include <filesystem>

using namespace qvtest;

namespace {

std::string triangleVtp(double z) {
  return "<VTKFile type=\"PolyData\"><PolyData><Piece NumberOfPoints=\"3\" NumberOfPolys=\"1\">"
         "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">0 0 " +
         std::to_string(z) + " 1 0 " + std::to_string(z) + " 0 1 " + std::to_string(z) +
         "</DataArray></Points><Polys><DataArray type=\"Int32\" Name=\"connectivity\" "
         "format=\"ascii\">0 1 2</DataArray><DataArray type=\"Int32\" Name=\"offsets\" "
         "format=\"ascii\">3</DataArray></Polys></Piece></PolyData></VTKFile>\n";
}

// case.vtm: fluid/{inlet, outlet} and wall, in a folder of their own.
std::string writeCase(const TempDir& dir) {
  std::filesystem::create_directories(dir.path() / "case");
  writeText(dir.file("case/inlet.vtp"), triangleVtp(0));
  writeText(dir.file("case/outlet.vtp"), triangleVtp(1));
  writeText(dir.file("case/wall.vtp"), triangleVtp(2));
  const std::string path = dir.file("case.vtm");
  writeText(path, "<VTKFile type=\"vtkMultiBlockDataSet\" version=\"1.0\"><vtkMultiBlockDataSet>"
                  "<Block index=\"0\" name=\"fluid\">"
                  "<DataSet index=\"0\" name=\"inlet\" file=\"case/inlet.vtp\"/>"
                  "<DataSet index=\"1\" name=\"outlet\" file=\"case/outlet.vtp\"/></Block>"
                  "<DataSet index=\"1\" name=\"wall\" file=\"case/wall.vtp\"/>"
                  "</vtkMultiBlockDataSet></VTKFile>\n");
  return path;
}

std::vector<std::string> names(const qv::Scene& scene) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < scene.size(); ++i) {
    out.push_back(scene.at(i).name);
  }
  return out;
}

const std::vector<std::string> kBlocks = {"case/fluid/inlet", "case/fluid/outlet", "case/wall"};

} // namespace

TEST(OpenCollections, AMultiBlockFileIsOneObjectPerBlockInTheSceneDock) {
  TempDir dir;
  const std::string vtm = writeCase(dir);
  TestWindow w;
  EXPECT_TRUE(w.window.openFilesNow({QString::fromStdString(vtm)}).isEmpty());
  EXPECT_EQ(names(w.document.scene()), kBlocks);
  QListWidget* list = w.window.sceneDock()->list();
  std::vector<std::string> rows;
  for (int i = 0; i < list->count(); ++i) {
    rows.push_back(list->item(i)->text().toStdString());
  }
  for (const std::string& n : kBlocks) {
    EXPECT_NE(std::find_if(rows.begin(), rows.end(),
                           [&](const std::string& r) { return r.find(n) != std::string::npos; }),
              rows.end())
        << n << " is not a row of the Scene dock";
  }
  EXPECT_EQ(w.document.scene().at(2).file, dir.file("case/wall.vtp"));
  // One step opened them all; one undo takes them all away.
  EXPECT_EQ(w.document.undoStack()->undoText().toStdString(), "Open 3 Meshes");
  w.document.undoStack()->undo();
  EXPECT_EQ(w.document.scene().size(), 0u);
  w.document.undoStack()->redo();
  EXPECT_EQ(names(w.document.scene()), kBlocks);
}

TEST(OpenCollections, FileOpenLoadsTheBlocksOnTheLoaderThread) {
  TempDir dir;
  const std::string vtm = writeCase(dir);
  std::filesystem::remove(dir.file("case/outlet.vtp"));
  writeText(dir.file("case/outlet.vtp"), "<VTKFile type=\"PolyData\"/>\n");
  TestWindow w;
  QSignalSpy finished(&w.window, &qv::MainWindow::loadFinished);
  QString message;
  closeNextDialog(&message);
  w.window.openFiles({QString::fromStdString(vtm)});
  ASSERT_TRUE(waitFor([&] { return finished.count() > 0; }));
  // The block that cannot be read is named; the others are open.
  EXPECT_TRUE(message.startsWith(QString::fromStdString(dir.file("case/outlet.vtp") + ": ")))
      << message.toStdString();
  EXPECT_EQ(names(w.document.scene()), (std::vector<std::string>{"case/fluid/inlet", "case/wall"}));
}

TEST(OpenCollections, AParallelFileIsOneObject) {
  TempDir dir;
  writeText(dir.file("part_0.vtp"), triangleVtp(0));
  writeText(dir.file("part_1.vtp"), triangleVtp(1));
  const std::string pvtp = dir.file("parts.pvtp");
  writeText(pvtp, "<VTKFile type=\"PPolyData\"><PPolyData><PPoints><PDataArray type=\"Float32\" "
                  "NumberOfComponents=\"3\"/></PPoints><Piece Source=\"part_0.vtp\"/>"
                  "<Piece Source=\"part_1.vtp\"/></PPolyData></VTKFile>\n");
  TestWindow w;
  EXPECT_TRUE(w.window.openFilesNow({QString::fromStdString(pvtp)}).isEmpty());
  ASSERT_EQ(names(w.document.scene()), std::vector<std::string>{"parts"});
  ASSERT_TRUE(w.document.ensureAllMeshes());
  EXPECT_EQ(w.document.scene().at(0).mesh->n_faces(), 2u);
}
