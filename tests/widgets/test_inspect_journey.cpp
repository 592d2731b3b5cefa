// SPDX-License-Identifier: BSD-3-Clause
// Looking inside in the window, driven by real X input (xdotool): c over the
// view shows the section plane, P over its outline picks it and a drag turns
// it, Shift+C flips it, the Scene dock lists it; m twice measures and the
// Measurements dock lists, renames and deletes; v probes under the cursor.
// Screenshots under build/tests/journey/inspect-*.png.
#include "InspectionActions.h"
#include "InspectionEdits.h"
#include "InspectionTools.h"
#include "JourneyUtil.h"
#include "MeasurementActors.h"
#include "MeasurementsDock.h"
#include "ObjectMode.h"
#include "SceneDock.h"
#include "SceneRenderer.h"
#include "SurfacePick.h"
#include "ViewActions.h"
#include "ViewController.h"

#include <QListWidget>
#include <QStatusBar>
#include <QTableWidget>
#include <QUndoStack>

using namespace qvtest;

TEST(WindowJourney, SectionPlaneMeasurementsAndProbeByKeysMouseAndDocks) {
  REQUIRE_XDOTOOL();
  TestWindow w(1280, 860);
  w.window.viewActions()->spinAction()->setChecked(false); // a release does not keep turning
  w.document.addSample();
  ASSERT_TRUE(XDo::focus(&w.window));
  qv::RenderView* view = w.window.activeView();
  QWidget* vtk = view->vtkWidget();
  const QPoint c = vtk->rect().center();
  const QImage before = viewImage(view);

  // 1. c over the view: a plane through L facing the camera; the front half goes.
  ASSERT_TRUE(XDo::moveTo(vtk, c));
  ASSERT_TRUE(XDo::key(QStringLiteral("c")));
  const qv::Scene& scene = w.document.scene();
  ASSERT_TRUE(waitFor([&] { return scene.section().enabled; }, 3000));
  EXPECT_NEAR(scene.section().normal.z, -1.0, 1e-12); // the default view looks down -z
  const QImage cut = viewImage(view);
  EXPECT_GT(differingPixels(before, cut), 2000) << "the cut changed nothing on screen";
  shot(w.window, "inspect-1-plane");
  qv::SceneDock* dock = w.window.sceneDock();
  ASSERT_GE(dock->sectionRow(), 0) << "no Section plane row in the Scene dock";
  EXPECT_EQ(dock->list()->item(dock->sectionRow())->checkState(), Qt::Checked);

  // 2. P over the outline (its normal stroke ends at the centre) picks it;
  // a drag turns it, one undo step.
  ASSERT_TRUE(XDo::key(QStringLiteral("p")));
  ASSERT_TRUE(
      waitFor([&] { return view->controller().objectMode().sectionPlaneSelected(); }, 3000));
  EXPECT_EQ(w.window.statusMode(), QStringLiteral("Object: section plane"));
  const qv::Vec3 n0 = scene.section().normal;
  const int steps = w.document.undoStack()->count();
  ASSERT_TRUE(XDo::drag(vtk, c, c + QPoint(160, 0)));
  ASSERT_TRUE(waitFor([&] { return w.document.undoStack()->count() == steps + 1; }, 3000));
  EXPECT_GT(glm::length(scene.section().normal - n0), 0.1);
  // A horizontal drag turns about the view's y (the pointer and the ball centre
  // may differ by a pixel).
  EXPECT_NEAR(scene.section().normal.y, 0.0, 1e-3);
  shot(w.window, "inspect-2-turned");
  ASSERT_TRUE(XDo::key(QStringLiteral("Escape")));
  ASSERT_TRUE(waitFor([&] { return !view->controller().objectMode().active(); }, 3000));
  w.document.undoStack()->undo();
  EXPECT_EQ(scene.section().normal, n0);

  // Picking the plane made its row current; the trefoil's row, clicked,
  // makes the knot current again. Inspect > Cut Current Object, unticked:
  // the trefoil is whole again (only the outline differs from the picture
  // before the plane).
  EXPECT_EQ(dock->list()->currentRow(), dock->sectionRow()) << "p selects what it picks";
  ASSERT_TRUE(XDo::click(dock->list()->viewport(),
                         dock->list()->visualItemRect(dock->list()->item(0)).center()));
  ASSERT_TRUE(waitFor([&] { return dock->currentIndex() == 0; }, 3000));
  clickMenu(w.window, QStringLiteral("Inspect"), {QStringLiteral("Cut Current Object")});
  ASSERT_TRUE(waitFor([&] { return !scene.at(0).clipped; }, 3000));
  EXPECT_LT(differingPixels(before, viewImage(view)), differingPixels(before, cut) / 4);
  clickMenu(w.window, QStringLiteral("Inspect"), {QStringLiteral("Cut Current Object")});
  ASSERT_TRUE(waitFor([&] { return scene.at(0).clipped; }, 3000));

  // 3. Shift+C flips; unticking the dock row hides the plane.
  const qv::Vec3 n1 = scene.section().normal;
  ASSERT_TRUE(XDo::moveTo(vtk, c));
  ASSERT_TRUE(XDo::key(QStringLiteral("shift+c")));
  ASSERT_TRUE(waitFor([&] { return scene.section().normal == -n1; }, 3000));
  QListWidgetItem* row = dock->list()->item(dock->sectionRow());
  ASSERT_TRUE(XDo::click(dock->list()->viewport(),
                         dock->list()->visualItemRect(row).topLeft() + QPoint(10, 8)));
  ASSERT_TRUE(waitFor([&] { return !scene.section().enabled; }, 3000));
  EXPECT_EQ(differingPixels(before, viewImage(view)), 0) << "a hidden plane still cuts";

  // 4. m over two points of the trefoil: a measurement, listed in the dock.
  qv::MeasurementsDock* measurements = w.window.inspectionActions()->measurementsDock();
  measurements->show();
  measurements->raise();
  const auto hitAt = [&](QPoint p) {
    const int h = vtk->height();
    return qv::pickSurface(view->renderer(), p.x(), h - 1 - p.y()).has_value();
  };
  // Two surface points: search along the centre row.
  std::vector<QPoint> onSurface;
  for (int x = 0; x < vtk->width() && onSurface.size() < 2; x += 4) {
    const QPoint p(x, c.y() + 40);
    if (hitAt(p) && (onSurface.empty() || (p - onSurface[0]).manhattanLength() > 120)) {
      onSurface.push_back(p);
    }
  }
  ASSERT_EQ(onSurface.size(), 2u);
  ASSERT_TRUE(XDo::moveTo(vtk, onSurface[0]));
  ASSERT_TRUE(XDo::key(QStringLiteral("m")));
  ASSERT_TRUE(waitFor([&] { return view->controller().inspection().measuring(); }, 3000));
  ASSERT_TRUE(XDo::moveTo(vtk, onSurface[1]));
  ASSERT_TRUE(XDo::key(QStringLiteral("m")));
  ASSERT_TRUE(waitFor([&] { return scene.measurements().size() == 1; }, 3000));
  EXPECT_GT(scene.measurements()[0].distance, 0.5);
  ASSERT_TRUE(waitFor([&] { return measurements->table()->rowCount() == 1; }, 3000));
  EXPECT_EQ(measurements->table()->item(0, 0)->text(), QStringLiteral("m1"));
  EXPECT_TRUE(w.window.statusBar()->currentMessage().startsWith(QStringLiteral("m1: ")))
      << w.window.statusBar()->currentMessage().toStdString();
  EXPECT_EQ(view->controller().sceneRenderer().measurementActors().labelCount(), 1u);
  shot(w.window, "inspect-3-measured");
  // m over the background says so.
  ASSERT_TRUE(XDo::moveTo(vtk, QPoint(6, 6)));
  ASSERT_TRUE(XDo::key(QStringLiteral("m")));
  ASSERT_TRUE(
      waitFor([&] { return w.window.statusBar()->currentMessage().contains("no surface"); }, 3000));
  EXPECT_EQ(scene.measurements().size(), 1u);
  // Rename in place (double-click, type), copy as text, delete.
  QTableWidget* table = measurements->table();
  const QRect cell = table->visualItemRect(table->item(0, 0));
  ASSERT_TRUE(XDo::moveTo(table->viewport(), cell.center()));
  ASSERT_TRUE(XDo::run({QStringLiteral("click"), QStringLiteral("--repeat"), QStringLiteral("2"),
                        QStringLiteral("--delay"), QStringLiteral("80"), QStringLiteral("1")}));
  QTest::qWait(300);
  ASSERT_TRUE(XDo::key(QStringLiteral("ctrl+a")));
  ASSERT_TRUE(XDo::type(QStringLiteral("span")));
  ASSERT_TRUE(XDo::key(QStringLiteral("Return")));
  ASSERT_TRUE(waitFor([&] { return scene.measurements()[0].name == "span"; }, 3000));
  EXPECT_TRUE(measurements->selectionText().startsWith(QStringLiteral("span: ")));
  table->selectRow(0);
  measurements->deleteSelection();
  EXPECT_TRUE(scene.measurements().empty());
  w.document.undoStack()->undo(); // the delete is undoable
  EXPECT_EQ(scene.measurements().size(), 1u);

  // 5. v: the probe reads the face under the cursor into the status bar.
  ASSERT_TRUE(XDo::moveTo(vtk, onSurface[0]));
  ASSERT_TRUE(XDo::key(QStringLiteral("v")));
  ASSERT_TRUE(XDo::moveTo(vtk, onSurface[0] + QPoint(2, 1)));
  ASSERT_TRUE(waitFor(
      [&] { return w.window.statusBar()->currentMessage().startsWith("trefoil  face "); }, 3000))
      << w.window.statusBar()->currentMessage().toStdString();
  EXPECT_TRUE(w.window.statusBar()->currentMessage().contains("Normals ("));
  EXPECT_TRUE(w.window.inspectionActions()->probeAction()->isChecked());
  shot(w.window, "inspect-4-probe");
  ASSERT_TRUE(XDo::key(QStringLiteral("v")));
  EXPECT_FALSE(view->controller().inspection().probing());
  w.document.undoStack()->setClean();
}
