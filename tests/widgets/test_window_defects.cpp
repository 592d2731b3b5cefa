// SPDX-License-Identifier: BSD-3-Clause
// The window defects found by driving quatview as a new user (issue: "the
// window as a person drives it"). Each test goes through the real widgets,
// actions and key events, and failed before its fix.
#include "BatchHarness.h"
#include "ExportDialog.h"
#include "GuiTestUtil.h"
#include "MeshInfoDock.h"
#include "RenderView.h"
#include "SceneDock.h"
#include "SceneRenderer.h"
#include "SessionActions.h"
#include "SessionDock.h"
#include "TransformDock.h"
#include "ViewActions.h"
#include "ViewArea.h"
#include "ViewController.h"
#include "math/ViewPreset.h"
#include "vtkQuatviewTrackballStyle.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkCoordinate.h>
#include <vtkImageData.h>
#include <vtkPNGReader.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QInputDialog>
#include <QLineEdit>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QStatusBar>
#include <QTableWidget>
#include <QTextBlock>
#include <QTextEdit>

#include <filesystem>

using namespace qvtest;

namespace {

// File > Open as a user does it: the action, the dialog, a file, OK.
void openThroughTheAction(TestWindow& w, const std::string& file) {
  QSignalSpy loaded(&w.window, &qv::MainWindow::loadFinished);
  w.action("actionOpen")->trigger();
  auto* dialog = w.window.findChild<QFileDialog*>(QStringLiteral("openDialog"));
  ASSERT_TRUE(dialog && dialog->isVisible()) << "File > Open shows a file dialog";
  dialog->selectFile(QString::fromStdString(file));
  static_cast<QDialog*>(dialog)->accept();
  ASSERT_TRUE(loaded.count() > 0 || loaded.wait(10000));
  QTest::qWait(50);
}

void expectAllVisible(TestWindow& w) {
  const auto& scene = w.document.scene();
  QListWidget* list = w.window.sceneDock()->list();
  ASSERT_EQ(list->count(), static_cast<int>(scene.size()));
  for (std::size_t i = 0; i < scene.size(); ++i) {
    EXPECT_TRUE(scene.at(i).visible) << scene.at(i).name;
    EXPECT_EQ(list->item(static_cast<int>(i))->checkState(), Qt::Checked) << scene.at(i).name;
  }
  EXPECT_GT(w.window.activeView()->controller().sceneRenderer().triangleCount(), 0u);
  EXPECT_FALSE(w.window.statusTriangles().startsWith(QLatin1String("0 ")))
      << w.window.statusTriangles().toStdString();
}

void pressInView(qv::RenderView* view, int key) {
  QTest::keyClick(view->vtkWidget(), static_cast<Qt::Key>(key), Qt::NoModifier);
  QTest::qWait(20);
}

} // namespace

TEST(WindowDefects, OpeningASecondAndThirdMeshKeepsEveryObjectVisibleWithOneOpenStepEach) {
  TempDir dir;
  const std::string a = dir.file("a.off"), b = dir.file("b.off"), c = dir.file("c.off");
  writeText(a, cubeOff(0));
  writeText(b, cubeOff(3));
  writeText(c, cubeOff(6));
  TestWindow w;
  openThroughTheAction(w, a);
  openThroughTheAction(w, b);
  expectAllVisible(w);
  openThroughTheAction(w, c);
  expectAllVisible(w);
  QUndoStack* undo = w.document.undoStack();
  ASSERT_EQ(undo->count(), 3) << "one Open step per file, no hides";
  for (int i = 0; i < undo->count(); ++i) {
    EXPECT_TRUE(undo->text(i).startsWith(QLatin1String("Open "))) << undo->text(i).toStdString();
  }
  EXPECT_EQ(undo->text(2).toStdString(), "Open c");
  EXPECT_FALSE(w.window.isWindowModified()) << "opening a file is no unsaved change";
  // The new mesh is the current object.
  EXPECT_EQ(w.window.sceneDock()->currentIndex(), 2);
  // Undo of the Open removes exactly that mesh; redo brings it back, visible.
  w.action("actionUndo")->trigger();
  ASSERT_EQ(w.document.scene().size(), 2u);
  expectAllVisible(w);
  w.action("actionRedo")->trigger();
  ASSERT_EQ(w.document.scene().size(), 3u);
  EXPECT_EQ(w.document.scene().at(2).name, "c");
  expectAllVisible(w);
  // An export replays the session and rebuilds the scene: still all visible.
  w.window.session()->addKeyframeAtCursor();
  w.window.session()->addKeyframeAtCursor();
  ASSERT_TRUE(w.window.sessionActions()->exportReplay(QString::fromStdString(dir.file("frames")),
                                                      false, 2, 64, 48));
  expectAllVisible(w);
  EXPECT_EQ(undo->count(), 3);
}

TEST(WindowDefects, RemoveThenUndoBringsTheObjectBackVisibleAndKeepsTheHistory) {
  TempDir dir;
  const std::string a = dir.file("a.off"), b = dir.file("b.off");
  writeText(a, cubeOff(0));
  writeText(b, cubeOff(3));
  TestWindow w;
  openThroughTheAction(w, a);
  openThroughTheAction(w, b);
  w.window.sceneDock()->setCurrentIndex(0);
  auto buttons = w.window.sceneDock()->findChildren<QPushButton*>();
  QPushButton* remove = nullptr;
  for (QPushButton* p : buttons) {
    if (p->text() == QLatin1String("Remove")) {
      remove = p;
    }
  }
  ASSERT_NE(remove, nullptr);
  QTest::mouseClick(remove, Qt::LeftButton);
  ASSERT_EQ(w.document.scene().size(), 1u);
  QUndoStack* undo = w.document.undoStack();
  EXPECT_EQ(undo->undoText().toStdString(), "Remove a");
  w.action("actionUndo")->trigger();
  ASSERT_EQ(w.document.scene().size(), 2u);
  expectAllVisible(w);
  EXPECT_EQ(w.document.scene().at(0).name, "a");
  // No hides were recorded: the next undo is the second Open, not a stray step.
  EXPECT_EQ(undo->count(), 3);
  EXPECT_EQ(undo->undoText().toStdString(), "Open b");
}

TEST(WindowDefects, IInTheViewGivesTheIsometricViewAndLeavesTheAxes) {
  TestWindow w;
  w.document.addSample();
  qv::RenderView* view = w.window.activeView();
  view->vtkWidget()->setFocus();
  pressInView(view, Qt::Key_I);
  const qv::Quat iso = qv::presetOrientation(qv::ViewPreset::Isometric);
  const qv::Quat q = view->controller().style()->GetCameraState().qRot;
  EXPECT_NEAR(std::abs(glm::dot(q, iso)), 1.0, 1e-12) << "the camera is not isometric";
  EXPECT_TRUE(view->orientationMarkerVisible()) << "i toggled VTK's orientation axes";
  EXPECT_TRUE(w.window.viewActions()->axesAction()->isChecked());
}

TEST(WindowDefects, NoVtkDefaultKeyActsInTheView) {
  TestWindow w;
  w.document.addSample();
  qv::RenderView* view = w.window.activeView();
  view->vtkWidget()->setFocus();
  const qv::CameraState before = view->controller().style()->GetCameraState();
  // Everything VTK's default style and widgets bind that quatview does not:
  // e/q quit, 3 stereo, w/s wireframe/surface, f fly to, u user, j/t, c/a.
  for (int key :
       {Qt::Key_E, Qt::Key_Q, Qt::Key_3, Qt::Key_W, Qt::Key_S, Qt::Key_F, Qt::Key_U, Qt::Key_J,
        Qt::Key_T, Qt::Key_C, Qt::Key_A, Qt::Key_L, Qt::Key_Plus, Qt::Key_Minus}) {
    pressInView(view, key);
    ASSERT_TRUE(w.window.isVisible()) << "a key closed the window: " << key;
    EXPECT_EQ(view->controller().style()->GetCameraState(), before) << "key " << key;
    EXPECT_TRUE(view->orientationMarkerVisible()) << "key " << key;
    EXPECT_FALSE(view->renderWindow()->GetStereoRender()) << "key " << key;
  }
}

TEST(WindowDefects, CheckableActionsFollowTheStateHoweverItChanged) {
  TestWindow w;
  w.document.addSample();
  qv::RenderView* view = w.window.activeView();
  view->vtkWidget()->setFocus();
  QAction* parallel = w.window.viewActions()->parallelAction();
  EXPECT_FALSE(parallel->isChecked());
  pressInView(view, Qt::Key_O);
  EXPECT_TRUE(view->controller().style()->GetCameraState().parallel);
  EXPECT_TRUE(parallel->isChecked()) << "o set parallel projection; the menu does not say so";
  pressInView(view, Qt::Key_O);
  EXPECT_FALSE(parallel->isChecked());
  // And the action still drives the view.
  parallel->trigger();
  EXPECT_TRUE(view->controller().style()->GetCameraState().parallel);

  // Session > Cycle shows the mode, whether set from the menu or the dock.
  qv::SessionActions* sa = w.window.sessionActions();
  ASSERT_NE(sa->cycleAction(qv::CycleMode::Once), nullptr);
  EXPECT_TRUE(sa->cycleAction(qv::CycleMode::Once)->isChecked());
  sa->cycleAction(qv::CycleMode::PingPong)->trigger();
  EXPECT_TRUE(sa->cycleAction(qv::CycleMode::PingPong)->isChecked());
  EXPECT_FALSE(sa->cycleAction(qv::CycleMode::Once)->isChecked());
  auto* cycleBox = w.window.sessionDock()->findChild<QComboBox*>();
  ASSERT_NE(cycleBox, nullptr);
  EXPECT_EQ(cycleBox->currentIndex(), 2);
  w.window.session()->setCycle(qv::CycleMode::Repeat);
  EXPECT_TRUE(sa->cycleAction(qv::CycleMode::Repeat)->isChecked());

  // Record: the dock's button and Session > Record Camera are one state.
  QAction* record = w.action("actionRecord");
  QTest::mouseClick(w.window.sessionDock()->recordButton(), Qt::LeftButton);
  EXPECT_TRUE(w.window.session()->recording());
  EXPECT_TRUE(record->isChecked());
  record->trigger();
  EXPECT_FALSE(w.window.session()->recording());
  EXPECT_FALSE(w.window.sessionDock()->recordButton()->isChecked());

  // Layout: the ticked item is the layout shown.
  w.window.viewActions()->layoutAction(3)->trigger();
  EXPECT_TRUE(w.window.viewActions()->layoutAction(3)->isChecked());
  EXPECT_FALSE(w.window.viewActions()->layoutAction(0)->isChecked());
}

TEST(WindowDefects, SingleKeysReachTheViewUnderThePointerAfterADockButtonClick) {
  TestWindow w;
  w.document.addSample();
  qv::RenderView* view = w.window.activeView();
  // A click on a dock button takes the keyboard focus away from the view.
  QPushButton* stop = nullptr;
  for (QPushButton* p : w.window.sessionDock()->findChildren<QPushButton*>()) {
    if (p->text() == QLatin1String("Stop")) {
      stop = p;
    }
  }
  ASSERT_NE(stop, nullptr);
  QApplication::setActiveWindow(&w.window); // no window manager gives it the focus
  QTest::mouseClick(stop, Qt::LeftButton);
  stop->setFocus();
  ASSERT_EQ(QApplication::focusWidget(), stop);
  QCursor::setPos(view->vtkWidget()->mapToGlobal(view->vtkWidget()->rect().center()));
  ASSERT_TRUE(waitFor([&] {
    return view->vtkWidget()->rect().contains(view->vtkWidget()->mapFromGlobal(QCursor::pos()));
  }));
  QTest::keyClick(QApplication::focusWidget(), Qt::Key_K);
  EXPECT_EQ(w.window.session()->session().keyframes.size(), 1u)
      << "K over the view was lost because a dock button had the focus";
  EXPECT_TRUE(view->hasKeyboardFocus()) << "the view under the pointer takes the keyboard";
  EXPECT_TRUE(view->styleSheet().contains(QLatin1String("#3d8ee6"))) << "and shows it";

  // Typing into a text field is not taken away, even with the pointer over
  // the view: a rename in the Scene dock keeps its letters.
  QListWidget* list = w.window.sceneDock()->list();
  list->editItem(list->item(0));
  QTest::qWait(50);
  QWidget* editor = QApplication::focusWidget();
  ASSERT_TRUE(qobject_cast<QLineEdit*>(editor)) << "no rename editor";
  QTest::keyClick(editor, Qt::Key_K);
  EXPECT_EQ(w.window.session()->session().keyframes.size(), 1u);
  QTest::keyClick(editor, Qt::Key_Escape);

  // Ctrl+ keys stay the window's shortcuts.
  stop->setFocus();
  w.document.setVisible(0, false);
  QTest::keyClick(QApplication::focusWidget(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_TRUE(w.document.scene().at(0).visible) << "Ctrl+Z was swallowed by the view";
}

TEST(WindowDefects, TheTimelineReadoutStaysWithinTheSessionWhileLoopingAndAfterK) {
  TestWindow w;
  w.document.addSample();
  qv::SessionController* s = w.window.session();
  qv::SessionDock* dock = w.window.sessionDock();
  for (int i = 0; i < 3; ++i) {
    s->addKeyframeAtCursor();
    auto* style = w.window.activeView()->controller().style();
    qv::CameraState st = style->GetCameraState();
    st.qRot = st.qRot * glm::angleAxis(0.5, glm::dvec3(0, 1, 0));
    style->SetCameraState(st);
  }
  ASSERT_DOUBLE_EQ(s->duration(), 2.0);
  EXPECT_EQ(dock->timeText().toStdString(), "2.00 / 2.00 s") << "the cursor read past the end";
  auto* scrub = dock->findChild<QSlider*>();
  ASSERT_NE(scrub, nullptr);
  EXPECT_EQ(scrub->value(), scrub->maximum());
  // Play after K starts from the beginning, in Repeat too (not where the
  // parked cursor would wrap to).
  s->setCycle(qv::CycleMode::Repeat);
  s->play();
  EXPECT_LT(s->shownTime(), 0.5) << dock->timeText().toStdString();
  s->stop();
  for (qv::CycleMode mode : {qv::CycleMode::Repeat, qv::CycleMode::PingPong}) {
    s->setCycle(mode);
    s->stop();
    s->setSpeed(10.0);
    s->play();
    ASSERT_TRUE(waitFor([&] { return s->time() > 5.0; }, 5000)) << "playback did not loop";
    const double shown = dock->timeText().section(QLatin1Char(' '), 0, 0).toDouble();
    EXPECT_GE(shown, 0.0);
    EXPECT_LE(shown, 2.0) << dock->timeText().toStdString();
    s->pause();
    EXPECT_LE(s->time(), 2.0) << "the cursor stays where the picture is";
  }
}

TEST(WindowDefects, CancellingTheExportFileDialogAsksNothingMore) {
  for (const char* name : {"actionExportFrames", "actionExportVideo"}) {
    TestWindow w;
    w.document.addSample();
    w.window.session()->addKeyframeAtCursor();
    bool asked = false;
    whenDialog<QFileDialog>([](QFileDialog* d) { d->reject(); });
    // Anything asked after the cancel is answered (so the test ends) and noted.
    QTimer watch;
    QObject::connect(&watch, &QTimer::timeout, [&] {
      if (auto* d = visibleDialog<qv::ExportDialog>()) {
        asked = true;
        d->reject();
      }
      if (auto* d = visibleDialog<QInputDialog>()) {
        asked = true;
        d->reject();
      }
    });
    watch.start(50);
    w.action(name)->trigger();
    QTest::qWait(600);
    EXPECT_FALSE(asked) << name << ": cancelled, yet it asked for frames per second";
  }
}

TEST(WindowDefects, ExportFramesWritesEvenSizesAndSaysWhereItWroteWhat) {
  TempDir dir;
  const std::string out = dir.file("frames");
  std::filesystem::create_directories(out);
  TestWindow w(999, 701); // a view of odd width
  w.document.addSample();
  w.window.session()->addKeyframeAtCursor();
  w.window.session()->addKeyframeAtCursor();
  int offeredWidth = -1, offeredHeight = -1;
  whenDialog<QFileDialog>([out](QFileDialog* d) {
    d->setDirectory(QString::fromStdString(out)); // the folder shown is the one chosen
    static_cast<QDialog*>(d)->accept();
  });
  QTimer watch;
  QObject::connect(&watch, &QTimer::timeout, [&] {
    if (auto* d = visibleDialog<qv::ExportDialog>()) {
      offeredWidth = d->imageWidth();
      offeredHeight = d->imageHeight();
      d->findChild<QDoubleSpinBox*>(QStringLiteral("fps"))->setValue(4);
      d->accept();
    }
  });
  watch.start(50);
  w.action("actionExportFrames")->trigger();
  watch.stop();
  ASSERT_GT(offeredWidth, 0) << "no size was offered";
  EXPECT_EQ(offeredWidth % 2, 0);
  EXPECT_EQ(offeredHeight % 2, 0);
  const int* viewSize = w.window.activeView()->renderWindow()->GetSize();
  EXPECT_EQ(offeredWidth, viewSize[0] - viewSize[0] % 2);
  const std::string first = out + "/frame_00000.png";
  ASSERT_TRUE(std::filesystem::exists(first))
      << w.window.statusBar()->currentMessage().toStdString();
  vtkNew<vtkPNGReader> png;
  png->SetFileName(first.c_str());
  png->Update();
  EXPECT_EQ(png->GetOutput()->GetDimensions()[0], offeredWidth);
  EXPECT_EQ(png->GetOutput()->GetDimensions()[0] % 2, 0);
  // The whole message (the status bar shows it shortened when it is long).
  const QString said = w.window.statusBar()->toolTip().isEmpty()
                           ? w.window.statusBar()->currentMessage()
                           : w.window.statusBar()->toolTip();
  EXPECT_TRUE(said.contains(QString::fromStdString(out))) << said.toStdString();
  EXPECT_TRUE(said.contains(QLatin1String("5 frames"))) << said.toStdString(); // 1 s at 4 fps
}

TEST(WindowDefects, TheHelpOverlayIsClearOfTheOrientationAxes) {
  TestWindow w;
  w.document.addSample();
  qv::RenderView* view = w.window.activeView();
  view->setHelpVisible(true);
  view->render();
  vtkTextActor* help = view->helpActor();
  double box[4];
  help->GetBoundingBox(view->renderer(), box); // x0 x1 y0 y1 about its anchor
  const int* anchor = help->GetPositionCoordinate()->GetComputedDisplayValue(view->renderer());
  for (int k = 0; k < 4; ++k) {
    box[k] += anchor[k / 2]; // display pixels
  }
  const int* size = view->renderer()->GetSize();
  // The axes take the lower-left 16% x 22% of the view.
  const bool overlaps = box[0] < 0.16 * size[0] && box[2] < 0.22 * size[1];
  EXPECT_FALSE(overlaps) << "help text x " << box[0] << ".." << box[1] << " y " << box[2] << ".."
                         << box[3] << " in " << size[0] << "x" << size[1];
  EXPECT_LE(box[3], size[1]) << "the help runs off the top";
}

TEST(WindowDefects, OpenRecentListsOnlyFilesThatOpened) {
  QSettings().clear();
  TempDir dir;
  const std::string good = dir.file("good.off"), bad = dir.file("bad.off");
  writeText(good, cubeOff(0));
  writeText(bad, "OFF\n1000000000 1000000000 0\n0 0 0\n");
  TestWindow w;
  QString shown;
  closeNextDialog(&shown);
  QSignalSpy loaded(&w.window, &qv::MainWindow::loadFinished);
  w.window.openFiles({QString::fromStdString(good), QString::fromStdString(bad)});
  ASSERT_TRUE(loaded.count() > 0 || loaded.wait(10000));
  QTest::qWait(300);
  const QStringList recent = QSettings().value("recentFiles").toStringList();
  EXPECT_TRUE(recent.contains(QString::fromStdString(good)));
  EXPECT_FALSE(recent.contains(QString::fromStdString(bad))) << "a file that failed is listed";
  EXPECT_FALSE(w.window.openFilesNow({QString::fromStdString(bad)}).isEmpty());
  EXPECT_FALSE(
      QSettings().value("recentFiles").toStringList().contains(QString::fromStdString(bad)));
  // And the Open dialog starts in that folder, not the working directory.
  w.action("actionOpen")->trigger();
  auto* dialog = w.window.findChild<QFileDialog*>(QStringLiteral("openDialog"));
  ASSERT_NE(dialog, nullptr);
  EXPECT_EQ(dialog->directory().absolutePath().toStdString(),
            std::filesystem::path(good).parent_path().string());
  dialog->reject();
  QSettings().clear();
}

TEST(WindowDefects, ANewMeshIsFramedWhileTheCameraHasNotMoved) {
  TempDir dir;
  const std::string far = dir.file("far.off"), other = dir.file("other.off");
  writeText(far, cubeOff(40.0, 10.0)); // far from the sample and larger
  writeText(other, cubeOff(-80.0, 5.0));
  TestWindow w;
  w.document.addSample();
  qv::RenderView* view = w.window.activeView();
  ASSERT_TRUE(w.window.openFilesNow({QString::fromStdString(far)}).isEmpty());
  // Every corner of every object is in front of the eye and inside the view.
  vtkRenderer* ren = view->renderer();
  const int* size = ren->GetSize();
  const qv::Bounds all = w.document.scene().visibleBounds();
  for (int c = 0; c < 8; ++c) {
    const qv::Vec3 p((c & 1) ? all.max.x : all.min.x, (c & 2) ? all.max.y : all.min.y,
                     (c & 4) ? all.max.z : all.min.z);
    ren->SetWorldPoint(p.x, p.y, p.z, 1.0);
    ren->WorldToDisplay();
    const double* d = ren->GetDisplayPoint();
    EXPECT_TRUE(d[0] >= 0 && d[0] <= size[0] && d[1] >= 0 && d[1] <= size[1] && d[2] > 0 &&
                d[2] < 1)
        << "corner " << c << " is off screen at " << d[0] << ", " << d[1] << ", " << d[2];
  }
  // Once the user has moved the camera, opening leaves it where it is.
  auto* style = view->controller().style();
  qv::CameraState moved = style->GetCameraState();
  moved.qRot = moved.qRot * glm::angleAxis(0.3, glm::dvec3(1, 0, 0));
  style->SetCameraState(moved);
  ASSERT_TRUE(w.window.openFilesNow({QString::fromStdString(other)}).isEmpty());
  EXPECT_EQ(style->GetCameraState(), moved);
}

TEST(WindowDefects, UndoTextsNameTheObject) {
  TestWindow w;
  w.document.addSample();
  w.document.setColor(0, qv::Vec3(1, 0, 0));
  EXPECT_EQ(w.document.undoStack()->undoText().toStdString(), "Colour trefoil");
  w.document.setVisible(0, false);
  EXPECT_EQ(w.document.undoStack()->undoText().toStdString(), "Hide trefoil");
  w.document.rename(0, QStringLiteral("knot"));
  EXPECT_EQ(w.document.undoStack()->undoText().toStdString(), "Rename trefoil to knot");
  w.document.resetTransform(0);
  EXPECT_EQ(w.document.undoStack()->undoText().toStdString(), "Reset Transform of knot");
  qv::ShearScale v;
  v.shear[0] = 0.5;
  w.window.sceneDock()->setCurrentIndex(0);
  w.window.transformDock()->setValues(v);
  w.window.transformDock()->apply();
  EXPECT_EQ(w.document.undoStack()->undoText().toStdString(), "Apply Shear/Scale to knot");
}

TEST(WindowDefects, TheViewGetsMostOfTheDefaultWindow) {
  QSettings().clear(); // the default layout, not a saved one
  TestWindow w(1280, 860);
  w.document.addSample();
  QTest::qWait(300);
  const QWidget* view = w.window.viewArea();
  const double share =
      static_cast<double>(view->width() * view->height()) / (w.window.width() * w.window.height());
  EXPECT_GE(share, 0.60) << "the 3-D view has " << view->width() << "x" << view->height();
  // Mesh info keeps its columns: a long line wraps under its value (a
  // hanging indent), not into the label column nor behind a scroll bar.
  QTextEdit* info = w.window.meshInfoDock()->textWidget();
  EXPECT_EQ(info->lineWrapMode(), QTextEdit::WidgetWidth);
  EXPECT_EQ(info->horizontalScrollBarPolicy(), Qt::ScrollBarAlwaysOff);
  const QTextBlockFormat block = info->document()->firstBlock().blockFormat();
  EXPECT_GT(block.leftMargin(), 0.0);
  EXPECT_EQ(block.textIndent(), -block.leftMargin());
  // The transform sliders are wide enough to use and fine near 0 / 1.
  w.window.transformDock()->show();
  w.window.transformDock()->raise();
  QTest::qWait(200);
  EXPECT_GE(w.window.transformDock()->shearSlider(0)->width(), 200);
  using Curve = qv::TransformDock::Curve;
  const int px = w.window.transformDock()->shearSlider(0)->width();
  const int perPixel = 1000 / px + 1;
  // One pixel near the rest value moves a shear by less than 0.02 and a
  // scale by less than 3 % (a linear slider of this width: 0.025 and 4 %).
  EXPECT_LT(qv::TransformDock::sliderValue(Curve::SignedSquare, 500 + perPixel, -3, 3), 0.02);
  const int one = qv::TransformDock::sliderPosition(Curve::Log, 1.0, 0.05, 10.0);
  EXPECT_LT(qv::TransformDock::sliderValue(Curve::Log, one + perPixel, 0.05, 10.0), 1.03);
  for (double v : {0.05, 0.3, 1.0, 2.5, 10.0}) {
    EXPECT_NEAR(
        qv::TransformDock::sliderValue(
            Curve::Log, qv::TransformDock::sliderPosition(Curve::Log, v, 0.05, 10.0), 0.05, 10.0),
        v, 0.01 * v);
  }
  for (double v : {-3.0, -1.0, 0.0, 0.25, 3.0}) {
    EXPECT_NEAR(qv::TransformDock::sliderValue(
                    Curve::SignedSquare,
                    qv::TransformDock::sliderPosition(Curve::SignedSquare, v, -3, 3), -3, 3),
                v, 0.02);
  }
  QSettings().clear();
}
