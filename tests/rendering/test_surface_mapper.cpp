// SPDX-License-Identifier: BSD-3-Clause
// The surface mapper's index-buffer cache (vtkQuatviewSurfaceMapper.h):
// another colormap, range or field is drawn without building the triangle
// indices again, and the frame is the one a fresh view draws with that
// colouring; a change of the cells still rebuilds them.
#include "OffscreenView.h"
#include "SceneMeshes.h"
#include "SceneRenderer.h"
#include "TestShapes.h"
#include "ViewController.h"
#include "WindowPixels.h"
#include "scene/Scene.h"
#include "scene/SceneColoring.h"
#include "vtkQuatviewSurfaceMapper.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>

#include <gtest/gtest.h>
#include <memory>
#include <vector>

namespace {

constexpr int kW = 320, kH = 240;

std::vector<unsigned char> grab(vtkRenderWindow* w) {
  return qvtest::windowPixels(w);
}

// A torus with two point fields ("x", "ripple") and a cell field ("band").
struct View {
  qv::Scene scene;
  std::unique_ptr<qv::OffscreenView> view = std::make_unique<qv::OffscreenView>(kW, kH);
  View() {
    qv::PolyMesh torus = qvtest::makeTorus(48, 24, 1.0, 0.35);
    qv::FieldArray x{"x", qv::FieldAssociation::Point, 1, {}};
    qv::FieldArray ripple{"ripple", qv::FieldAssociation::Point, 1, {}};
    qv::FieldArray band{"band", qv::FieldAssociation::Cell, 1, {}};
    for (const auto vh : torus.vertices()) {
      const auto& p = torus.point(vh);
      x.values.push_back(p[0]);
      ripple.values.push_back(std::cos(6.0 * p[1]));
    }
    for (const auto fh : torus.faces()) {
      band.values.push_back(static_cast<double>(fh.idx() % 7));
    }
    qvtest::addWithArrays(scene, "torus", std::move(torus), {x, ripple, band});
    view->controller().syncScene(scene);
  }
  std::vector<unsigned char> draw(const qv::Coloring& c) {
    EXPECT_EQ(qv::setColoring(scene, 0, c), "");
    view->controller().updateObject(0);
    view->render();
    return grab(view->window());
  }
  vtkQuatviewSurfaceMapper* mapper() {
    return vtkQuatviewSurfaceMapper::SafeDownCast(
        view->controller().sceneRenderer().actor(0)->GetMapper());
  }
};

qv::Coloring by(const char* array, const char* map = "viridis") {
  qv::Coloring c;
  c.array = array;
  c.colormap = map;
  return c;
}

} // namespace

TEST(SurfaceMapper, ARecolourBuildsNoIndicesAndDrawsWhatAFreshViewDraws) {
  View v;
  ASSERT_NE(v.mapper(), nullptr) << "surfaces are not drawn with vtkQuatviewSurfaceMapper";
  v.draw(by("x"));
  const int built = v.mapper()->GetIndexBufferBuilds();
  ASSERT_GE(built, 1);
  qv::Coloring ranged = by("x", "inferno");
  ranged.range = std::array<double, 2>{-0.5, 0.5};
  qv::Coloring logged = by("band", "cividis");
  logged.range = std::array<double, 2>{1.0, 6.0};
  logged.log = true;
  const std::vector<qv::Coloring> steps = {by("x", "inferno"),     ranged, by("ripple"),
                                           by("band", "coolwarm"), logged, qv::Coloring{}};
  std::vector<unsigned char> previous = grab(v.view->window());
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const std::vector<unsigned char> frame = v.draw(steps[i]);
    EXPECT_EQ(v.mapper()->GetIndexBufferBuilds(), built) << "step " << i << " rebuilt the indices";
    EXPECT_NE(frame, previous) << "step " << i << " changed nothing on screen";
    View fresh;
    EXPECT_EQ(fresh.draw(steps[i]), frame) << "step " << i << " differs from a fresh view";
    previous = frame;
  }
}

TEST(SurfaceMapper, NewCellsAreIndexedAgain) {
  View v;
  v.draw(by("x"));
  const int built = v.mapper()->GetIndexBufferBuilds();
  // Half the faces: the frame must not draw the old indices.
  vtkPolyData* pd = v.scene.at(0).polyData;
  vtkNew<vtkCellArray> half;
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  vtkIdType c = 0;
  for (pd->GetPolys()->InitTraversal(); pd->GetPolys()->GetNextCell(n, ids); ++c) {
    if (c % 2 == 0) {
      half->InsertNextCell(n, ids);
    }
  }
  pd->SetPolys(half);
  v.draw(qv::Coloring{});
  EXPECT_EQ(v.mapper()->GetIndexBufferBuilds(), built + 1);
}
