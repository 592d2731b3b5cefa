// SPDX-License-Identifier: BSD-3-Clause
// The window driven as a person drives it: real X mouse and key events
// (xdotool through the X server), menus opened by clicking them, dialogs
// answered by typing. Each step asserts on the window's state and keeps a
// screenshot under build/tests/journey/ to look at.
#include "BatchHarness.h"
#include "ExportDialog.h"
#include "GuiTestUtil.h"
#include "JourneyUtil.h"
#include "ObjectMode.h"
#include "QuatviewEvents.h"
#include "RenderView.h"
#include "SceneDock.h"
#include "SceneRenderer.h"
#include "SessionDock.h"
#include "TransformDock.h"
#include "ViewActions.h"
#include "ViewArea.h"
#include "ViewController.h"
#include "math/Transforms.h"
#include "vtkQuatviewTrackballStyle.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkCallbackCommand.h>
#include <vtkImageData.h>
#include <vtkPNGReader.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <QDir>
#include <QFileDialog>
#include <QImage>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QPointer>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QStatusBar>
#include <QTabBar>
#include <QTableWidget>

#include <chrono>
#include <filesystem>
#include <thread>

using namespace qvtest;

namespace {

// The window-space pixel of the sample knot nearest the eye (it is drawn).
QPoint knotPixel(qv::RenderView* view, const qv::SceneObject& o) {
  vtkRenderer* ren = view->renderer();
  double nearest = 1e300;
  QPoint best;
  const qv::Mat4 m = o.matrix;
  for (int k = 0; k < 48; ++k) {
    const auto p = o.mesh->point(qv::PolyMesh::VertexHandle(k * 7));
    const qv::Vec4 w = m * qv::Vec4(p[0], p[1], p[2], 1.0);
    ren->SetWorldPoint(w.x, w.y, w.z, 1.0);
    ren->WorldToDisplay();
    const double* d = ren->GetDisplayPoint();
    if (d[2] < nearest) {
      nearest = d[2];
      const double dpr = view->vtkWidget()->devicePixelRatioF();
      best = QPoint(static_cast<int>(d[0] / dpr),
                    view->vtkWidget()->height() - 1 - static_cast<int>(d[1] / dpr));
    }
  }
  return best;
}

} // namespace

TEST(WindowJourney, OpenOrbitPickShearKeyframesPlayExportAndFourViews) {
  REQUIRE_XDOTOOL();
  TempDir dir;
  const std::string cube = dir.file("cube.off");
  writeText(cube, cubeOff(3.0));
  TestWindow w(1280, 860);
  w.window.viewActions()->spinAction()->setChecked(false); // images must not depend on timing
  // The knot as a mesh of the user's: the start-up sample would make way
  // for the cube opened below (issue 27; that journey is its own).
  w.document.addSample(false);
  ASSERT_TRUE(XDo::focus(&w.window));
  qv::RenderView* view = w.window.activeView();
  QWidget* vtk = view->vtkWidget();
  const QImage start = viewImage(view);
  shot(w.window, "01-start");

  // 1. Open a second mesh: Ctrl+O, type its path, Return.
  QSignalSpy loaded(&w.window, &qv::MainWindow::loadFinished);
  ASSERT_TRUE(XDo::key(QStringLiteral("ctrl+o")));
  ASSERT_TRUE(waitFor([&] { return visibleDialog<QFileDialog>() != nullptr; }, 5000));
  ASSERT_TRUE(XDo::type(QString::fromStdString(cube)));
  ASSERT_TRUE(XDo::key(QStringLiteral("Return")));
  ASSERT_TRUE(loaded.count() > 0 || loaded.wait(10000));
  ASSERT_EQ(w.document.scene().size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_TRUE(w.document.scene().at(i).visible);
    EXPECT_EQ(w.window.sceneDock()->list()->item(static_cast<int>(i))->checkState(), Qt::Checked);
  }
  EXPECT_EQ(w.document.undoStack()->count(), 1);
  EXPECT_EQ(w.document.undoStack()->undoText().toStdString(), "Open cube");
  const QImage opened = viewImage(view);
  EXPECT_GT(differingPixels(start, opened), 500) << "the new mesh is not in the picture";
  shot(w.window, "02-opened");

  // 2. Orbit: a left drag over the view turns the camera.
  const qv::CameraState before = view->controller().style()->GetCameraState();
  const QPoint c = vtk->rect().center();
  ASSERT_TRUE(XDo::drag(vtk, c, c + QPoint(120, 40)));
  EXPECT_NE(view->controller().style()->GetCameraState(), before);
  const QImage orbited = viewImage(view);
  EXPECT_GT(differingPixels(opened, orbited), 500);
  shot(w.window, "03-orbited");

  // 3. Pick and move: P over the knot, a drag moves it, Esc gives the camera back.
  const QPoint knot = knotPixel(view, w.document.scene().at(0));
  ASSERT_TRUE(XDo::moveTo(vtk, knot));
  ASSERT_TRUE(XDo::key(QStringLiteral("p")));
  ASSERT_TRUE(view->controller().objectMode().active())
      << "P over the knot at " << knot.x() << "," << knot.y();
  EXPECT_EQ(w.window.statusMode().toStdString(), "Object: trefoil");
  const qv::CameraState frozen = view->controller().style()->GetCameraState();
  const qv::Mat4 m0 = w.document.scene().at(0).matrix;
  ASSERT_TRUE(XDo::drag(vtk, knot, knot + QPoint(60, -30)));
  EXPECT_GT(qv::maxAbsDifference(m0, w.document.scene().at(0).matrix), 1e-3);
  EXPECT_EQ(view->controller().style()->GetCameraState(), frozen);
  EXPECT_EQ(w.document.undoStack()->undoText().toStdString(), "Move trefoil");
  shot(w.window, "04-object-moved");
  ASSERT_TRUE(XDo::key(QStringLiteral("Escape")));
  EXPECT_FALSE(view->controller().objectMode().active());
  EXPECT_EQ(w.window.statusMode().toStdString(), "Camera");

  // 4. Shear and apply: the Transform tab, drag a shear slider, Apply.
  w.window.sceneDock()->setCurrentIndex(0);
  QTabBar* tabs = nullptr;
  int transformTab = -1;
  for (QTabBar* t : w.window.findChildren<QTabBar*>()) {
    for (int i = 0; i < t->count(); ++i) {
      if (t->tabText(i) == QLatin1String("Transform")) {
        tabs = t;
        transformTab = i;
      }
    }
  }
  ASSERT_NE(tabs, nullptr) << "the Transform dock is not a tab";
  ASSERT_TRUE(XDo::click(tabs, tabs->tabRect(transformTab).center()));
  QSlider* shear = w.window.transformDock()->shearSlider(0);
  ASSERT_TRUE(waitFor([&] { return shear->isVisible(); }, 3000));
  const auto vertexBefore = w.document.scene().at(0).mesh->point(qv::PolyMesh::VertexHandle(0));
  const QPoint handle(shear->width() / 2, shear->height() / 2);
  ASSERT_TRUE(XDo::drag(shear, handle, handle + QPoint(shear->width() / 4, 0), 6));
  EXPECT_NE(w.document.scene().at(0).preview, qv::Mat4(1.0)) << "the slider previews no shear";
  EXPECT_EQ(w.document.scene().at(0).mesh->point(qv::PolyMesh::VertexHandle(0)), vertexBefore);
  QPushButton* apply = nullptr;
  for (QPushButton* b : w.window.transformDock()->findChildren<QPushButton*>()) {
    if (b->text() == QLatin1String("Apply")) {
      apply = b;
    }
  }
  ASSERT_NE(apply, nullptr);
  ASSERT_TRUE(XDo::clickCentre(apply));
  EXPECT_NE(w.document.scene().at(0).mesh->point(qv::PolyMesh::VertexHandle(0)), vertexBefore);
  EXPECT_EQ(w.document.scene().at(0).preview, qv::Mat4(1.0));
  EXPECT_EQ(w.document.undoStack()->undoText().toStdString(), "Apply Shear/Scale to trefoil");
  shot(w.window, "05-sheared");

  // 5. Three key frames with K over the view (after clicking a dock button,
  // so the view does not have the focus), then Play.
  for (int k = 0; k < 3; ++k) {
    ASSERT_TRUE(XDo::moveTo(vtk, c));
    ASSERT_TRUE(XDo::key(QStringLiteral("k")));
    ASSERT_EQ(w.window.session()->session().keyframes.size(), static_cast<std::size_t>(k + 1))
        << "K over the view after a click on Apply";
    if (k < 2) {
      ASSERT_TRUE(XDo::drag(vtk, c, c + QPoint(0, 80)));
    }
  }
  EXPECT_EQ(w.window.sessionDock()->table()->rowCount(), 3);
  EXPECT_EQ(w.window.sessionDock()->timeText().toStdString(), "2.00 / 2.00 s");
  QPushButton* play = nullptr;
  for (QPushButton* b : w.window.sessionDock()->findChildren<QPushButton*>()) {
    if (b->text() == QLatin1String("Play")) {
      play = b;
    }
  }
  ASSERT_NE(play, nullptr);
  const qv::CameraState atEnd = view->controller().style()->GetCameraState();
  ASSERT_TRUE(XDo::clickCentre(play));
  ASSERT_TRUE(waitFor([&] { return w.window.session()->playing(); }, 2000));
  QTest::qWait(700);
  EXPECT_NE(view->controller().style()->GetCameraState(), atEnd) << "playback moves the camera";
  shot(w.window, "06-playing");
  ASSERT_TRUE(waitFor([&] { return !w.window.session()->playing(); }, 6000))
      << "a Once session stops at its end";
  EXPECT_EQ(w.window.sessionDock()->timeText().toStdString(), "2.00 / 2.00 s");

  // 6. Export frames: File > Export Frames..., type the folder, OK.
  const std::string frames = dir.file("frames");
  std::filesystem::create_directories(frames);
  // The dialogs are modal: their answers are set up before the click that
  // opens them, and given with keys as a person would.
  // Without a window manager a new dialog does not get the X focus by
  // itself: give it, as a click on it would. A dialog still open 8 s after
  // its key is a failure, closed so the test ends instead of hanging.
  bool folderAsked = false, sizeAsked = false;
  auto answerWithReturn = [](QDialog* d) {
    XDo::focus(d);
    XDo::key(QStringLiteral("Return"));
    QPointer<QDialog> guard(d);
    QTimer::singleShot(8000, [guard] {
      if (guard && guard->isVisible()) {
        ADD_FAILURE() << "Return did not close " << guard->windowTitle().toStdString();
        guard->reject();
      }
    });
  };
  whenDialog<QFileDialog>([&](QFileDialog* d) {
    folderAsked = true;
    d->setDirectory(QString::fromStdString(frames));
    whenDialog<qv::ExportDialog>([&](qv::ExportDialog* e) {
      sizeAsked = true;
      answerWithReturn(e); // fps and size as offered: OK
    });
    answerWithReturn(d);
  });
  clickMenu(w.window, QStringLiteral("File"), {QStringLiteral("Export Frames...")});
  ASSERT_TRUE(waitFor([&] { return folderAsked && sizeAsked; }, 10000));
  ASSERT_TRUE(waitFor(
      [&] {
        return std::filesystem::exists(frames + "/frame_00000.png") &&
               w.window.statusBar()->currentMessage().contains("Wrote");
      },
      30000));
  const QString said = w.window.statusBar()->currentMessage();
  EXPECT_TRUE(said.contains(QString::fromStdString(frames))) << said.toStdString();
  vtkNew<vtkPNGReader> png;
  png->SetFileName((frames + "/frame_00000.png").c_str());
  png->Update();
  EXPECT_EQ(png->GetOutput()->GetDimensions()[0] % 2, 0);
  EXPECT_EQ(png->GetOutput()->GetDimensions()[1] % 2, 0);
  shot(w.window, "07-exported");

  // 7. Four views: View > Layout > 4 Views; each shows the scene.
  clickMenu(w.window, QStringLiteral("View"),
            {QStringLiteral("Layout"), QStringLiteral("4 Views")});
  ASSERT_TRUE(waitFor([&] { return w.window.viewArea()->viewCount() == 4; }, 3000));
  EXPECT_TRUE(w.window.viewActions()->layoutAction(3)->isChecked());
  QTest::qWait(300);
  for (int i = 0; i < 4; ++i) {
    qv::RenderView* v = w.window.viewArea()->view(i);
    EXPECT_EQ(v->controller().sceneRenderer().triangleCount(),
              view->controller().sceneRenderer().triangleCount());
    const QImage img = viewImage(v);
    const QRgb corner = img.pixel(img.width() - 2, img.height() - 2); // background
    int mesh = 0;
    for (int y = 0; y < img.height(); y += 4) {
      for (int x = 0; x < img.width(); x += 4) {
        mesh += qAbs(qGray(img.pixel(x, y)) - qGray(corner)) > 40 ? 1 : 0;
      }
    }
    EXPECT_GT(mesh, 50) << "view " << i << " shows no mesh";
  }
  shot(w.window, "08-four-views");
}

// A click must stop a spin at once on a slow renderer. Measured on screen
// (scripts/measure-spin-stop.sh), the old repeating spin timer kept frames
// coming 0.5-0.7 s after the click: a frame slower than the timer's interval
// found the timer overdue and the next one started back to back, leaving the
// event loop and the X server no gap. The spin now re-arms a one-shot timer
// after each frame; this test checks that, then that a real click stops the
// spin within the frame being drawn.
TEST(WindowJourney, AClickStopsTheSpinAtOnceOnASlowRenderer) {
  REQUIRE_XDOTOOL();
  TestWindow w(1280, 860);
  w.window.viewActions()->spinAction()->setChecked(true);
  w.document.addSample();
  ASSERT_TRUE(XDo::focus(&w.window));
  qv::RenderView* view = w.window.activeView();
  auto* style = view->controller().style();
  // A slow renderer: every frame takes 60 ms more, beyond the 16 ms interval.
  vtkNew<vtkCallbackCommand> slow;
  slow->SetCallback([](vtkObject*, unsigned long, void*, void*) {
    std::this_thread::sleep_for(std::chrono::milliseconds(60));
  });
  view->renderWindow()->AddObserver(vtkCommand::EndEvent, slow);
  // Spin steps: camera changes while the style spins.
  struct Steps {
    vtkQuatviewTrackballStyle* style;
    int count = 0;
  } steps{style};
  vtkNew<vtkCallbackCommand> step;
  step->SetClientData(&steps);
  step->SetCallback([](vtkObject*, unsigned long, void* data, void*) {
    auto* s = static_cast<Steps*>(data);
    s->count += s->style->IsSpinning() ? 1 : 0;
  });
  style->AddObserver(qv::CameraChangedEvent, step);
  QWidget* vtk = view->vtkWidget();
  const QPoint a = vtk->mapToGlobal(vtk->rect().center());
  for (int trial = 0; trial < 3; ++trial) {
    // Released while moving: the knot spins.
    QStringList fling{QStringLiteral("mousemove"), QString::number(a.x()), QString::number(a.y()),
                      QStringLiteral("mousedown"), QStringLiteral("1")};
    for (int i = 1; i <= 4; ++i) {
      fling << QStringLiteral("mousemove") << QString::number(a.x() + 20 * i)
            << QString::number(a.y() + 3 * i);
    }
    fling << QStringLiteral("mouseup") << QStringLiteral("1");
    ASSERT_TRUE(XDo::run(fling, 0));
    ASSERT_TRUE(waitFor([&] { return style->IsSpinning(); }, 5000)) << "no spin after the fling";
    QTest::qWait(700 + 37 * trial); // the click lands at another point of a frame each time
    ASSERT_TRUE(style->IsSpinning());
    // Each frame arms the next: a one-shot timer, never a repeating one that
    // is overdue the moment a slow frame ends.
    vtkRenderWindowInteractor* iren = view->renderWindow()->GetInteractor();
    ASSERT_GE(style->GetAnimationTimerId(), 0);
    EXPECT_TRUE(iren->IsOneShotTimer(style->GetAnimationTimerId()));
    // A click, as X delivers it while frames are being drawn.
    ASSERT_TRUE(XDo::run({QStringLiteral("click"), QStringLiteral("1")}, 0));
    const int atClick = steps.count;
    ASSERT_TRUE(waitFor([&] { return !style->IsSpinning(); }, 5000));
    EXPECT_LE(steps.count - atClick, 1)
        << "trial " << trial << ": " << steps.count - atClick << " spin frames after the click";
    const qv::CameraState stopped = style->GetCameraState();
    QTest::qWait(300);
    EXPECT_EQ(style->GetCameraState(), stopped) << "the knot still turns after the click";
  }
  style->RemoveObserver(step);
  view->renderWindow()->RemoveObserver(slow);
}
