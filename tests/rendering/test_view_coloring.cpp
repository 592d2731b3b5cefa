// SPDX-License-Identifier: BSD-3-Clause
// Each view colours its own copy of an object's surface (rendering/ObjectView.h,
// issue 28): the scene's polydata never takes a colouring's values, views and
// exports of one scene do not share them, and a view that goes away (an
// export's offscreen view) leaves the others coloured as they were.
#include "OffscreenView.h"
#include "SceneMeshes.h"
#include "SceneRenderer.h"
#include "SurfaceColoring.h"
#include "TestShapes.h"
#include "ViewController.h"
#include "WindowPixels.h"
#include "math/Transforms.h"
#include "scene/GeometryEdit.h"
#include "scene/Scene.h"
#include "scene/SceneColoring.h"

#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cmath>
#include <gtest/gtest.h>
#include <memory>

namespace {

constexpr int kW = 240, kH = 180;

vtkDataArray* colouring(vtkPolyData* p) {
  return p->GetPointData()->GetArray(qv::SurfaceColoring::kArrayName);
}

// A torus coloured by a file's point array (which a bake keeps, unlike a
// computed field made again).
struct ColouredScene {
  qv::Scene scene;
  ColouredScene() {
    qv::PolyMesh torus = qvtest::makeTorus(48, 24, 1.0, 0.35);
    torus.request_vertex_normals();
    torus.request_face_normals();
    torus.update_normals();
    qv::FieldArray ripple{"ripple", qv::FieldAssociation::Point, 1, {}};
    for (const auto vh : torus.vertices()) {
      ripple.values.push_back(std::cos(6.0 * torus.point(vh)[1]));
    }
    qvtest::addWithArrays(scene, "torus", std::move(torus), {ripple});
    qv::Coloring c;
    c.array = "ripple";
    EXPECT_EQ(qv::setColoring(scene, 0, c), "");
  }
};

} // namespace

TEST(ViewColoring, ViewsColourTheirOwnCopyAndLeaveTheSceneAndEachOtherAlone) {
  ColouredScene s;
  qv::OffscreenView a(kW, kH);
  a.controller().syncScene(s.scene);
  const std::vector<unsigned char> coloured = qvtest::windowPixels(a.window());
  vtkPolyData* scenePoly = s.scene.at(0).polyData;
  vtkPolyData* mine = a.controller().sceneRenderer().surface(0);
  ASSERT_NE(mine, scenePoly);
  EXPECT_EQ(mine->GetPoints(), scenePoly->GetPoints()) << "the geometry is shared, not copied";
  EXPECT_EQ(mine->GetPolys(), scenePoly->GetPolys());
  ASSERT_NE(colouring(mine), nullptr);
  EXPECT_EQ(colouring(scenePoly), nullptr) << "a view wrote into the scene's data";
  {
    // An export's view of the same scene, with a colouring of its own.
    qv::OffscreenView b(kW, kH);
    b.controller().syncScene(s.scene);
    vtkPolyData* theirs = b.controller().sceneRenderer().surface(0);
    ASSERT_NE(colouring(theirs), nullptr);
    EXPECT_NE(colouring(theirs), colouring(mine));
    b.render();
  } // it goes, as an export's view does when the export ends
  ASSERT_NE(colouring(mine), nullptr) << "the other view's end took this view's colours";
  a.render();
  EXPECT_EQ(qvtest::windowPixels(a.window()), coloured) << "the view lost its colouring";
}

TEST(ViewColoring, AfterABakeTheViewColoursTheNewSurface) {
  ColouredScene s;
  qv::OffscreenView a(kW, kH);
  a.controller().syncScene(s.scene);
  const std::vector<unsigned char> before = qvtest::windowPixels(a.window());
  // A stretch along x: the same faces, points moved, normals replaced.
  qv::bakeGeometry(s.scene, 0, qv::scaling(qv::Vec3(1.6, 1.0, 1.0)));
  a.controller().updateObject(0);
  vtkPolyData* mine = a.controller().sceneRenderer().surface(0);
  ASSERT_NE(colouring(mine), nullptr) << "the copy taken again lost the colouring";
  EXPECT_EQ(mine->GetPointData()->GetNormals(),
            s.scene.at(0).polyData->GetPointData()->GetNormals())
      << "the view draws the old normals";
  EXPECT_EQ(colouring(s.scene.at(0).polyData), nullptr);
  a.render();
  EXPECT_NE(qvtest::windowPixels(a.window()), before) << "the stretch is not drawn";
}
