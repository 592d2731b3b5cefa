// SPDX-License-Identifier: BSD-3-Clause
// The window, second round (issue 27): defects found by trying quatview as a
// new user would. Each test drives the real window (its widgets, actions and
// key events) and failed before its fix; the real X input journeys for the
// same items are in test_window_journeys_second_round.cpp.
#include "BatchHarness.h"
#include "ColorDock.h"
#include "ExportDialog.h"
#include "GuiTestUtil.h"
#include "InspectionActions.h"
#include "InspectionEdits.h"
#include "JourneyUtil.h"
#include "KeyBindings.h"
#include "MeasurementsDock.h"
#include "MeshInfoDock.h"
#include "ObjectMode.h"
#include "ParaViewActions.h"
#include "RenderView.h"
#include "SceneDock.h"
#include "SceneRenderer.h"
#include "SessionActions.h"
#include "SessionController.h"
#include "SessionDock.h"
#include "TestShapes.h"
#include "TransformDock.h"
#include "ViewActions.h"
#include "ViewArea.h"
#include "ViewController.h"
#include "batch/StateDump.h"
#include "math/Quaternion.h"
#include "math/Transforms.h"
#include "meshio/MeshWriter.h"
#include "vtkQuatviewTrackballStyle.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <QAbstractTextDocumentLayout>
#include <QAction>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QKeySequence>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QRegularExpression>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QTextEdit>
#include <QUndoStack>

#include <filesystem>
#include <functional>
#include <map>

using namespace qvtest;

namespace {

// Runs `answer` every 50 ms while it lives: answers the dialogs a step
// shows, and ends with its scope (whenDialog's poll outlives a dialog that
// never comes, and would answer the next test's with this one's variables).
class Answering {
public:
  explicit Answering(std::function<void()> answer) : answer_(std::move(answer)) {
    QObject::connect(&timer_, &QTimer::timeout, [this] { answer_(); });
    timer_.start(50);
  }

private:
  std::function<void()> answer_;
  QTimer timer_;
};

// A cube OFF file in `dir`, shifted by `shift` in x.
std::string writeCube(TempDir& dir, const std::string& name, double shift) {
  const std::string path = dir.file(name);
  writeText(path, cubeOff(shift));
  return path;
}

} // namespace

// Item 2: Ctrl+Shift+Z was bound twice to Redo (QKeySequence::Redo is that
// on X11), which Qt calls ambiguous and triggers nothing.
TEST(WindowSecondRound, NoKeySequenceIsBoundTwiceInTheWindow) {
  TestWindow w;
  std::map<QString, QStringList> owners;
  for (QAction* a : w.window.findChildren<QAction*>()) {
    if (a->shortcutContext() == Qt::WidgetShortcut) {
      continue; // acts only in its own widget (the Measurements list's Ctrl+C)
    }
    for (const QKeySequence& k : a->shortcuts()) {
      owners[k.toString()] << (a->objectName().isEmpty() ? a->text() : a->objectName());
    }
  }
  for (const auto& [key, actions] : owners) {
    EXPECT_EQ(actions.size(), 1) << "'" << key.toStdString() << "' is bound to "
                                 << actions.join(", ").toStdString();
  }
}

TEST(WindowSecondRound, CtrlShiftZInTheViewRedoesAndNeverShowsTheViewFromMinusZ) {
  TempDir dir;
  TestWindow w;
  w.window.openFilesNow({QString::fromStdString(writeCube(dir, "a.off", 0))});
  qv::RenderView* view = w.window.activeView();
  const qv::CameraState camera = view->controller().style()->GetCameraState();
  const qv::Mat4 moved = qv::translation(qv::Vec3(2, 0, 0));
  w.document.setMatrix(0, qv::Mat4(1.0), moved, QStringLiteral("Move a"));
  keyInView(w, Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(w.document.scene().at(0).matrix, qv::Mat4(1.0)) << "Ctrl+Z undoes";
  keyInView(w, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(w.document.scene().at(0).matrix, moved) << "Ctrl+Shift+Z redoes";
  EXPECT_EQ(view->controller().style()->GetCameraState(), camera)
      << "a modified key reached the view's Z (view from -Z)";
  // With the Scene list focused too.
  w.window.activateWindow();
  w.window.sceneDock()->list()->setFocus(Qt::OtherFocusReason);
  QTest::keyClick(w.window.sceneDock()->list(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(w.document.scene().at(0).matrix, qv::Mat4(1.0));
  QTest::keyClick(w.window.sceneDock()->list(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(w.document.scene().at(0).matrix, moved);
}

TEST(WindowSecondRound, ModifiedKeysNeverReachTheViewsSingleKeyBindings) {
  TestWindow w;
  w.document.addSample();
  qv::RenderView* view = w.window.activeView();
  const qv::CameraState before = view->controller().style()->GetCameraState();
  // Ctrl/Alt with x, y, z, i, r, o: the window's or nothing, never a preset.
  for (const Qt::Key k : {Qt::Key_X, Qt::Key_Y, Qt::Key_I, Qt::Key_R, Qt::Key_O}) {
    for (const Qt::KeyboardModifiers m :
         {Qt::KeyboardModifiers(Qt::ControlModifier), Qt::KeyboardModifiers(Qt::AltModifier),
          Qt::ControlModifier | Qt::ShiftModifier}) {
      keyInView(w, k, m);
    }
  }
  EXPECT_EQ(view->controller().style()->GetCameraState(), before);
  keyInView(w, Qt::Key_X, Qt::NoModifier);
  EXPECT_NE(view->controller().style()->GetCameraState(), before) << "a plain x still acts";
}

TEST(WindowSecondRound, TheFilesTheUserStartedWithAreNoUndoStep) {
  TempDir dir;
  TestWindow w;
  // As Application opens the command line's files.
  ASSERT_TRUE(w.window.openFilesNow({QString::fromStdString(writeCube(dir, "donut.off", 0))}, false)
                  .isEmpty());
  EXPECT_EQ(w.document.undoStack()->count(), 0);
  keyInView(w, Qt::Key_Z, Qt::ControlModifier);
  ASSERT_EQ(w.document.scene().size(), 1u) << "one Ctrl+Z emptied the scene the user asked for";
  // Every undo has a working redo: an Open after it comes and goes by keys.
  w.window.openFilesNow({QString::fromStdString(writeCube(dir, "b.off", 3))});
  keyInView(w, Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(w.document.scene().size(), 1u);
  keyInView(w, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(w.document.scene().size(), 2u);
}

// Item 13: an odd height typed and confirmed with Enter reached the encoder.
TEST(WindowSecondRound, ExportVideoTakesAnOddHeightTypedWithEnterAsEvenAndSaysWhyItFails) {
  TempDir dir;
  TestWindow w;
  w.document.addSample();
  w.window.session()->addKeyframeAtCursor();
  w.window.session()->addKeyframeAtCursor();
  const std::string video = dir.file("out.ogv");
  int chosenHeight = -1;
  QString failure;
  const Answering answering([&] {
    if (auto* d = visibleDialog<QFileDialog>()) {
      d->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"))
          ->setText(QString::fromStdString(video));
      static_cast<QDialog*>(d)->accept();
    } else if (auto* d = visibleDialog<qv::ExportDialog>()) {
      d->findChild<QDoubleSpinBox*>(QStringLiteral("fps"))->setValue(4);
      auto* height = d->findChild<QSpinBox*>(QStringLiteral("height"));
      height->setFocus(Qt::OtherFocusReason);
      height->selectAll();
      QTest::keyClicks(height, QStringLiteral("241"));
      QTest::keyClick(height, Qt::Key_Return); // confirms the dialog too
      chosenHeight = d->imageHeight();
    } else if (auto* box = visibleDialog<QMessageBox>()) {
      failure = box->text();
      box->accept();
    }
  });
  w.action("actionExportVideo")->trigger();
  EXPECT_TRUE(failure.isEmpty()) << failure.toStdString();
  EXPECT_EQ(chosenHeight, 240);
  ASSERT_TRUE(std::filesystem::exists(video)) << w.window.statusBar()->toolTip().toStdString();
  EXPECT_GT(std::filesystem::file_size(video), 1000u);
}

TEST(WindowSecondRound, AFailedVideoExportSaysWhatTheEncoderSaid) {
  TempDir dir;
  TestWindow w;
  w.document.addSample();
  w.window.session()->addKeyframeAtCursor();
  w.window.session()->addKeyframeAtCursor();
  QString failure;
  const Answering answering([&] {
    if (auto* box = visibleDialog<QMessageBox>()) {
      failure = box->text();
      box->accept();
    }
  });
  // A folder that is not there: the encoder cannot open its file.
  EXPECT_FALSE(w.window.sessionActions()->exportReplay(
      QString::fromStdString(dir.file("missing/out.ogv")), true, 4, 64, 48));
  EXPECT_TRUE(failure.contains(QLatin1String("missing/out.ogv"))) << failure.toStdString();
  EXPECT_FALSE(failure.contains(QLatin1String("gave no reason"))) << failure.toStdString();
  EXPECT_GT(failure.size(), 60) << failure.toStdString();
}

// Item 11: the generated trefoil stayed when the user opened a file, so a
// small mesh was a speck inside it.
TEST(WindowSecondRound, TheStartSampleIsReplacedByTheFirstFileOpenedAndThatFileIsFramed) {
  TempDir dir;
  TestWindow w;
  w.document.addSample(); // as a start with no file
  // Small and far from the sample's place: framed, it fills the view.
  const std::string small = dir.file("small.off");
  writeText(small, cubeOff(40.0, 0.15));
  ASSERT_TRUE(w.window.openFilesNow({QString::fromStdString(small)}).isEmpty());
  ASSERT_EQ(w.document.scene().size(), 1u);
  EXPECT_EQ(w.document.scene().at(0).name, "small");
  const qv::CameraState cam = w.window.activeView()->controller().style()->GetCameraState();
  EXPECT_NEAR(cam.center.x, 40.075, 1e-6) << "the view frames the file, not the sample";
  EXPECT_LT(cam.zEye, 2.0);
  // Undo of the Open leaves no trefoil behind it either.
  w.action("actionUndo")->trigger();
  EXPECT_TRUE(w.document.scene().empty());
}

TEST(WindowSecondRound, ASampleTheUserChangedStaysBesideTheFileOpened) {
  TempDir dir;
  TestWindow w;
  w.document.addSample();
  w.document.setColor(0, qv::Vec3(1, 0, 0)); // the user made it theirs
  ASSERT_TRUE(
      w.window.openFilesNow({QString::fromStdString(writeCube(dir, "a.off", 3))}).isEmpty());
  EXPECT_EQ(w.document.scene().size(), 2u);
}

// Item 12: p over an object left the docks on the previous one.
TEST(WindowSecondRound, PickingWithPMakesThatObjectCurrentInEveryDock) {
  TempDir dir;
  TestWindow w;
  w.window.openFilesNow({QString::fromStdString(writeCube(dir, "left.off", -2)),
                         QString::fromStdString(writeCube(dir, "right.off", 2))});
  ASSERT_TRUE(w.document.ensureAllMeshes());
  ASSERT_EQ(w.window.sceneDock()->currentIndex(), 1) << "the last opened is current";
  qv::RenderView* view = w.window.activeView();
  view->render();
  // The left cube's middle on screen.
  vtkRenderer* ren = view->renderer();
  ren->SetWorldPoint(-1.5, 0.5, 1.0, 1.0);
  ren->WorldToDisplay();
  const double* d = ren->GetDisplayPoint();
  ASSERT_TRUE(
      view->controller().objectMode().togglePick(static_cast<int>(d[0]), static_cast<int>(d[1])));
  QTest::qWait(50);
  EXPECT_EQ(w.window.sceneDock()->currentIndex(), 0) << "the Scene dock still shows right";
  EXPECT_TRUE(w.window.meshInfoDock()->text().contains(QLatin1String("left")))
      << w.window.meshInfoDock()->text().toStdString();
  // The Transform dock now acts on the picked object.
  qv::ShearScale v;
  v.scale = qv::Vec3(2, 1, 1);
  w.window.transformDock()->setValues(v);
  EXPECT_NE(w.document.scene().at(0).preview, qv::Mat4(1.0));
  EXPECT_EQ(w.document.scene().at(1).preview, qv::Mat4(1.0));
  w.window.transformDock()->setValues({});
  view->controller().objectMode().release();
  // The section plane picked: its row is current, no object.
  qv::SectionPlane p;
  p.enabled = true;
  p.normal = qv::Vec3(0, 0, 1);
  w.document.scene().setSection(p);
  QTest::qWait(30);
  view->controller().objectMode().selectSectionPlane();
  QTest::qWait(30);
  EXPECT_EQ(w.window.sceneDock()->list()->currentRow(), w.window.sceneDock()->sectionRow());
  EXPECT_EQ(w.window.sceneDock()->currentIndex(), -1);
  view->controller().objectMode().release();
  w.document.scene().setSection(qv::SectionPlane{});
}

// Item 14: at 700x500 the docks kept their width and the view was 110 px.
TEST(WindowSecondRound, TheViewKeepsHalfOfASmallWindowAndTheWindowKeepsItsSize) {
  QSettings().clear(); // the default layout
  for (const QSize size : {QSize(640, 480), QSize(700, 500), QSize(800, 600), QSize(1280, 860)}) {
    TestWindow w(size.width(), size.height());
    w.document.addSample();
    QTest::qWait(200);
    EXPECT_EQ(w.window.size(), size) << "the window grew to fit its docks";
    const QWidget* views = w.window.viewArea();
    EXPECT_GE(views->width(), size.width() / 2 - 4) << size.width() << "x" << size.height();
    EXPECT_GE(views->height(), size.height() / 2 - 4) << size.width() << "x" << size.height();
    // The session strip scrolls sideways rather than cutting Play off.
    auto* strip = w.window.sessionDock()->findChild<QScrollArea*>();
    ASSERT_NE(strip, nullptr);
    EXPECT_GE(strip->viewport()->height(), strip->widget()->minimumSizeHint().height());
  }
  QSettings().clear();
}

// Item 15: the quit prompt came after only opening files and orbiting, and
// offered no Save.
TEST(WindowSecondRound, QuittingAsksOnlyWhenWorkWouldBeLostAndOffersSave) {
  TempDir dir;
  {
    TestWindow w;
    w.window.openFilesNow({QString::fromStdString(writeCube(dir, "a.off", 0))});
    w.window.openFilesNow({QString::fromStdString(writeCube(dir, "b.off", 3))});
    qv::CameraState c = w.window.activeView()->controller().style()->GetCameraState();
    c.zEye *= 1.5;
    w.window.activeView()->controller().style()->SetCameraState(c); // orbiting, zooming
    bool asked = false;
    const Answering answering([&asked] {
      if (auto* box = visibleDialog<QMessageBox>()) {
        asked = true;
        box->reject();
      }
    });
    w.window.close();
    QTest::qWait(400);
    EXPECT_FALSE(asked) << "opening files and moving the camera lose nothing";
    EXPECT_FALSE(w.window.isVisible());
  }
  {
    TestWindow w;
    w.window.openFilesNow({QString::fromStdString(writeCube(dir, "a.off", 0))});
    w.window.session()->addKeyframeAtCursor();
    w.window.session()->addKeyframeAtCursor();
    w.document.setColor(0, qv::Vec3(1, 0, 0));
    QString text;
    QStringList buttons;
    {
      const Answering answering([&] {
        if (auto* box = visibleDialog<QMessageBox>()) {
          text = box->text();
          for (QAbstractButton* b : box->buttons()) {
            buttons << b->text();
          }
          box->button(QMessageBox::Cancel)->click();
        }
      });
      w.window.close();
      QTest::qWait(200);
    }
    EXPECT_TRUE(w.window.isVisible()) << "Cancel keeps the window";
    EXPECT_TRUE(text.contains(QLatin1String("2 key frames"))) << text.toStdString();
    EXPECT_TRUE(text.contains(QLatin1String("1 edit"))) << text.toStdString();
    for (const char* b : {"Save", "Discard", "Cancel"}) {
      EXPECT_TRUE(
          std::any_of(buttons.begin(), buttons.end(),
                      [b](const QString& t) {
                        return t.contains(QLatin1Char('&')) &&
                               QString(t).remove(QLatin1Char('&')).contains(QLatin1String(b));
                      }))
          << b << " with a mnemonic among " << buttons.join(", ").toStdString();
    }
    // Save: asks where, writes the session, then quits.
    const std::string session = dir.file("work.json");
    const Answering answering([&] {
      if (auto* d = visibleDialog<QFileDialog>()) {
        d->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"))
            ->setText(QString::fromStdString(session));
        static_cast<QDialog*>(d)->accept();
      } else if (auto* box = visibleDialog<QMessageBox>()) {
        box->button(QMessageBox::Save)->click();
      }
    });
    w.window.close();
    QTest::qWait(300);
    EXPECT_TRUE(std::filesystem::exists(session));
    EXPECT_FALSE(w.window.isVisible());
  }
}

// Item 16: the title was "quatview*".
TEST(WindowSecondRound, TheTitleNamesTheSessionOrTheFirstFile) {
  TempDir dir;
  TestWindow w;
  EXPECT_EQ(w.window.windowTitle(), QStringLiteral("quatview[*]"));
  w.window.openFilesNow({QString::fromStdString(writeCube(dir, "donut.off", 0))});
  EXPECT_EQ(w.window.windowTitle(), QStringLiteral("donut.off \u2014 quatview[*]"));
  w.window.openFilesNow({QString::fromStdString(writeCube(dir, "b.off", 3))});
  EXPECT_EQ(w.window.windowTitle(), QStringLiteral("donut.off and 1 more \u2014 quatview[*]"));
  ASSERT_TRUE(w.window.sessionActions()->saveSession(QString::fromStdString(dir.file("s.json"))));
  EXPECT_EQ(w.window.windowTitle(), QStringLiteral("s.json \u2014 quatview[*]"));
}

// Item 17: Display Style showed no check for the current style.
TEST(WindowSecondRound, DisplayStyleShowsTheCurrentObjectsStyle) {
  TempDir dir;
  TestWindow w;
  w.window.openFilesNow({QString::fromStdString(writeCube(dir, "a.off", 0)),
                         QString::fromStdString(writeCube(dir, "b.off", 3))});
  qv::ViewActions* v = w.window.viewActions();
  EXPECT_TRUE(v->displayAction(QStringLiteral("Surface"))->isChecked());
  EXPECT_TRUE(v->displayAction(QStringLiteral("Smooth Shading"))->isChecked());
  v->displayAction(QStringLiteral("Wireframe"))->trigger();
  v->displayAction(QStringLiteral("Flat Shading"))->trigger();
  EXPECT_TRUE(v->displayAction(QStringLiteral("Wireframe"))->isChecked());
  EXPECT_FALSE(v->displayAction(QStringLiteral("Surface"))->isChecked());
  EXPECT_EQ(w.document.scene().at(1).display.representation, qv::Representation::Wireframe);
  w.window.sceneDock()->setCurrentIndex(0); // the other object: its own style
  EXPECT_TRUE(v->displayAction(QStringLiteral("Surface"))->isChecked());
  EXPECT_TRUE(v->displayAction(QStringLiteral("Smooth Shading"))->isChecked());
  w.window.sceneDock()->setCurrentIndex(1);
  EXPECT_TRUE(v->displayAction(QStringLiteral("Flat Shading"))->isChecked());
  v->displayAction(QStringLiteral("Show Normals"))->trigger();
  EXPECT_TRUE(v->displayAction(QStringLiteral("Show Normals"))->isChecked());
  EXPECT_TRUE(w.document.scene().at(1).display.showNormals);
}

// Item 18: the Measurements dock appeared beside the view at the second m.
TEST(WindowSecondRound, TheFirstMeasurementRaisesItsTabWithoutResizingTheView) {
  QSettings().clear();
  TestWindow w;
  w.document.addSample();
  QTest::qWait(100);
  QDockWidget* dock = w.window.inspectionActions()->measurementsDock();
  EXPECT_TRUE(
      w.window.tabifiedDockWidgets(dock).contains(static_cast<QDockWidget*>(w.window.sceneDock())))
      << "a tab of the column from the start";
  const QSize before = w.window.viewArea()->size();
  const qv::ObjectId trefoil = w.document.scene().at(0).id;
  qv::Measurement m{"m1", {trefoil, qv::Vec3(0)}, {trefoil, qv::Vec3(1, 0, 0)}, 1.0};
  w.window.inspectionActions()->edits()->addMeasurement(m);
  // As the view's m key does: the list comes up.
  dock->show();
  dock->raise();
  QTest::qWait(150);
  EXPECT_EQ(w.window.viewArea()->size(), before) << "the model jumped";
  EXPECT_TRUE(dock->isVisible());
  QSettings().clear();
}

// Item 19: Record put its first key frame at 0.604 s.
TEST(WindowSecondRound, RecordStartsItsFirstKeyFrameAtZero) {
  TestWindow w;
  w.document.addSample();
  qv::SessionController* s = w.window.session();
  vtkQuatviewTrackballStyle* style = w.window.activeView()->controller().style();
  const qv::CameraState start = style->GetCameraState();
  s->setRecording(true);
  QTest::qWait(400); // the user reaches for the mouse
  for (int i = 1; i <= 4; ++i) {
    qv::CameraState c = style->GetCameraState();
    c.qRot = qv::quatFromAxisAngle(qv::Vec3(1, 0, 0), 0.05 * i);
    style->SetCameraState(c);
    QTest::qWait(120);
  }
  s->setRecording(false);
  const auto& keys = s->session().keyframes;
  ASSERT_GE(keys.size(), 2u);
  EXPECT_EQ(keys.front().time, 0.0);
  EXPECT_EQ(keys.front().camera, start) << "the take starts from the view as it was";
  EXPECT_LT(keys[1].time, 0.45) << "the wait before the first motion is no still";
}

// Item 20: the help, F1 and the status bar said "P" and "K".
TEST(WindowSecondRound, KeysAreWrittenExactlyAsTyped) {
  TestWindow w;
  const QString help = qv::RenderView::shortcutsText();
  EXPECT_FALSE(
      help.contains(QRegularExpression(QStringLiteral("^P "), QRegularExpression::MultilineOption)))
      << help.toStdString();
  EXPECT_TRUE(help.contains(
      QRegularExpression(QStringLiteral("^p "), QRegularExpression::MultilineOption)));
  EXPECT_TRUE(help.contains(
      QRegularExpression(QStringLiteral("^k "), QRegularExpression::MultilineOption)));
  // Every single-key hint in the menus is a key of the binding table, in
  // the case it is typed ("p", not "P"; "C" is Shift+c, the flip).
  int hints = 0;
  for (QAction* a : w.window.findChildren<QAction*>()) {
    const QString hint = a->text().section(QLatin1Char('\t'), 1);
    if (hint.size() != 1) {
      continue;
    }
    ++hints;
    const qv::KeyBinding* b = qv::findKeyBinding(hint.at(0).toLatin1());
    ASSERT_NE(b, nullptr) << a->text().toStdString();
    EXPECT_NE(b->label.find(hint.toStdString()), std::string::npos)
        << a->text().toStdString() << " vs the help's " << b->label;
  }
  EXPECT_GE(hints, 8);
  for (QPushButton* b : w.window.sessionDock()->findChildren<QPushButton*>()) {
    EXPECT_FALSE(b->text().contains(QLatin1String("(K)"))) << b->text().toStdString();
  }
}

// Item 21: Mesh Info hid a long path behind a horizontal scroll bar.
TEST(WindowSecondRound, MeshInfoWrapsALongPathUnderItsValueAndGivesItAsTooltip) {
  TempDir dir;
  std::filesystem::path deep = dir.file("");
  for (int i = 0; i < 6; ++i) {
    deep /= "a-rather-long-folder-name-" + std::to_string(i);
  }
  std::filesystem::create_directories(deep);
  const std::string file = (deep / "cube.off").lexically_normal().string();
  writeText(file, cubeOff(0));
  TestWindow w(1000, 700);
  w.window.openFilesNow({QString::fromStdString(file)});
  ASSERT_TRUE(w.document.ensureAllMeshes());
  QTest::qWait(100);
  QTextEdit* info = w.window.meshInfoDock()->textWidget();
  EXPECT_EQ(info->toolTip(), QString::fromStdString(file));
  EXPECT_FALSE(info->horizontalScrollBar()->isVisible());
  EXPECT_TRUE(w.window.meshInfoDock()->text().contains(QString::fromStdString(file)));
  // The path takes more than one line, each inside the dock.
  EXPECT_GT(info->document()->documentLayout()->documentSize().height(),
            12.0 * info->fontMetrics().lineSpacing());
}

// Item 22: "Error parsing XML in stream at l..." was cut mid-sentence.
TEST(WindowSecondRound, AnXmlReadErrorGivesVtksWholeLineWithLineAndColumn) {
  TempDir dir;
  const std::string bad = dir.file("cut.vtp");
  writeText(bad, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\">\n"
                 "<PolyData>\n");
  TestWindow w;
  const QStringList errors = w.window.openFilesNow({QString::fromStdString(bad)});
  ASSERT_EQ(errors.size(), 1);
  EXPECT_TRUE(errors[0].contains(QLatin1String("line 4, column"))) << errors[0].toStdString();
  EXPECT_FALSE(errors[0].endsWith(QLatin1String("..."))) << errors[0].toStdString();
  // And on stderr, from the command line.
  const RunResult r = runQuatview({"--info", bad});
  EXPECT_NE(r.out.find("line 4, column"), std::string::npos) << r.out;
}

// Item 24: the ParaView hand-off refused a scene without key frames.
TEST(WindowSecondRound, TheParaViewHandOffExportsTheViewWhenThereAreNoKeyFrames) {
  TempDir dir;
  TestWindow w;
  qv::saveMesh(makeTorus(48, 24, 1.0, 0.35), dir.file("torus.ply"));
  w.window.openFilesNow({QString::fromStdString(dir.file("torus.ply"))});
  ASSERT_TRUE(w.document.ensureAllMeshes());
  qv::Coloring c;
  c.array = "mean-curvature";
  c.scalarBar = true;
  ASSERT_TRUE(w.document.setColoring(0, c).isEmpty());
  ASSERT_TRUE(w.window.session()->session().keyframes.empty());
  QString warned;
  const Answering answering([&warned] {
    if (auto* box = visibleDialog<QMessageBox>()) {
      warned = box->text();
      box->accept();
    }
  });
  ASSERT_TRUE(w.window.paraViewActions()->exportScript(QString::fromStdString(dir.file("pv"))))
      << warned.toStdString();
  const std::string script = readText(dir.file("pv/render_session.py"));
  EXPECT_NE(script.find("b\"mean-curvature\""), std::string::npos) << "the bar's title";
}
