// SPDX-License-Identifier: BSD-3-Clause
// The first frame of a file, drawn from its flat arrays while OpenMesh's
// mesh is built behind it (scene/MeshBuild.h), is pixel for pixel the frame
// of the same file loaded the one-step way (loadMesh, Scene::add).
#include "MeshFiles.h"
#include "OffscreenView.h"
#include "SceneMeshes.h"
#include "TestShapes.h"
#include "ViewController.h"
#include "WindowPixels.h"
#include "meshio/MeshLoader.h"
#include "meshio/MeshWriter.h"
#include "scene/MeshBuild.h"

#include <vtkRenderWindow.h>

#include <gtest/gtest.h>

namespace {

constexpr int kW = 320, kH = 240;

std::vector<unsigned char> oneStepFrame(const std::string& file) {
  qv::Scene scene;
  qv::LoadedMesh m = qv::loadMesh(file);
  qvtest::addWithArrays(scene, "m", m.mesh, {}, m.colorsFromFile, file);
  qv::OffscreenView view(kW, kH);
  view.controller().syncScene(scene);
  view.render();
  return qvtest::windowPixels(view.window());
}

void expectFirstFrameIsTheOneStepFrame(const std::string& file) {
  SCOPED_TRACE(file);
  qv::Scene scene;
  const std::size_t i = qv::addDraft(scene, "m", file, qv::readMeshDraft(file));
  ASSERT_TRUE(qv::meshBuildPending(scene.at(i)));
  qv::OffscreenView view(kW, kH);
  view.controller().syncScene(scene);
  view.render();
  const std::vector<unsigned char> first = qvtest::windowPixels(view.window());
  const qv::BuildFinish f = qv::finishMeshBuild(scene, i);
  EXPECT_FALSE(f.polyDataReplaced);
  view.controller().syncScene(scene);
  view.render();
  const std::vector<unsigned char> built = qvtest::windowPixels(view.window());
  const std::vector<unsigned char> oneStep = oneStepFrame(file);
  ASSERT_EQ(first.size(), oneStep.size());
  std::size_t differ = 0;
  for (std::size_t p = 0; p < first.size(); ++p) {
    differ += first[p] != oneStep[p] ? 1 : 0;
  }
  EXPECT_EQ(differ, 0u) << "channels differ from the one-step frame";
  EXPECT_EQ(built, first) << "the frame changed when the mesh arrived";
  std::size_t lit = 0;
  for (std::size_t p = 0; p + 2 < first.size(); p += 3) {
    lit += first[p] > 120 || first[p + 1] > 120 ? 1 : 0;
  }
  EXPECT_GT(lit, 1000u) << "the frame shows little of the mesh";
}

} // namespace

TEST(FirstFrame, FromTheFilesArraysIsTheOneStepFrame) {
  qvtest::TempDir dir;
  qv::PolyMesh torus = qvtest::makeTorus(48, 24, 1.0, 0.35);
  torus.triangulate();
  qv::computeNormals(torus);
  qv::SaveOptions plain;
  plain.normals = false;
  qv::saveMesh(torus, dir.file("torus.ply"), plain);
  qv::saveMesh(torus, dir.file("torus-normals.ply"));
  qv::saveMesh(torus, dir.file("torus.stl"));
  torus.request_vertex_colors();
  for (const auto vh : torus.vertices()) {
    torus.set_color(vh, qv::PolyMesh::Color(vh.idx() % 256, 90, 200));
  }
  qv::saveMesh(torus, dir.file("torus-colours.ply"));
  for (const char* name : {"torus.ply", "torus-normals.ply", "torus.stl", "torus-colours.ply"}) {
    expectFirstFrameIsTheOneStepFrame(dir.file(name));
  }
}
