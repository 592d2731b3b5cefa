// SPDX-License-Identifier: BSD-3-Clause
// GUI tests: the real main window, driven with QTest under Xvfb.
#include "BatchHarness.h"
#include "GuiTestUtil.h"
#include "ImageCompare.h"
#include "MainWindow.h"
#include "MeshInfoDock.h"
#include "ObjectMode.h"
#include "RenderView.h"
#include "SceneDock.h"
#include "SceneDocument.h"
#include "SceneRenderer.h"
#include "TransformDock.h"
#include "ViewActions.h"
#include "ViewArea.h"
#include "ViewController.h"
#include "batch/EventLog.h"
#include "math/Transforms.h"
#include "vtkQuatviewTrackballStyle.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <QAction>
#include <QApplication>
#include <QFileDialog>
#include <QImage>
#include <QListWidget>
#include <QMainWindow>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTest>
#include <QTimer>
#include <QUndoStack>
#include <QUrl>

#include <filesystem>
#include <gtest/gtest.h>
#include <unistd.h>

using namespace qvtest;

namespace {

using Window = TestWindow; // 1000 x 700, shown

std::vector<unsigned char> pixels(qv::RenderView* view) {
  view->render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(view->renderWindow());
  grab->ReadFrontBufferOff();
  grab->Update();
  auto* data = vtkUnsignedCharArray::SafeDownCast(grab->GetOutput()->GetPointData()->GetScalars());
  return std::vector<unsigned char>(data->GetPointer(0),
                                    data->GetPointer(0) + data->GetNumberOfValues());
}

void play(qv::RenderView* view, const EventLogBuilder& log) {
  const auto events = qv::parseEventLog(log.text(), "test");
  for (const auto& e : events) {
    vtkRenderWindowInteractor* i = view->renderWindow()->GetInteractor();
    i->SetEventInformation(e.x, e.y, e.control(), e.shift(), static_cast<char>(e.keyCode),
                           e.repeatCount, e.keySym == "0" ? nullptr : e.keySym.c_str());
    i->InvokeEvent(vtkCommand::GetEventIdFromString(e.name.c_str()), nullptr);
  }
}
} // namespace

TEST(MainWindow, ActionsExistWithStandardShortcuts) {
  Window w;
  auto shortcut = [&](const char* name) {
    QAction* a = w.window.action(QString::fromLatin1(name));
    EXPECT_NE(a, nullptr) << name;
    return a ? a->shortcuts() : QList<QKeySequence>();
  };
  EXPECT_TRUE(shortcut("actionOpen").contains(QKeySequence(QKeySequence::Open)));
  EXPECT_TRUE(shortcut("actionQuit").contains(QKeySequence(QKeySequence::Quit)));
  EXPECT_TRUE(shortcut("actionUndo").contains(QKeySequence(Qt::CTRL | Qt::Key_Z)));
  EXPECT_TRUE(shortcut("actionRedo").contains(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)));
  EXPECT_FALSE(shortcut("actionSaveMeshAs").isEmpty());
  EXPECT_FALSE(shortcut("actionScreenshot").isEmpty());
  EXPECT_TRUE(shortcut("actionShortcuts").contains(QKeySequence(QKeySequence::HelpContents)));
  for (const char* name : {"actionResetView", "actionSpin", "actionLinkCameras", "actionPick",
                           "actionResetTransform", "actionAbout"}) {
    EXPECT_NE(w.window.action(QString::fromLatin1(name)), nullptr) << name;
  }
}

TEST(MainWindow, OpenThroughTheActionAddsAnObjectAndUpdatesTheDocks) {
  TempDir dir;
  const std::string cube = dir.file("cube.off");
  writeText(cube, cubeOff(0));
  Window w;
  QSignalSpy loaded(&w.window, &qv::MainWindow::loadFinished);
  w.window.action(QStringLiteral("actionOpen"))->trigger();
  auto* dialog = w.window.findChild<QFileDialog*>(QStringLiteral("openDialog"));
  const bool dialogShown = dialog && dialog->isVisible();
  ASSERT_TRUE(dialogShown) << "File > Open shows a file dialog";
  dialog->selectFile(QString::fromStdString(cube));
  static_cast<QDialog*>(dialog)->accept();
  ASSERT_TRUE(loaded.count() > 0 || loaded.wait(10000));
  EXPECT_TRUE(dialogShown) << "File > Open shows a file dialog";
  ASSERT_EQ(w.document.scene().size(), 1u);
  EXPECT_EQ(w.document.scene().at(0).name, "cube");
  EXPECT_EQ(w.window.sceneDock()->list()->count(), 1);
  EXPECT_EQ(w.window.sceneDock()->list()->item(0)->text(), "cube");
  EXPECT_TRUE(w.window.meshInfoDock()->text().contains("Vertices    8"))
      << w.window.meshInfoDock()->text().toStdString();
  EXPECT_TRUE(w.window.meshInfoDock()->text().contains("Volume      1"))
      << w.window.meshInfoDock()->text().toStdString();
}

TEST(MainWindow, DragAndDropOpensMeshes) {
  TempDir dir;
  const std::string a = dir.file("a.off"), b = dir.file("b.off");
  writeText(a, cubeOff(0));
  writeText(b, cubeOff(3));
  Window w;
  auto* mime = new QMimeData;
  mime->setUrls({QUrl::fromLocalFile(QString::fromStdString(a)),
                 QUrl::fromLocalFile(QString::fromStdString(b))});
  QDragEnterEvent enter(QPoint(50, 50), Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&w.window, &enter);
  EXPECT_TRUE(enter.isAccepted());
  QSignalSpy loaded(&w.window, &qv::MainWindow::loadFinished);
  QDropEvent drop(QPointF(50, 50), Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&w.window, &drop);
  ASSERT_TRUE(loaded.count() > 0 || loaded.wait(10000));
  EXPECT_EQ(w.document.scene().size(), 2u);
  delete mime;
}

TEST(MainWindow, ABadFileShowsAnErrorAndLeavesTheSceneAsItWas) {
  TempDir dir;
  const std::string good = dir.file("good.off"), bad = dir.file("bad.off");
  writeText(good, cubeOff(0));
  writeText(bad, "OFF\n1000000000 1000000000 0\n0 0 0\n");
  Window w;
  ASSERT_TRUE(w.window.openFilesNow({QString::fromStdString(good)}).isEmpty());
  const qv::Mat4 before = w.document.scene().at(0).matrix;
  QString shown;
  closeNextDialog(&shown);
  QSignalSpy loaded(&w.window, &qv::MainWindow::loadFinished);
  w.window.openFiles({QString::fromStdString(bad)});
  ASSERT_TRUE(loaded.count() > 0 || loaded.wait(10000));
  QTest::qWait(400);
  EXPECT_TRUE(shown.contains("bad.off")) << shown.toStdString();
  EXPECT_EQ(w.document.scene().size(), 1u);
  EXPECT_EQ(w.document.scene().at(0).matrix, before);
}

TEST(MainWindow, LinkedCamerasShowTheSameImage) {
  Window w;
  w.document.addSample();
  w.window.viewActions()->linkAction()->setChecked(true);
  w.window.viewActions()->layoutAction(1)->trigger(); // two side by side
  ASSERT_EQ(w.window.viewArea()->viewCount(), 2);
  QTest::qWait(200);
  qv::RenderView* left = w.window.viewArea()->view(0);
  qv::RenderView* right = w.window.viewArea()->view(1);
  // Two columns of an odd width differ by a pixel; make them equal.
  for (int k = 0; k < 3 && left->vtkWidget()->width() != right->vtkWidget()->width(); ++k) {
    w.window.resize(w.window.width() + 1, w.window.height());
    QTest::qWait(100);
  }
  EventLogBuilder drag;
  drag.drag("Left", 150, 150, 250, 190, 5);
  play(left, drag);
  EXPECT_EQ(left->controller().style()->GetCameraState(),
            right->controller().style()->GetCameraState());
  const int* ls = left->renderWindow()->GetSize();
  const int* rs = right->renderWindow()->GetSize();
  ASSERT_EQ(ls[0], rs[0]);
  ASSERT_EQ(ls[1], rs[1]);
  EXPECT_TRUE(pixels(left) == pixels(right)) << "linked views render different images";

  w.window.viewActions()->linkAction()->setChecked(false);
  play(left, drag);
  EXPECT_NE(left->controller().style()->GetCameraState(),
            right->controller().style()->GetCameraState());
  EXPECT_FALSE(pixels(left) == pixels(right));
}

TEST(MainWindow, ObjectModeStatusAndUndoRestoreTheMatrixExactly) {
  Window w;
  w.document.addSample();
  QTest::qWait(100);
  qv::RenderView* view = w.window.activeView();
  // A pixel on the knot: where one of its vertices on the tube's outside
  // lands on screen (found with VTK's own world-to-display transform).
  vtkRenderer* ren = view->renderer();
  const auto& mesh = *w.document.scene().at(0).mesh;
  int px = 0, py = 0;
  double nearest = 1e300;
  for (int k = 0; k < 24; ++k) {
    const auto p = mesh.point(qv::PolyMesh::VertexHandle(k));
    ren->SetWorldPoint(p[0], p[1], p[2], 1.0);
    ren->WorldToDisplay();
    const double* d = ren->GetDisplayPoint();
    if (d[2] < nearest) { // the vertex nearest the eye is not hidden
      nearest = d[2];
      px = static_cast<int>(d[0]);
      py = static_cast<int>(d[1]);
    }
  }
  EventLogBuilder pick;
  pick.key('p', px, py);
  play(view, pick);
  ASSERT_TRUE(view->controller().objectMode().active()) << "P over the knot selects it";
  EXPECT_EQ(w.window.statusMode().toStdString(), "Object: trefoil");
  const qv::Mat4 before = w.document.scene().at(0).matrix;
  const qv::CameraState camera = view->controller().style()->GetCameraState();
  EventLogBuilder drag;
  drag.drag("Left", px, py, px + 80, py - 30, 6);
  play(view, drag);
  const qv::Mat4 after = w.document.scene().at(0).matrix;
  EXPECT_GT(qv::maxAbsDifference(before, after), 1e-3);
  EXPECT_EQ(view->controller().style()->GetCameraState(), camera); // frozen
  EXPECT_EQ(w.document.undoStack()->count(), 1);
  EXPECT_EQ(w.document.undoStack()->undoText().toStdString(), "Move trefoil");
  w.window.action(QStringLiteral("actionUndo"))->trigger();
  EXPECT_EQ(w.document.scene().at(0).matrix, before);
  w.window.action(QStringLiteral("actionRedo"))->trigger();
  EXPECT_EQ(w.document.scene().at(0).matrix, after);
  w.window.action(QStringLiteral("actionResetTransform"))->trigger();
  EXPECT_EQ(w.document.scene().at(0).matrix, qv::Mat4(1.0));
  EventLogBuilder esc;
  esc.event("KeyPressEvent", px, py, 0, 27, "Escape");
  play(view, esc);
  EXPECT_FALSE(view->controller().objectMode().active());
  EXPECT_EQ(w.window.statusMode().toStdString(), "Camera");
}

TEST(MainWindow, ShearPreviewTouchesNoVertexAndApplyBakesUndoably) {
  TempDir dir;
  const std::string cube = dir.file("cube.off");
  writeText(cube, cubeOff(0));
  Window w;
  ASSERT_TRUE(w.window.openFilesNow({QString::fromStdString(cube)}).isEmpty());
  w.window.sceneDock()->setCurrentIndex(0);
  const auto pointsBefore = w.document.scene().at(0).mesh->point(qv::PolyMesh::VertexHandle(7));
  qv::ShearScale v;
  v.shear[0] = 0.5; // xy
  w.window.transformDock()->setValues(v);
  EXPECT_EQ(w.document.scene().at(0).mesh->point(qv::PolyMesh::VertexHandle(7)), pointsBefore);
  EXPECT_NE(w.document.scene().at(0).preview, qv::Mat4(1.0));
  w.window.transformDock()->apply();
  const auto baked = w.document.scene().at(0).mesh->point(qv::PolyMesh::VertexHandle(7));
  // x += 0.5 (y - 0.5): the shear is about the cube's centre, so it stays in place.
  EXPECT_NEAR(baked[0], pointsBefore[0] + 0.5 * (pointsBefore[1] - 0.5), 1e-6);
  EXPECT_EQ(w.document.scene().at(0).preview, qv::Mat4(1.0));
  w.window.action(QStringLiteral("actionUndo"))->trigger();
  const auto undone = w.document.scene().at(0).mesh->point(qv::PolyMesh::VertexHandle(7));
  EXPECT_NEAR(undone[0], pointsBefore[0], 1e-6);
  w.window.action(QStringLiteral("actionRedo"))->trigger();
  w.window.transformDock()->reset();
  const auto reset = w.document.scene().at(0).mesh->point(qv::PolyMesh::VertexHandle(7));
  EXPECT_NEAR(reset[0], pointsBefore[0], 1e-6);
}

TEST(MainWindow, SettingsPersistAcrossARestart) {
  QSettings().clear();
  {
    Window w;
    w.window.viewActions()->spinAction()->setChecked(false);
    w.window.viewActions()->linkAction()->setChecked(false);
    w.window.viewActions()->gridAction()->setChecked(true);
    w.window.viewActions()->lodAction()->setChecked(false);
    w.window.viewActions()->setBackground(QStringLiteral("#ffffff"));
  } // closing writes the settings
  Window again;
  EXPECT_FALSE(again.window.viewActions()->spinAction()->isChecked());
  EXPECT_FALSE(again.window.viewActions()->linkAction()->isChecked());
  EXPECT_TRUE(again.window.viewActions()->gridAction()->isChecked());
  EXPECT_FALSE(again.window.viewActions()->lodAction()->isChecked());
  EXPECT_EQ(again.window.viewActions()->background(), QStringLiteral("#ffffff"));
  qv::ViewController& view = again.window.activeView()->controller();
  EXPECT_EQ(view.sceneRenderer().lodThreshold(), 0);
  EXPECT_TRUE(view.sceneRenderer().gridVisible());
  const double* bg = view.renderer()->GetBackground();
  EXPECT_EQ(bg[0] + bg[1] + bg[2], 3.0) << "the white background is not applied";
  EXPECT_FALSE(view.renderer()->GetGradientBackground());
  QSettings().clear();
}

TEST(MainWindow, RecentFilesAreRemembered) {
  QSettings().clear();
  TempDir dir;
  const std::string cube = dir.file("recent.off");
  writeText(cube, cubeOff(0));
  {
    Window w;
    w.window.openFilesNow({QString::fromStdString(cube)});
  }
  EXPECT_TRUE(
      QSettings().value("recentFiles").toStringList().contains(QString::fromStdString(cube)));
  QSettings().clear();
}

// The whole window as a person sees it (QWidget::grab includes the render
// views' OpenGL content), against baselines in tests/baselines with the same
// threshold as the render tests; a failing run keeps its image under
// build/tests/failed/ and prints the path (ImageCompare.h).
namespace {
// The status bar is left out: it shows the last frame's time, which no two
// runs share.
::testing::AssertionResult windowMatches(QMainWindow& window, const std::string& name,
                                         const std::string& keepAs = "") {
  QApplication::processEvents();
  QTest::qWait(300); // docks laid out, views rendered
  const std::string png = (std::filesystem::temp_directory_path() /
                           ("quatview-" + std::to_string(::getpid()) + "-" + name + ".png"))
                              .string();
  const QRect above(0, 0, window.width(), window.statusBar()->y());
  if (!window.grab(above)
           .toImage()
           .convertToFormat(QImage::Format_RGB888)
           .save(QString::fromStdString(png))) {
    return ::testing::AssertionFailure() << "cannot write " << png;
  }
  auto result = qvtest::matchesBaseline(png, name, 15.0, keepAs);
  std::filesystem::remove(png);
  return result;
}
} // namespace

TEST(MainWindow, WholeWindowScreenshotsMatchTheirBaselines) {
  Window w;
  w.document.addSample();
  EXPECT_TRUE(windowMatches(w.window, "window_sample"));

  // Four views, the ground grid, the sample turned in the active view (no
  // spin after the release: the image must not depend on timing).
  w.window.viewActions()->spinAction()->setChecked(false);
  w.window.viewActions()->linkAction()->setChecked(false);
  w.window.viewActions()->layoutAction(3)->trigger();
  ASSERT_EQ(w.window.viewArea()->viewCount(), 4);
  w.window.viewActions()->gridAction()->setChecked(true);
  EventLogBuilder drag;
  drag.drag("Left", 120, 100, 170, 130, 5);
  play(w.window.viewArea()->view(0), drag);
  EXPECT_TRUE(windowMatches(w.window, "window_quad_grid"));

  // And the comparison can fail: one view is not the same window.
  w.window.viewActions()->layoutAction(0)->trigger();
  if (!std::getenv("QUATVIEW_UPDATE_BASELINES")) {
    EXPECT_FALSE(windowMatches(w.window, "window_quad_grid", "window_single_vs_quad"));
  }
}
