// SPDX-License-Identifier: BSD-3-Clause
// Undo of Apply Shear/Scale (issue 27, through the scene API of issue 28):
// the undo gives back exactly the state before (picture, dump, vertices,
// matrices, colourings) and redo the state after.
#include "BatchHarness.h"
#include "GuiTestUtil.h"
#include "JourneyUtil.h"
#include "RenderView.h"
#include "SceneDock.h"
#include "SceneRenderer.h"
#include "TestShapes.h"
#include "TransformDock.h"
#include "ViewController.h"
#include "batch/StateDump.h"
#include "meshio/MeshWriter.h"
#include "scene/SceneColoring.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <QDoubleSpinBox>
#include <QPushButton>
#include <QUndoStack>

using namespace qvtest;

namespace {

// What must come back exactly after an undo: the drawn picture, the state a
// --dump-state would write, the object's vertices as drawn and its matrices.
struct Snapshot {
  QImage picture;
  std::string dump;
  std::vector<float> drawnPoints;
  qv::Mat4 matrix{1.0}, preview{1.0}, baked{1.0};
};

Snapshot snapshotOf(TestWindow& w, std::size_t index) {
  Snapshot s;
  qv::RenderView* view = w.window.activeView();
  view->render();
  s.picture = view->vtkWidget()->grabFramebuffer().convertToFormat(QImage::Format_RGB888);
  s.dump = qv::stateDumpJson(view->controller().snapshot(), w.document.scene());
  const qv::SceneObject& o = w.document.scene().at(index);
  vtkPoints* p = o.polyData->GetPoints();
  for (vtkIdType i = 0; i < p->GetNumberOfPoints(); ++i) {
    double x[3];
    p->GetPoint(i, x);
    s.drawnPoints.insert(s.drawnPoints.end(), {float(x[0]), float(x[1]), float(x[2])});
  }
  s.matrix = o.matrix;
  s.preview = o.preview;
  s.baked = o.baked;
  return s;
}

void expectSame(const Snapshot& a, const Snapshot& b, const char* when) {
  EXPECT_EQ(a.dump, b.dump) << when;
  EXPECT_EQ(a.drawnPoints, b.drawnPoints) << when << ": the drawn vertices differ";
  EXPECT_EQ(a.matrix, b.matrix) << when;
  EXPECT_EQ(a.preview, b.preview) << when << ": a preview matrix is left on the object";
  EXPECT_EQ(a.baked, b.baked) << when;
  EXPECT_EQ(a.picture.size(), b.picture.size());
  EXPECT_EQ(differingPixels(a.picture, b.picture), 0) << when << ": the picture differs";
}

// A torus saved as PLY: curved, so its curvature colouring changes with a stretch.
std::string writeTorus(TempDir& dir, const std::string& name) {
  const std::string path = dir.file(name);
  qv::saveMesh(makeTorus(48, 24, 1.0, 0.35), path);
  return path;
}

// The Transform dock as a user moves it: Scale x to 3.5, then Apply.
void stretchAndApply(TestWindow& w) {
  qv::TransformDock* dock = w.window.transformDock();
  dock->show();
  dock->raise();
  auto* scaleX = dock->findChildren<QDoubleSpinBox*>().value(0);
  ASSERT_NE(scaleX, nullptr);
  scaleX->setValue(3.5);
  QTest::qWait(30);
  QPushButton* apply = nullptr;
  for (QPushButton* b : dock->findChildren<QPushButton*>()) {
    if (b->text() == QLatin1String("Apply")) {
      apply = b;
    }
  }
  ASSERT_NE(apply, nullptr);
  QTest::mouseClick(apply, Qt::LeftButton);
  QTest::qWait(30);
}

} // namespace

// Item 1: undo of Apply left the stretch on the object as a preview matrix.
TEST(WindowSecondRound, UndoOfApplyShearScaleGivesBackExactlyTheStateBeforeAndRedoTheStateAfter) {
  TempDir dir;
  TestWindow w;
  w.window.openFilesNow({QString::fromStdString(writeTorus(dir, "torus.ply"))});
  ASSERT_TRUE(w.document.ensureAllMeshes());
  const Snapshot before = snapshotOf(w, 0);
  stretchAndApply(w);
  const Snapshot after = snapshotOf(w, 0);
  ASSERT_NE(after.drawnPoints, before.drawnPoints) << "Apply changed nothing";
  EXPECT_EQ(w.document.undoStack()->undoText().toStdString(), "Apply Shear/Scale to torus");
  keyInView(w, Qt::Key_Z, Qt::ControlModifier);
  expectSame(before, snapshotOf(w, 0), "after undo");
  EXPECT_EQ(w.window.transformDock()->values().scale, qv::Vec3(1.0))
      << "the dock shows what is drawn";
  keyInView(w, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  expectSame(after, snapshotOf(w, 0), "after redo");
  // The bounds the view frames (r) and the proxy a drag draws follow too.
  keyInView(w, Qt::Key_Z, Qt::ControlModifier);
  qv::SceneRenderer& r = w.window.activeView()->controller().sceneRenderer();
  const qv::Bounds b = w.document.scene().objectBounds(0);
  EXPECT_NEAR(b.max.x - b.min.x, 2.7, 1e-3) << "the torus's own width again";
  // The view draws its copy of the scene's surface as it is now.
  EXPECT_TRUE(r.drawsSurface(0));
  EXPECT_EQ(r.surface(0)->GetPoints(), w.document.scene().at(0).polyData->GetPoints());
}

TEST(WindowSecondRound, UndoOfApplyWithACurvatureColouringGivesBackTheSameColours) {
  TempDir dir;
  TestWindow w;
  w.window.openFilesNow({QString::fromStdString(writeTorus(dir, "torus.ply"))});
  qv::Coloring c;
  c.array = "mean-curvature";
  c.scalarBar = true;
  ASSERT_TRUE(w.document.setColoring(0, c).isEmpty());
  const Snapshot before = snapshotOf(w, 0);
  const std::vector<double> valuesBefore = w.document.scene().at(0).colorField->values;
  stretchAndApply(w);
  ASSERT_NE(w.document.scene().at(0).colorField->values, valuesBefore)
      << "a stretched torus has another curvature";
  keyInView(w, Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(w.document.scene().at(0).colorField->values, valuesBefore);
  expectSame(before, snapshotOf(w, 0), "after undo, coloured");
}

TEST(WindowSecondRound, UndoOfApplyKeepsADistanceColouringBetweenTwoObjectsExact) {
  TempDir dir;
  TestWindow w;
  writeText(dir.file("cube.off"), cubeOff(0.5));
  w.window.openFilesNow({QString::fromStdString(writeTorus(dir, "torus.ply")),
                         QString::fromStdString(dir.file("cube.off"))});
  qv::Coloring c;
  c.array = "distance";
  ASSERT_TRUE(w.document.setColoring(1, c).isEmpty());
  w.window.sceneDock()->setCurrentIndex(0); // the torus is stretched; the cube's distances move
  const Snapshot before0 = snapshotOf(w, 0), before1 = snapshotOf(w, 1);
  const std::vector<double> distances = w.document.scene().at(1).colorField->values;
  stretchAndApply(w);
  EXPECT_NE(w.document.scene().at(1).colorField->values, distances);
  keyInView(w, Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(w.document.scene().at(1).colorField->values, distances) << "stale distances";
  expectSame(before0, snapshotOf(w, 0), "torus after undo");
  expectSame(before1, snapshotOf(w, 1), "cube after undo");
}
