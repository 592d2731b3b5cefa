// SPDX-License-Identifier: BSD-3-Clause
// GUI tests of camera sessions in the window: K in the view, the session dock,
// save and reopen, copy/paste of views, export with progress.
#include "BatchHarness.h"
#include "GuiTestUtil.h"
#include "InspectionActions.h"
#include "InspectionEdits.h"
#include "MainWindow.h"
#include "MeasurementActors.h"
#include "ObjectMode.h"
#include "ParaViewActions.h"
#include "RenderView.h"
#include "SceneDocument.h"
#include "SceneRenderer.h"
#include "SectionPlaneOutline.h"
#include "SessionActions.h"
#include "SessionController.h"
#include "SessionDock.h"
#include "ViewArea.h"
#include "ViewController.h"
#include "math/Quaternion.h"
#include "math/Transforms.h"
#include "vtkQuatviewTrackballStyle.h"

#include <vtkCommand.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>

#include <QApplication>
#include <QClipboard>
#include <QMessageBox>
#include <QTableWidget>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include <gtest/gtest.h>

using namespace qvtest;

namespace {
// [0, 1]^3, faces outwards.
constexpr const char* kUnitBoxOff =
    "OFF\n8 6 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n"
    "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";

struct SessionWindow : TestWindow {
  SessionWindow() : TestWindow(900, 700) { document.addSample(); }
  void press(char c) {
    vtkRenderWindowInteractor* i = window.activeView()->renderWindow()->GetInteractor();
    const char sym[2] = {c, 0};
    i->SetEventInformation(100, 100, 0, 0, c, 0, sym);
    i->InvokeEvent(vtkCommand::KeyPressEvent, nullptr);
    i->InvokeEvent(vtkCommand::CharEvent, nullptr);
  }
  void turn(double angle) {
    auto* style = window.activeView()->controller().style();
    qv::CameraState s = style->GetCameraState();
    s.qRot = s.qRot * glm::angleAxis(angle, glm::dvec3(0, 1, 0));
    style->SetCameraState(s);
  }
};
} // namespace

TEST(SessionWindow, KInTheViewBuildsAThreeKeyframeOrbitShownInTheDock) {
  SessionWindow w;
  w.press('k');
  w.turn(2.0);
  w.press('k');
  w.turn(2.0);
  w.press('k');
  const qv::Session& s = w.window.session()->session();
  ASSERT_EQ(s.keyframes.size(), 3u);
  EXPECT_EQ(s.keyframes[2].time, 2.0);
  EXPECT_EQ(w.window.sessionDock()->table()->rowCount(), 3);
  EXPECT_TRUE(w.window.session()->modified());
  // Scrubbing to a key frame shows it.
  w.window.session()->seek(1.0);
  EXPECT_LT(qv::rotationDistance(w.window.activeView()->controller().style()->GetCameraState().qRot,
                                 s.keyframes[1].camera.qRot),
            1e-9);
}

TEST(SessionWindow, PlaybackIsDrivenByTheClockAndLoops) {
  SessionWindow w;
  w.press('k');
  w.turn(1.0);
  w.press('k');
  qv::SessionController* c = w.window.session();
  c->setCycle(qv::CycleMode::Repeat);
  c->setSpeed(4.0);
  c->play();
  QTest::qWait(700); // 0.7 s at 4x: 2.8 s of a 1 s session, so it has looped
  EXPECT_TRUE(c->playing());
  EXPECT_GT(c->time(), 1.5);
  c->pause();
  EXPECT_FALSE(c->playing());
}

TEST(SessionWindow, SaveAndReopenRestoresTheSessionAndItsScene) {
  TempDir dir;
  const std::string mesh = dir.file("box.off");
  writeText(mesh, kUnitBoxOff);
  const QString path = QString::fromStdString(dir.file("s.json"));
  qv::Session saved;
  {
    SessionWindow w;
    ASSERT_TRUE(w.window.openFilesNow({QString::fromStdString(mesh)}).isEmpty());
    w.press('k');
    w.turn(0.5);
    w.press('k');
    w.window.session()->addBookmark("side");
    ASSERT_TRUE(w.window.sessionActions()->saveSession(path));
    EXPECT_FALSE(w.window.session()->modified());
    saved = w.window.session()->session();
  }
  SessionWindow again;
  ASSERT_TRUE(again.window.sessionActions()->openSession(path));
  EXPECT_EQ(again.window.session()->session().keyframes, saved.keyframes);
  EXPECT_EQ(again.window.session()->session().bookmarks.count("side"), 1u);
  // The scene is the session's: the box (the generated sample has no file).
  ASSERT_EQ(again.document.scene().size(), 1u);
  EXPECT_EQ(again.document.scene().at(0).name, "box");
}

TEST(SessionWindow, ABadSessionFileLeavesEverythingAsItWas) {
  TempDir dir;
  const std::string bad = dir.file("bad.json");
  writeText(bad, "{\"format\": \"quatview-session\", \"version\": 1, \"keyframes\": [ {\"time\": "
                 "\"soon\"} ]}");
  SessionWindow w;
  w.press('k');
  const auto before = w.window.session()->session();
  QTimer::singleShot(300, [] {
    for (QWidget* top : QApplication::topLevelWidgets()) {
      if (auto* box = qobject_cast<QMessageBox*>(top); box && box->isVisible()) {
        box->accept();
      }
    }
  });
  EXPECT_FALSE(w.window.sessionActions()->openSession(QString::fromStdString(bad)));
  EXPECT_EQ(w.window.session()->session(), before);
  EXPECT_EQ(w.document.scene().size(), 1u);
}

TEST(SessionWindow, CopyAndPasteTheViewAsJson) {
  SessionWindow w;
  w.turn(0.7);
  const qv::CameraState s = w.window.activeView()->controller().style()->GetCameraState();
  w.window.sessionActions()->copyView();
  EXPECT_TRUE(QApplication::clipboard()->text().contains("q_rot"));
  w.turn(1.0);
  ASSERT_TRUE(w.window.sessionActions()->pasteView());
  EXPECT_EQ(w.window.activeView()->controller().style()->GetCameraState(), s);
}

TEST(SessionWindow, ExportsAVideoThatStartsLikeOgg) {
  TempDir dir;
  SessionWindow w;
  w.press('k');
  w.turn(2.0);
  w.press('k');
  const std::string video = dir.file("orbit.ogv");
  ASSERT_TRUE(w.window.sessionActions()->exportReplay(QString::fromStdString(video), true, 10));
  EXPECT_EQ(readText(video).substr(0, 4), "OggS");
  const std::string frames = dir.file("frames");
  ASSERT_TRUE(w.window.sessionActions()->exportReplay(QString::fromStdString(frames), false, 10));
  EXPECT_TRUE(std::filesystem::exists(frames + "/frame_00010.png"));
}

// File > Export to ParaView: the sample has no file, so it is written as PLY
// beside the script, and a previewed shear reaches the script as a matrix.
TEST(SessionWindow, ExportsAParaViewScriptWithTheSampleAndItsPreviewedShear) {
  SessionWindow w;
  TempDir dir;
  const QString out = QString::fromStdString(dir.file("pv"));
  // No key frames yet: the view as it is, one frame (issue 27).
  ASSERT_TRUE(w.window.paraViewActions()->exportScript(out));
  EXPECT_TRUE(std::filesystem::exists(dir.file("pv/render_session.py")));

  w.press('k');
  w.turn(0.8);
  w.press('k');
  qv::Mat4 shear(1.0);
  shear[1][0] = 0.5; // x += 0.5 y
  w.document.setPreview(0, shear);
  ASSERT_TRUE(w.window.paraViewActions()->exportScript(out));
  const std::string script = readText(dir.file("pv/render_session.py"));
  EXPECT_TRUE(std::filesystem::exists(dir.file("pv/meshes/trefoil.ply")));
  EXPECT_NE(script.find("meshes/trefoil.ply"), std::string::npos);
  // The matrix, row-major, holds the shear in row 0: [1, 0.5, 0, 0, ...].
  EXPECT_NE(script.find("[1, 0.5, 0, 0, 0, 1, 0, 0"), std::string::npos) << script.substr(0, 3000);

  const QString pvcc = QString::fromStdString(dir.file("view.pvcc"));
  ASSERT_TRUE(w.window.paraViewActions()->exportCamera(pvcc));
  EXPECT_NE(readText(pvcc.toStdString()).find("<PVCameraConfiguration"), std::string::npos);
}

// Issue 15 in the window: an object coloured by a computed field goes to
// ParaView as a .vtp of its values with the same scale, and the session
// saved from the window keeps the colouring.
TEST(SessionWindow, AColouredObjectGoesToParaViewAndIntoTheSession) {
  SessionWindow w;
  TempDir dir;
  qv::Coloring c;
  c.array = "area";
  c.colormap = "inferno";
  c.scalarBar = true;
  ASSERT_TRUE(w.document.setColoring(0, c).isEmpty());
  EXPECT_TRUE(w.document.scene().at(0).coloring.active());
  w.press('k');
  w.turn(0.8);
  w.press('k');
  const QString out = QString::fromStdString(dir.file("pv"));
  ASSERT_TRUE(w.window.paraViewActions()->exportScript(out));
  const std::string script = readText(dir.file("pv/render_session.py"));
  EXPECT_TRUE(std::filesystem::exists(dir.file("pv/meshes/trefoil-colouring.vtp")));
  const std::size_t at = script.find("COLORINGS = {\n    0: (");
  ASSERT_NE(at, std::string::npos) << script.substr(0, 3000);
  EXPECT_NE(script.find("meshes/trefoil-colouring.vtp", at), std::string::npos);
  EXPECT_NE(script.find("\"CELLS\"", at), std::string::npos);    // area is per face
  EXPECT_NE(script.find("b\"area\", [", at), std::string::npos); // the bar's title, its labels
  // The window's session file keeps it (File > Save Session As).
  const std::string session = dir.file("s.json");
  ASSERT_TRUE(w.window.sessionActions()->saveSession(QString::fromStdString(session)));
  // The sample is generated: not in the session's meshes; a loaded mesh is.
  const std::string mesh = dir.file("box.off");
  writeText(mesh, kUnitBoxOff);
  ASSERT_TRUE(w.document.openFiles({QString::fromStdString(mesh)}).isEmpty());
  ASSERT_TRUE(w.document.setColoring(1, c).isEmpty());
  ASSERT_TRUE(w.window.sessionActions()->saveSession(QString::fromStdString(session)));
  EXPECT_NE(readText(session).find("\"coloring\""), std::string::npos) << readText(session);
  w.document.undoStack()->setClean();
}

// Issue 18 in the window: a keyed section plane and a measurement go into
// the session file, come back with it, and playback sets the plane in every
// view of a four-view layout.
TEST(SessionWindow, SectionPlanesAndMeasurementsSaveReopenAndPlayInEveryView) {
  TempDir dir;
  const std::string mesh = dir.file("box.off");
  writeText(mesh, kUnitBoxOff);
  const QString path = QString::fromStdString(dir.file("cut.json"));
  qv::Measurement m;
  m.name = "edge";
  m.a.point = qv::Vec3(0, 0, 1);
  m.b.point = qv::Vec3(1, 0, 1);
  m.distance = 1.0;
  {
    SessionWindow w;
    ASSERT_TRUE(w.window.openFilesNow({QString::fromStdString(mesh)}).isEmpty());
    m.a.object = m.b.object = w.document.scene().at(*w.document.scene().find("box")).id;
    w.press('c'); // the plane through L facing the camera
    ASSERT_TRUE(w.document.scene().section().enabled);
    w.press('k');
    w.turn(0.6);
    w.press('C'); // flipped at the second key frame
    w.press('k');
    w.window.inspectionActions()->edits()->addMeasurement(m);
    w.window.inspectionActions()->edits()->setObjectClipped(*w.document.scene().find("box"),
                                                            false); // kept whole
    ASSERT_TRUE(w.window.sessionActions()->saveSession(path));
    w.document.undoStack()->setClean();
  }
  const auto file = readJson(path.toStdString());
  ASSERT_EQ(file["keyframes"].size(), 2u);
  EXPECT_EQ(file["keyframes"][0]["clip"]["enabled"], true);
  EXPECT_EQ(file["measurements"][0]["name"], "edge");

  SessionWindow again;
  again.window.viewArea()->setLayoutMode(qv::ViewArea::Layout::Quad);
  ASSERT_TRUE(again.window.sessionActions()->openSession(path));
  ASSERT_EQ(again.document.scene().measurements().size(), 1u);
  ASSERT_EQ(again.document.scene().size(), 1u);              // the session's scene: the box
  m.a.object = m.b.object = again.document.scene().at(0).id; // its id in this scene
  EXPECT_EQ(again.document.scene().measurements()[0], m);
  EXPECT_FALSE(again.document.scene().at(0).clipped);
  EXPECT_EQ(file["meshes"][0]["clipped"], false);
  again.window.session()->seek(1.0); // the second key frame: the flipped plane
  const qv::SectionPlane at1 = again.document.scene().section();
  EXPECT_TRUE(at1.enabled);
  const qv::Vec3 n1(file["keyframes"][1]["clip"]["normal"][0].get<double>(),
                    file["keyframes"][1]["clip"]["normal"][1].get<double>(),
                    file["keyframes"][1]["clip"]["normal"][2].get<double>());
  EXPECT_EQ(at1.normal, n1);
  QTest::qWait(50); // the views redraw measurements once the event loop runs
  for (int i = 0; i < again.window.viewArea()->viewCount(); ++i) {
    qv::RenderView* v = again.window.viewArea()->view(i);
    EXPECT_TRUE(v->controller().sceneRenderer().sectionOutline().visible()) << "view " << i;
    EXPECT_EQ(v->controller().sceneRenderer().measurementActors().labelCount(), 1u) << i;
  }
  again.document.undoStack()->setClean();
  again.window.session()->setModified(false);
}

// A measurement's ends lie on the vertices: baking a shear/scale moves them
// with the surface, and undo brings them back. Hiding the plane (by undo)
// ends a pick of it.
TEST(SessionWindow, MeasurementEndsFollowABakeAndAHiddenPlaneIsNotPicked) {
  SessionWindow w;
  qv::Scene& scene = w.document.scene();
  qv::Measurement m;
  m.name = "m1";
  m.a = {scene.at(0).id, qv::Vec3(1, 0, 0)};
  m.b = {scene.at(0).id, qv::Vec3(0, 2, 0)};
  w.window.inspectionActions()->edits()->addMeasurement(m);
  const qv::Mat4 scale = qv::scaling(qv::Vec3(2.0, 1.0, 1.0));
  w.document.setPreview(0, scale);
  const qv::Vec3 shown = *scene.worldPoint(scene.measurements()[0].a);
  EXPECT_NEAR(glm::length(shown - qv::Vec3(2, 0, 0)), 0.0, 1e-12); // drawn through the preview
  w.document.bakePreview(0);
  EXPECT_NEAR(glm::length(*scene.worldPoint(scene.measurements()[0].a) - shown), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(scene.measurements()[0].a.point - qv::Vec3(2, 0, 0)), 0.0, 1e-12);
  w.document.undoStack()->undo();
  EXPECT_NEAR(glm::length(scene.measurements()[0].a.point - qv::Vec3(1, 0, 0)), 0.0, 1e-12);

  w.press('c');
  ASSERT_TRUE(scene.section().enabled);
  qv::ObjectMode& mode = w.window.activeView()->controller().objectMode();
  mode.selectSectionPlane();
  ASSERT_TRUE(mode.sectionPlaneSelected());
  w.document.undoStack()->undo(); // the Show Section Plane step
  EXPECT_FALSE(scene.section().enabled);
  EXPECT_FALSE(mode.active());
  w.document.undoStack()->setClean();
}

// Issue 28: key frames name objects by id. Renaming an object after keying
// it (the scene dock's rename) keeps it in the playback, and the saved file
// plays it in a new window under its new name.
TEST(SessionWindow, RenamingAnObjectAfterKeyingItKeepsItInThePlayback) {
  TempDir dir;
  const std::string mesh = dir.file("box.off");
  writeText(mesh, kUnitBoxOff);
  const QString path = QString::fromStdString(dir.file("renamed.json"));
  const qv::Mat4 there = qv::translation(qv::Vec3(1.5, -0.5, 0.25));
  {
    SessionWindow w;
    ASSERT_TRUE(w.window.openFilesNow({QString::fromStdString(mesh)}).isEmpty());
    const std::size_t box = *w.document.scene().find("box");
    w.press('k');
    w.document.setMatrix(box, qv::Mat4(1.0), there, QStringLiteral("Move"));
    w.press('k');
    w.document.rename(box, QStringLiteral("lid"));
    w.window.session()->seek(0.0);
    EXPECT_EQ(w.document.scene().at(box).matrix, qv::Mat4(1.0)) << "played back to the start";
    w.window.session()->seek(1.0);
    EXPECT_EQ(w.document.scene().at(box).matrix, there) << "the renamed object still plays";
    ASSERT_TRUE(w.window.sessionActions()->saveSession(path));
    w.document.undoStack()->setClean();
  }
  const auto file = readJson(path.toStdString());
  ASSERT_EQ(file["meshes"].size(), 1u) << file.dump();
  EXPECT_EQ(file["meshes"][0]["name"], "lid");
  const std::string id = std::to_string(file["meshes"][0]["id"].get<int>());
  EXPECT_TRUE(file["keyframes"][1]["objects"].contains(id)) << file.dump();

  SessionWindow again;
  ASSERT_TRUE(again.window.sessionActions()->openSession(path));
  ASSERT_EQ(again.document.scene().size(), 1u);
  EXPECT_EQ(again.document.scene().at(0).name, "lid");
  again.window.session()->seek(1.0);
  EXPECT_EQ(again.document.scene().at(0).matrix, there);
}
