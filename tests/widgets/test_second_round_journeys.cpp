// SPDX-License-Identifier: BSD-3-Clause
// Issue 27's defects driven as a person meets them: real X mouse and key
// events (xdotool), screenshots kept under build/tests/journey/round2-*.png.
// Items 1 (undo of Apply), 2 (Ctrl+Shift+Z, the start-up files), 11 (the
// sample replaced), 12 (p selects everywhere) and 14 (a small window).
#include "BatchHarness.h"
#include "JourneyUtil.h"
#include "MeshInfoDock.h"
#include "ObjectMode.h"
#include "SceneDock.h"
#include "SceneRenderer.h"
#include "TestShapes.h"
#include "TransformDock.h"
#include "ViewActions.h"
#include "ViewArea.h"
#include "ViewController.h"
#include "meshio/MeshWriter.h"
#include "vtkQuatviewTrackballStyle.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTabBar>
#include <QUndoStack>

using namespace qvtest;

namespace {

std::vector<float> drawnPoints(const qv::SceneObject& o) {
  std::vector<float> out;
  vtkPoints* p = o.polyData->GetPoints();
  for (vtkIdType i = 0; i < p->GetNumberOfPoints(); ++i) {
    double x[3];
    p->GetPoint(i, x);
    out.insert(out.end(), {float(x[0]), float(x[1]), float(x[2])});
  }
  return out;
}

// Ctrl+O, the path typed, Return: as a person opens a file.
void openByKeys(TestWindow& w, const std::string& path) {
  QSignalSpy loaded(&w.window, &qv::MainWindow::loadFinished);
  ASSERT_TRUE(XDo::key(QStringLiteral("ctrl+o")));
  ASSERT_TRUE(waitFor([&] { return visibleDialog<QFileDialog>() != nullptr; }, 5000));
  ASSERT_TRUE(XDo::type(QString::fromStdString(path)));
  ASSERT_TRUE(XDo::key(QStringLiteral("Return")));
  ASSERT_TRUE(loaded.count() > 0 || loaded.wait(10000));
  ASSERT_TRUE(w.document.ensureAllMeshes());
  QTest::qWait(100);
}

void clickTab(TestWindow& w, const QString& text) {
  for (QTabBar* t : w.window.findChildren<QTabBar*>()) {
    for (int i = 0; i < t->count(); ++i) {
      if (t->tabText(i) == text) {
        ASSERT_TRUE(XDo::click(t, t->tabRect(i).center()));
        return;
      }
    }
  }
  FAIL() << "no tab " << text.toStdString();
}

QPoint pixelOf(qv::RenderView* view, const qv::Vec3& world) {
  vtkRenderer* ren = view->renderer();
  ren->SetWorldPoint(world.x, world.y, world.z, 1.0);
  ren->WorldToDisplay();
  const double* d = ren->GetDisplayPoint();
  const double dpr = view->vtkWidget()->devicePixelRatioF();
  return QPoint(static_cast<int>(d[0] / dpr),
                view->vtkWidget()->height() - 1 - static_cast<int>(d[1] / dpr));
}

} // namespace

TEST(WindowJourney, SampleMakesWayApplyUndoRedoByKeysAndPickSelects) {
  REQUIRE_XDOTOOL();
  QSettings().clear();
  TempDir dir;
  const std::string torus = dir.file("torus.ply"), cube = dir.file("cube.off");
  qv::saveMesh(makeTorus(64, 32, 1.0, 0.35), torus);
  writeText(cube, cubeOff(2.0, 0.8));
  TestWindow w(1280, 860);
  w.window.viewActions()->spinAction()->setChecked(false);
  w.document.addSample(); // a start with no file
  ASSERT_TRUE(XDo::focus(&w.window));
  qv::RenderView* view = w.window.activeView();
  QWidget* vtk = view->vtkWidget();
  shot(w.window, "round2-1-sample");

  // Item 11: the first file opened replaces the sample and is framed.
  openByKeys(w, torus);
  ASSERT_EQ(w.document.scene().size(), 1u) << "the trefoil stayed beside the file";
  EXPECT_EQ(w.document.scene().at(0).name, "torus");
  shot(w.window, "round2-2-torus-replaces-sample");

  // Item 1: Scale x to 3.5 in the Transform tab, Apply, then Ctrl+Z over
  // the view: the torus as it was; Ctrl+Shift+Z: stretched again.
  clickTab(w, QStringLiteral("Transform"));
  auto* scaleX = w.window.transformDock()->findChildren<QDoubleSpinBox*>().value(0);
  ASSERT_TRUE(waitFor([&] { return scaleX->isVisible(); }, 3000));
  const std::vector<float> before = drawnPoints(w.document.scene().at(0));
  const QImage beforeImage = viewImage(view);
  ASSERT_TRUE(XDo::click(scaleX, scaleX->rect().center()));
  XDo::key(QStringLiteral("ctrl+a"));
  XDo::type(QStringLiteral("3.5"));
  XDo::key(QStringLiteral("Tab"));
  ASSERT_TRUE(waitFor([&] { return w.document.scene().at(0).preview != qv::Mat4(1.0); }, 3000));
  QPushButton* apply = nullptr;
  for (QPushButton* b : w.window.transformDock()->findChildren<QPushButton*>()) {
    apply = b->text() == QLatin1String("Apply") ? b : apply;
  }
  ASSERT_NE(apply, nullptr);
  ASSERT_TRUE(XDo::clickCentre(apply));
  ASSERT_TRUE(waitFor(
      [&] { return w.document.undoStack()->undoText().startsWith(QLatin1String("Apply")); }, 3000));
  const std::vector<float> after = drawnPoints(w.document.scene().at(0));
  ASSERT_NE(after, before);
  const QImage afterImage = viewImage(view);
  shot(w.window, "round2-3-applied");
  ASSERT_TRUE(XDo::moveTo(vtk, vtk->rect().center()));
  ASSERT_TRUE(XDo::key(QStringLiteral("ctrl+z")));
  ASSERT_TRUE(waitFor([&] { return drawnPoints(w.document.scene().at(0)) == before; }, 3000));
  EXPECT_EQ(w.document.scene().at(0).preview, qv::Mat4(1.0)) << "a stretch left on the object";
  EXPECT_EQ(differingPixels(viewImage(view), beforeImage), 0) << "undo: not the torus as it was";
  shot(w.window, "round2-4-undone");
  ASSERT_TRUE(XDo::key(QStringLiteral("ctrl+shift+z")));
  ASSERT_TRUE(waitFor([&] { return drawnPoints(w.document.scene().at(0)) == after; }, 3000))
      << "Ctrl+Shift+Z did not redo";
  EXPECT_EQ(differingPixels(viewImage(view), afterImage), 0);
  shot(w.window, "round2-5-redone");

  // Item 12: a second mesh, then p over the torus: the torus is current in
  // the Scene dock and the docks.
  openByKeys(w, cube);
  ASSERT_EQ(w.document.scene().size(), 2u);
  ASSERT_EQ(w.window.sceneDock()->currentIndex(), 1);
  view->render();
  const QPoint onTorus = pixelOf(view, qv::Vec3(-3.5 * 1.0, 0.0, 0.35));
  ASSERT_TRUE(XDo::moveTo(vtk, onTorus));
  ASSERT_TRUE(XDo::key(QStringLiteral("p")));
  ASSERT_TRUE(waitFor([&] { return view->controller().objectMode().active(); }, 3000))
      << "p at " << onTorus.x() << "," << onTorus.y();
  EXPECT_EQ(w.window.sceneDock()->currentIndex(), 0);
  EXPECT_TRUE(w.window.meshInfoDock()->text().contains(QLatin1String("torus")));
  shot(w.window, "round2-6-picked-torus-is-current");
  ASSERT_TRUE(XDo::key(QStringLiteral("Escape")));
  QSettings().clear();
}

TEST(WindowJourney, StartUpFilesSurviveCtrlZAndASmallWindowKeepsHalfForTheView) {
  REQUIRE_XDOTOOL();
  QSettings().clear();
  TempDir dir;
  const std::string donut = dir.file("donut.ply");
  qv::saveMesh(makeTorus(48, 24, 1.0, 0.4), donut);
  TestWindow w(1280, 860);
  // As `quatview donut.ply` opens it: no undo step.
  ASSERT_TRUE(w.window.openFilesNow({QString::fromStdString(donut)}, false).isEmpty());
  ASSERT_TRUE(XDo::focus(&w.window));
  QWidget* vtk = w.window.activeView()->vtkWidget();
  ASSERT_TRUE(XDo::moveTo(vtk, vtk->rect().center()));
  ASSERT_TRUE(XDo::key(QStringLiteral("ctrl+z")));
  ASSERT_TRUE(XDo::key(QStringLiteral("ctrl+shift+z")));
  EXPECT_EQ(w.document.scene().size(), 1u) << "one key press lost the scene";
  shot(w.window, "round2-7-start-file-kept");

  // Item 14: the window made small by the X server (as a window manager or
  // a user's drag would): the view keeps half.
  for (const QSize size : {QSize(700, 500), QSize(640, 480)}) {
    ASSERT_TRUE(XDo::run({QStringLiteral("windowsize"), QString::number(w.window.winId()),
                          QString::number(size.width()), QString::number(size.height())},
                         500));
    ASSERT_TRUE(waitFor([&] { return w.window.size() == size; }, 3000))
        << w.window.width() << "x" << w.window.height();
    QTest::qWait(200);
    EXPECT_GE(w.window.viewArea()->width(), size.width() / 2 - 4);
    EXPECT_GE(w.window.viewArea()->height(), size.height() / 2 - 4);
    shot(w.window, "round2-8-small-" + std::to_string(size.width()));
  }
  QSettings().clear();
}
