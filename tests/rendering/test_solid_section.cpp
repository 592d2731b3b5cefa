// SPDX-License-Identifier: BSD-3-Clause
// The solid section (issue 30): a volume cut by the section plane shows the
// plane's cut through its cells, coloured by the field inside, not the
// inside of an empty skin. The block is a real .vtu read by the loader; the
// field is linear, so its value anywhere on the cut is known exactly.
#include "OffscreenView.h"
#include "SceneRenderer.h"
#include "TetraBlock.h"
#include "ViewController.h"
#include "WindowPixels.h"
#include "fields/Colormap.h"
#include "math/Transforms.h"
#include "scene/MeshBuild.h"
#include "scene/Scene.h"
#include "scene/SceneColoring.h"
#include "scene/SceneLook.h"

#include <vtkCamera.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

namespace {

constexpr int kW = 320, kH = 320;

// temperature = 10 x + 3 y + 7 z over the tetrahedra of TetraBlock.h.
double temperature(const double p[3]) {
  return 10 * p[0] + 3 * p[1] + 7 * p[2];
}

std::string writeBlock() {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("quatview-solid-" + std::to_string(::getpid()) + ".vtu"))
                               .string();
  qvtest::writeTetraBlock(path, [](double x, double y, double z) {
    const double p[3] = {x, y, z};
    return temperature(p);
  });
  return path;
}

struct CutBlock {
  std::string path = writeBlock();
  qv::Scene scene;
  qv::OffscreenView view{kW, kH};
  CutBlock() {
    qv::finishMeshBuild(scene, qv::addOpened(scene, "block", path, qv::openMesh(path)));
    // Cut at mid-height, the upper half taken away (the plane keeps the
    // normal's side), looked at from above.
    qv::SectionPlane plane;
    plane.enabled = true;
    plane.origin = qv::Vec3(0, 0, 0);
    plane.normal = qv::Vec3(0, 0, -1);
    scene.setSection(plane);
    view.controller().syncScene(scene);
    vtkCamera* c = view.controller().renderer()->GetActiveCamera();
    c->SetFocalPoint(0, 0, 0);
    c->SetPosition(0, 0, 6);
    c->SetViewUp(0, 1, 0);
    c->SetViewAngle(30);
    view.controller().renderer()->ResetCameraClippingRange();
  }
  ~CutBlock() { std::filesystem::remove(path); }
  void colour(const char* array, double lo, double hi) {
    qv::Coloring c;
    c.array = array;
    c.range = std::array<double, 2>{lo, hi};
    ASSERT_EQ(qv::setColoring(scene, 0, c), "");
    view.controller().updateObject(0);
  }
  // The pixel where world point (x, y, 0) is drawn.
  std::array<double, 3> pixelAt(double x, double y) {
    view.render();
    vtkRenderer* r = view.controller().renderer();
    r->SetWorldPoint(x, y, 0, 1);
    r->WorldToDisplay();
    const double* d = r->GetDisplayPoint();
    const std::vector<unsigned char> px = qvtest::windowPixels(view.window());
    const int i = static_cast<int>(std::lround(d[0])), j = static_cast<int>(std::lround(d[1]));
    const std::size_t at = 3 * (static_cast<std::size_t>(j) * kW + static_cast<std::size_t>(i));
    return {px[at] / 255.0, px[at + 1] / 255.0, px[at + 2] / 255.0};
  }
};

void expectColour(const std::array<double, 3>& got, const qv::Rgb& want, const char* what) {
  EXPECT_NEAR(got[0], want.r, 0.05) << what;
  EXPECT_NEAR(got[1], want.g, 0.05) << what;
  EXPECT_NEAR(got[2], want.b, 0.05) << what;
}

} // namespace

TEST(SolidSection, TheCutThroughATetraBlockShowsTheFieldInside) {
  CutBlock b;
  ASSERT_NE(b.scene.at(0).volume, nullptr) << "the .vtu's tetrahedra were not kept";
  b.colour("temperature", -20, 20);
  // The cut's values are the field's at its points (linear: exact).
  vtkPolyData* cut = b.view.controller().sceneRenderer().sectionCut(0);
  ASSERT_NE(cut, nullptr);
  ASSERT_GT(cut->GetNumberOfCells(), 0);
  vtkDataArray* t = cut->GetPointData()->GetArray("temperature");
  ASSERT_NE(t, nullptr);
  for (vtkIdType i = 0; i < cut->GetNumberOfPoints(); ++i) {
    double p[3];
    cut->GetPoint(i, p);
    EXPECT_NEAR(p[2], 0.0, 1e-9) << "a cut point off the plane";
    EXPECT_NEAR(t->GetTuple1(i), temperature(p), 1e-9);
  }
  // At the middle of the cut, and half-way to its side, the colour of the
  // value there (the cut is unlit: the map's own colour).
  const qv::ColormapTable& viridis = *qv::findColormap("viridis");
  expectColour(b.pixelAt(0, 0), qv::colormapColor(viridis, (0.0 + 20) / 40), "the middle");
  expectColour(b.pixelAt(0.5, 0), qv::colormapColor(viridis, (5.0 + 20) / 40), "x = 0.5");
  expectColour(b.pixelAt(-0.4, 0.6), qv::colormapColor(viridis, (-4.0 + 1.8 + 20) / 40),
               "x = -0.4, y = 0.6");
}

TEST(SolidSection, ACellArrayColoursEachCutCellAsItsCell) {
  CutBlock b;
  b.colour("mat", 1, 2);
  const qv::ColormapTable& viridis = *qv::findColormap("viridis");
  expectColour(b.pixelAt(-0.5, 0.1), qv::colormapColor(viridis, 0.0), "material 1");
  expectColour(b.pixelAt(0.5, 0.1), qv::colormapColor(viridis, 1.0), "material 2");
}

TEST(SolidSection, WithoutAFieldOfTheGridTheCutTakesTheInsideColour) {
  CutBlock b; // not coloured: the cut is solid, in the inside colour
  const auto mid = b.pixelAt(0, 0);
  // (The skin's far inside walls have nearly that colour too: the cut is
  // asked for by itself.)
  vtkPolyData* cut = b.view.controller().sceneRenderer().sectionCut(0);
  ASSERT_NE(cut, nullptr);
  EXPECT_GT(cut->GetNumberOfCells(), 100);
  const qv::Vec3 inside = qv::kSectionInsideColor;
  // Unlit: the inside colour itself.
  EXPECT_NEAR(mid[0], inside.x, 0.06);
  EXPECT_NEAR(mid[1], inside.y, 0.06);
  EXPECT_NEAR(mid[2], inside.z, 0.06);
}

TEST(SolidSection, ACutFollowsTheObjectsMatrixAndThePlane) {
  CutBlock b;
  b.colour("temperature", -20, 20);
  // The object moved by +0.5 in x: world x = 0 is the block's x = -0.5.
  b.scene.setMatrix(b.scene.at(0).id, qv::translation(qv::Vec3(0.5, 0, 0)));
  b.view.controller().updateObject(0);
  const qv::ColormapTable& viridis = *qv::findColormap("viridis");
  expectColour(b.pixelAt(0, 0), qv::colormapColor(viridis, (-5.0 + 20) / 40), "moved");
  // The plane lowered to z = -0.5 (world): the cut's values there include 7 z.
  qv::SectionPlane plane = b.scene.section();
  plane.origin = qv::Vec3(0, 0, -0.5);
  b.scene.setSection(plane);
  b.view.controller().sceneRenderer().updateSection(b.scene);
  vtkPolyData* cut = b.view.controller().sceneRenderer().sectionCut(0);
  ASSERT_NE(cut, nullptr);
  double p[3];
  cut->GetPoint(0, p);
  EXPECT_NEAR(p[2], -0.5, 1e-9) << "the cut did not follow the plane";
}

namespace {

// The box [-1, 1]^3 as OFF, with or without its top face, opened by the
// loader and cut at z = 0 from above.
struct CutBox {
  qv::Scene scene;
  qv::OffscreenView view{kW, kH};
  explicit CutBox(bool closed) {
    const std::string path = (std::filesystem::temp_directory_path() /
                              ("quatview-box-" + std::to_string(::getpid()) + ".off"))
                                 .string();
    {
      std::ofstream off(path);
      off << "OFF\n8 " << (closed ? 6 : 5)
          << " 0\n-1 -1 -1\n1 -1 -1\n1 1 -1\n-1 1 -1\n-1 -1 1\n1 -1 1\n1 1 1\n-1 1 1\n"
             "4 0 3 2 1\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n"
          << (closed ? "4 4 5 6 7\n" : "");
    }
    qv::finishMeshBuild(scene, qv::addOpened(scene, "box", path, qv::openMesh(path)));
    std::filesystem::remove(path);
    qv::SectionPlane plane;
    plane.enabled = true;
    plane.normal = qv::Vec3(0, 0, -1);
    scene.setSection(plane);
    view.controller().syncScene(scene);
    view.render();
  }
  vtkPolyData* cut() const { return view.controller().sceneRenderer().sectionCut(0); }
};

} // namespace

TEST(SolidSection, AClosedSurfaceIsCappedWhereThePlaneCutsIt) {
  CutBox box(true);
  EXPECT_EQ(box.scene.at(0).volume, nullptr) << "an OFF file has no volume";
  vtkPolyData* cap = box.cut();
  ASSERT_NE(cap, nullptr) << "a closed mesh's cut is not capped";
  ASSERT_GT(cap->GetNumberOfPolys(), 0);
  // The filled square of the box's cross-section: area 4, on the plane.
  double area = 0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < cap->GetNumberOfCells(); ++c) {
    cap->GetCellPoints(c, ids);
    double p[3][3];
    for (int k = 0; k < 3; ++k) {
      cap->GetPoint(ids->GetId(k), p[k]);
      EXPECT_NEAR(p[k][2], 0.0, 1e-6);
    }
    area += 0.5 * std::abs((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) -
                           (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]));
  }
  EXPECT_NEAR(area, 4.0, 1e-6);
}

TEST(SolidSection, AnOpenSurfaceIsNotCapped) {
  CutBox box(false); // no top: the cut's loop closes, but the mesh is no solid
  EXPECT_EQ(box.cut(), nullptr);
}

// A big surface's cap is not made again while a drag runs: it comes back,
// made for the plane where it is, when the drag ends.
TEST(SolidSection, ABigSurfacesCapWaitsForTheEndOfADrag) {
  CutBox box(true);
  qv::SceneRenderer& r = box.view.controller().sceneRenderer();
  r.setLodThreshold(5); // the box's 12 triangles count as big here
  r.setInteracting(true);
  EXPECT_EQ(box.cut(), nullptr);
  qv::SectionPlane plane = box.scene.section();
  plane.origin = qv::Vec3(0, 0, 0.5);
  box.scene.setSection(plane);
  r.updateSection(box.scene);
  EXPECT_EQ(box.cut(), nullptr);
  r.setInteracting(false);
  ASSERT_NE(box.cut(), nullptr);
  double p[3];
  box.cut()->GetPoint(0, p);
  EXPECT_NEAR(p[2], 0.5, 1e-6) << "the cap is not where the plane ended";
  // A volume's cut follows every frame of a drag.
  CutBlock b;
  b.view.controller().sceneRenderer().setLodThreshold(5);
  b.view.controller().sceneRenderer().setInteracting(true);
  EXPECT_NE(b.view.controller().sceneRenderer().sectionCut(0), nullptr);
}
