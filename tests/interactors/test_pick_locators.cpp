// SPDX-License-Identifier: BSD-3-Clause
// Picks on big surfaces go through cell locators (interactors/PickLocators.h):
// they must hit what the cell picker's own loop over every cell hits, and a
// locator is built once for a surface: moving the object or the camera
// keeps it, a bake of its vertices makes a new one.
#include "InspectionTools.h"
#include "OffscreenView.h"
#include "PickLocators.h"
#include "SceneRenderer.h"
#include "SurfacePick.h"
#include "ViewController.h"
#include "mesh/Primitives.h"
#include "scene/GeometryEdit.h"
#include "scene/Scene.h"

#include <vtkCellPicker.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

namespace {

constexpr int kW = 320, kH = 240;
constexpr double kPixel = 0.015; // the knot (about 4.5 across) fills the view's width

struct KnotView {
  qv::Scene scene;
  qv::OffscreenView view{kW, kH};
  KnotView() {
    // 1200 x 40 x 2 = 96,000 triangles: above PickLocators::kFromCells.
    scene.add("knot", "", qv::kGeneratedFormat, qv::makeTrefoilKnot(1200, 40));
    view.controller().syncScene(scene);
    view.render();
  }
  vtkRenderer* renderer() { return view.controller().renderer(); }
};

// Along the view's middle row, the same hits with the locators as without.
void expectSameAlongTheMiddle(KnotView& v, qv::PickLocators& locators) {
  for (int x = 20; x < kW; x += 25) {
    const auto plain = qv::pickSurface(v.renderer(), x, kH / 2);
    const auto located = qv::pickSurface(v.renderer(), x, kH / 2, {}, &locators);
    ASSERT_EQ(plain.has_value(), located.has_value()) << x;
    if (plain) {
      EXPECT_NEAR(glm::length(plain->point - located->point), 0.0, kPixel / 5) << x;
    }
  }
}

TEST(PickLocators, HitsWhatThePickersOwnLoopHits) {
  KnotView v;
  qv::PickLocators locators;
  int hits = 0, same = 0;
  for (int y = 10; y < kH; y += 17) {
    for (int x = 10; x < kW; x += 13) {
      const auto plain = qv::pickSurface(v.renderer(), x, y);
      const auto located = qv::pickSurface(v.renderer(), x, y, {}, &locators);
      ASSERT_EQ(plain.has_value(), located.has_value()) << x << "," << y;
      if (!plain) {
        continue;
      }
      ++hits;
      EXPECT_EQ(plain->prop, located->prop);
      // The same point, to a fraction of a pixel: both intersect within the
      // picker's tolerance, so near an edge they may take the next face.
      EXPECT_NEAR(glm::length(plain->point - located->point), 0.0, kPixel / 5) << x << "," << y;
      same += plain->cell == located->cell ? 1 : 0;
    }
  }
  EXPECT_GT(hits, 40) << "the knot should fill much of the view";
  EXPECT_GE(same, hits * 9 / 10) << "the same face for most pixels";
  EXPECT_EQ(locators.builds(), 1);
}

TEST(PickLocators, MovingKeepsTheLocatorABakeRebuildsIt) {
  KnotView v;
  qv::ViewController& c = v.view.controller();
  const qv::ObjectId id = v.scene.at(0).id;
  qv::PickLocators locators;
  locators.prepare(vtkSmartPointer<vtkCellPicker>::New(), v.renderer());
  EXPECT_EQ(locators.builds(), 1);
  // The object moves (its actor's matrix): the data's locator stays right.
  v.scene.setMatrix(id, glm::translate(qv::Mat4(1.0), qv::Vec3(0.3, 0.0, 0.0)));
  c.updateObject(0);
  v.view.render();
  expectSameAlongTheMiddle(v, locators);
  EXPECT_EQ(locators.builds(), 1) << "a move rebuilt the locator";
  // A bake changes the vertices: a new locator, hitting the new surface.
  qv::bakeGeometry(v.scene, 0, glm::scale(qv::Mat4(1.0), qv::Vec3(1.5, 1.0, 1.0)));
  c.updateObject(0);
  v.view.render();
  expectSameAlongTheMiddle(v, locators);
  EXPECT_EQ(locators.builds(), 2);
}

// The frame last drawn, read back without drawing another.
std::vector<unsigned char> lastFrame(vtkRenderWindow* w) {
  vtkNew<vtkWindowToImageFilter> f;
  f->SetInput(w);
  f->SetInputBufferTypeToRGB();
  f->ReadFrontBufferOff();
  f->ShouldRerenderOff();
  f->Update();
  auto* a = vtkUnsignedCharArray::SafeDownCast(f->GetOutput()->GetPointData()->GetScalars());
  return std::vector<unsigned char>(a->GetPointer(0), a->GetPointer(0) + a->GetNumberOfValues());
}

TEST(PickLocators, TheProbesLabelMovesOverTheKeptPictureOfTheScene) {
  // While the probe is on, a hover puts back the scene's last picture and
  // draws the label over it (no frame of the mesh): the window must show
  // exactly what a full frame with the label there shows, and no label
  // left behind where the cursor was.
  KnotView v;
  qv::InspectionTools& tools = v.view.controller().inspection();
  const std::vector<unsigned char> bare = lastFrame(v.view.window());
  tools.setProbe(true);
  tools.hover(kW / 2 - 60, kH / 2);
  tools.hover(kW / 2 + 30, kH / 2 + 20);
  ASSERT_TRUE(tools.probeLabel()->GetVisibility()) << "the cursor is over the knot";
  const std::vector<unsigned char> kept = lastFrame(v.view.window());
  // The pick leaves the scene's renderer as it was: were it marked
  // modified, every hover would draw the whole mesh again.
  const vtkMTimeType before = v.renderer()->GetMTime();
  tools.hover(kW / 2 + 30, kH / 2 + 20);
  EXPECT_EQ(v.renderer()->GetMTime(), before);
  v.renderer()->Modified(); // no backing store: every prop drawn again
  v.view.render();
  const std::vector<unsigned char> full = lastFrame(v.view.window());
  EXPECT_EQ(kept, full);
  EXPECT_NE(kept, bare) << "the label is drawn";
  tools.setProbe(false);
  v.view.render();
  EXPECT_EQ(lastFrame(v.view.window()), bare) << "the probe off leaves the scene";
}

} // namespace
