// SPDX-License-Identifier: BSD-3-Clause
// The solid section in the window, driven by real X input (xdotool; issue
// 30): a tetrahedral block coloured by its temperature, c over the view cuts
// it and the cut is solid (the field inside, not an empty skin), p picks the
// plane and a drag turns it, the cut following. Screenshots under
// build/tests/journey/solid-*.png.
#include "BatchHarness.h"
#include "JourneyUtil.h"
#include "ObjectMode.h"
#include "SceneRenderer.h"
#include "TetraBlock.h"
#include "ViewController.h"

#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <QUndoStack>

using namespace qvtest;

TEST(WindowJourney, ASolidSectionOfAVolumeFollowsThePlaneTurnedByTheMouse) {
  REQUIRE_XDOTOOL();
  TempDir dir;
  const std::string block = dir.file("block.vtu");
  writeTetraBlock(block, [](double x, double, double z) { return 10 * x + 5 * z; });
  TestWindow w(1100, 800);
  ASSERT_TRUE(w.window.openFilesNow({QString::fromStdString(block)}).isEmpty());
  ASSERT_TRUE(w.document.ensureAllMeshes());
  qv::Coloring c;
  c.array = "temperature";
  c.scalarBar = true;
  ASSERT_TRUE(w.document.setColoring(0, c).isEmpty());
  ASSERT_TRUE(XDo::focus(&w.window));
  qv::RenderView* view = w.window.activeView();
  QWidget* vtk = view->vtkWidget();
  const QPoint centre = vtk->rect().center();
  qv::SceneRenderer& renderer = view->controller().sceneRenderer();
  EXPECT_EQ(renderer.sectionCut(0), nullptr) << "a cut before the plane is on";
  shot(w.window, "solid-0-block");

  // c: the plane through the centre facing the camera; the block is cut solid.
  ASSERT_TRUE(XDo::moveTo(vtk, centre));
  ASSERT_TRUE(XDo::key(QStringLiteral("c")));
  ASSERT_TRUE(waitFor([&] { return w.document.scene().section().enabled; }, 3000));
  ASSERT_TRUE(waitFor([&] { return renderer.sectionCut(0) != nullptr; }, 3000));
  vtkPolyData* cut = renderer.sectionCut(0);
  ASSERT_GT(cut->GetNumberOfCells(), 100) << "the cut through the tetrahedra is empty";
  ASSERT_NE(cut->GetPointData()->GetArray("temperature"), nullptr);
  double first[3];
  cut->GetPoint(0, first);
  shot(w.window, "solid-1-cut");

  // p over the outline picks the plane; a drag turns it and the cut follows.
  ASSERT_TRUE(XDo::key(QStringLiteral("p")));
  ASSERT_TRUE(
      waitFor([&] { return view->controller().objectMode().sectionPlaneSelected(); }, 3000));
  const qv::Vec3 n0 = w.document.scene().section().normal;
  const int steps = w.document.undoStack()->count();
  ASSERT_TRUE(XDo::drag(vtk, centre, centre + QPoint(0, 140)));
  ASSERT_TRUE(waitFor([&] { return w.document.undoStack()->count() == steps + 1; }, 3000));
  const qv::Vec3 n1 = w.document.scene().section().normal;
  EXPECT_GT(glm::length(n1 - n0), 0.1) << "the drag did not turn the plane";
  ASSERT_TRUE(waitFor([&] { return renderer.sectionCut(0) != nullptr; }, 3000));
  cut = renderer.sectionCut(0);
  ASSERT_GT(cut->GetNumberOfCells(), 100);
  // Every point of the new cut lies on the turned plane (in the block's
  // coordinates, which here are the world's).
  const qv::SectionPlane& plane = w.document.scene().section();
  for (vtkIdType i = 0; i < cut->GetNumberOfPoints(); i += 7) {
    double p[3];
    cut->GetPoint(i, p);
    EXPECT_NEAR(glm::dot(plane.normal, qv::Vec3(p[0], p[1], p[2]) - plane.origin), 0.0, 1e-6);
  }
  ASSERT_TRUE(XDo::key(QStringLiteral("p"))); // released
  shot(w.window, "solid-2-turned");
}
