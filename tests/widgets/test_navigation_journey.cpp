// SPDX-License-Identifier: BSD-3-Clause
// The navigation modes in the window, driven by real X input (xdotool):
// View > Rotation Mode by clicking the menus, drags and arrow keys over the
// view, Ctrl+wheel towards the cursor, Session > New Orbit through its
// dialog. Screenshots under build/tests/journey/nav-*.png.
#include "BatchHarness.h"
#include "JourneyUtil.h"
#include "OrbitDialog.h"
#include "SessionController.h"
#include "ViewActions.h"
#include "ViewController.h"
#include "math/Quaternion.h"
#include "math/TrackballMath.h"
#include "vtkQuatviewTrackballStyle.h"

#include <QSettings>

using namespace qvtest;

namespace {
double degreesBetween(const qv::Quat& a, const qv::Quat& b) {
  return qv::quatAngle(qv::quatMul(qv::quatConjugate(a), b)) * 180.0 / qv::kPi;
}
} // namespace

TEST(WindowJourney, RotationModesArrowKeysZoomToTheCursorAndAnOrbitFromTheMenus) {
  REQUIRE_XDOTOOL();
  TestWindow w(1280, 860);
  w.window.viewActions()->spinAction()->setChecked(false); // no timing in the checks
  w.document.addSample();
  ASSERT_TRUE(XDo::focus(&w.window));
  qv::RenderView* view = w.window.activeView();
  QWidget* vtk = view->vtkWidget();
  vtkQuatviewTrackballStyle* style = view->controller().style();

  // 1. View > Rotation Mode > Turntable, clicked; then drags every way.
  const qv::Vec3 up0 = qv::rotate(style->GetCameraState().qRot, qv::Vec3(0, 1, 0));
  clickMenu(w.window, QStringLiteral("View"),
            {QStringLiteral("Rotation Mode"), QStringLiteral("Turntable (up stays up)")});
  ASSERT_TRUE(waitFor([&] { return style->GetRotationMode() == qv::RotationMode::Turntable; }));
  EXPECT_TRUE(w.window.viewActions()->rotationModeAction(qv::RotationMode::Turntable)->isChecked());
  const QPoint c = vtk->rect().center();
  ASSERT_TRUE(XDo::drag(vtk, c, c + QPoint(240, 30)));
  ASSERT_TRUE(XDo::drag(vtk, c, c + QPoint(-60, 220)));
  ASSERT_TRUE(XDo::drag(vtk, c + QPoint(100, -200), c + QPoint(-150, 180)));
  const qv::Quat afterDrags = style->GetCameraState().qRot;
  EXPECT_GT(degreesBetween(qv::quatIdentity(), afterDrags), 20.0) << "the drags did not turn";
  EXPECT_LT(std::abs(glm::dot(qv::rotate(afterDrags, qv::Vec3(1, 0, 0)), up0)), 1e-9);
  EXPECT_GT(glm::dot(qv::rotate(afterDrags, qv::Vec3(0, 1, 0)), up0), 0.0);
  shot(w.window, "nav-1-turntable");

  // 2. Arrow keys over the view: 15 degrees each, about the up axis.
  ASSERT_TRUE(XDo::moveTo(vtk, c));
  ASSERT_TRUE(XDo::key(QStringLiteral("Left")));
  ASSERT_TRUE(waitFor([&] { return style->GetCameraState().qRot != afterDrags; }, 3000));
  EXPECT_NEAR(degreesBetween(afterDrags, style->GetCameraState().qRot), 15.0, 1e-9);
  EXPECT_LT(std::abs(glm::dot(qv::rotate(style->GetCameraState().qRot, qv::Vec3(1, 0, 0)), up0)),
            1e-9);

  // 3. Anchored: a drag out and back returns exactly.
  clickMenu(
      w.window, QStringLiteral("View"),
      {QStringLiteral("Rotation Mode"), QStringLiteral("Anchored Trackball (path independent)")});
  ASSERT_TRUE(waitFor([&] { return style->GetRotationMode() == qv::RotationMode::Anchored; }));
  const qv::Quat beforeLoop = style->GetCameraState().qRot;
  ASSERT_TRUE(XDo::dragThrough(
      vtk, c, {c + QPoint(200, 0), c + QPoint(200, 200), c + QPoint(0, 200), c}, 0.05));
  EXPECT_LT(degreesBetween(beforeLoop, style->GetCameraState().qRot), 1e-7)
      << "a closed anchored drag did not return";

  // 4. Ctrl+wheel off the centre: closer, towards the cursor.
  const qv::CameraState beforeZoom = style->GetCameraState();
  const QPoint off = c + QPoint(250, -150);
  ASSERT_TRUE(XDo::moveTo(vtk, off));
  ASSERT_TRUE(XDo::run({QStringLiteral("keydown"), QStringLiteral("ctrl"), QStringLiteral("click"),
                        QStringLiteral("4"), QStringLiteral("click"), QStringLiteral("4"),
                        QStringLiteral("keyup"), QStringLiteral("ctrl")}));
  ASSERT_TRUE(waitFor([&] { return style->GetCameraState() != beforeZoom; }, 3000));
  const qv::CameraState zoomed = style->GetCameraState();
  EXPECT_LT(zoomed.zEye + zoomed.t.z, 0.9 * (beforeZoom.zEye + beforeZoom.t.z));
  // The view moved towards the cursor: right (+x) and up (+y on screen).
  EXPECT_GT(zoomed.t.x, beforeZoom.t.x);
  EXPECT_GT(zoomed.t.y, beforeZoom.t.y);
  shot(w.window, "nav-2-zoomed");

  // 5. Session > New Orbit..., the dialog answered with its defaults.
  whenDialog<qv::OrbitDialog>([](qv::OrbitDialog* d) { d->accept(); });
  clickMenu(w.window, QStringLiteral("Session"), {QStringLiteral("New Orbit...")});
  ASSERT_TRUE(waitFor([&] { return w.window.session()->session().keyframes.size() == 4; }));
  EXPECT_TRUE(w.window.session()->session().closed);
  EXPECT_NEAR(w.window.session()->duration(), 8.0, 1e-12);
  shot(w.window, "nav-3-orbit");

  // The mode is remembered (the orbit is an unsaved session: no question).
  w.window.session()->setModified(false);
  w.window.close();
  EXPECT_EQ(QSettings().value(QStringLiteral("view/rotationMode")).toString(),
            QStringLiteral("anchored"));
}
