// SPDX-License-Identifier: BSD-3-Clause
// Opening a big PLY in the window (issue 16): the mesh is on screen before
// OpenMesh's halfedge mesh exists, the Mesh Info dock says its statistics
// are being computed and shows them once built, the frame does not change
// when the mesh arrives, Apply waits for the mesh, and a file that fails
// validation draws nothing.
#include "BatchHarness.h"
#include "GuiTestUtil.h"
#include "MeshInfoDock.h"
#include "RenderView.h"
#include "SceneDock.h"
#include "TestShapes.h"
#include "TransformDock.h"
#include "ViewArea.h"
#include "WindowPixels.h"
#include "math/ShearScale.h"
#include "meshio/MeshWriter.h"

#include <vtkPolyData.h>
#include <vtkRenderWindow.h>

#include <QAction>
#include <QFileDialog>
#include <QPlainTextEdit>
#include <QSignalSpy>

#include <chrono>
#include <future>
#include <thread>

using namespace qvtest;

namespace {

std::vector<unsigned char> viewPixels(qv::RenderView* view) {
  view->render();
  return qvtest::windowPixels(view->renderWindow());
}

std::size_t differing(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b) {
  std::size_t n = a.size() == b.size() ? 0 : a.size() + b.size();
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    n += a[i] != b[i] ? 1 : 0;
  }
  return n;
}

// A binary PLY torus of about 800k triangles: its build takes long enough to
// be seen pending right after the Open.
std::string bigTorus(const TempDir& dir) {
  qv::PolyMesh torus = qvtest::makeTorus(800, 500, 1.0, 0.35);
  torus.triangulate();
  qv::SaveOptions plain;
  plain.normals = false;
  const std::string file = dir.file("torus.ply");
  qv::saveMesh(torus, file, plain);
  return file;
}

void openThroughTheAction(TestWindow& w, const std::string& file) {
  QSignalSpy loaded(&w.window, &qv::MainWindow::loadFinished);
  w.action("actionOpen")->trigger();
  auto* dialog = w.window.findChild<QFileDialog*>(QStringLiteral("openDialog"));
  ASSERT_TRUE(dialog && dialog->isVisible());
  dialog->selectFile(QString::fromStdString(file));
  static_cast<QDialog*>(dialog)->accept();
  ASSERT_TRUE(loaded.count() > 0 || loaded.wait(30000));
}

// Holds every build started in its lifetime until release() (or its end),
// so a test sees the window as it is between the first frame and the mesh.
class HeldBuilds {
public:
  HeldBuilds() { qv::MeshBuild::setGate(gate_.get_future().share()); }
  ~HeldBuilds() { release(); }
  HeldBuilds(const HeldBuilds&) = delete;
  HeldBuilds& operator=(const HeldBuilds&) = delete;
  void release() {
    if (!released_) {
      released_ = true;
      gate_.set_value();
      qv::MeshBuild::setGate({});
    }
  }

private:
  std::promise<void> gate_;
  bool released_ = false;
};

QString infoText(TestWindow& w) {
  return w.window.meshInfoDock()->text();
}

} // namespace

TEST(WindowFirstFrame, ABigMeshIsDrawnBeforeItsMeshIsBuiltAndTheInfoFollows) {
  TempDir dir;
  const std::string file = bigTorus(dir);
  TestWindow w;
  w.document.clearScene();
  qv::RenderView* view = w.window.viewArea()->activeView();
  const std::vector<unsigned char> empty = viewPixels(view);
  HeldBuilds held;
  openThroughTheAction(w, file);
  QTest::qWait(200); // the window draws, its docks update
  ASSERT_EQ(w.document.scene().size(), 1u);
  // Straight after the Open: drawn, while OpenMesh's mesh is still built.
  ASSERT_FALSE(w.document.meshReady(0)) << "the mesh was built before the first frame";
  w.window.sceneDock()->setCurrentIndex(0);
  EXPECT_TRUE(infoText(w).contains(QStringLiteral("computing"))) << infoText(w).toStdString();
  EXPECT_TRUE(infoText(w).contains(QStringLiteral("400000"))) << infoText(w).toStdString();
  const std::vector<unsigned char> first = viewPixels(view);
  EXPECT_GT(differing(first, empty), 50000u) << "nothing drawn before the build";
  held.release();
  ASSERT_TRUE(waitFor([&] { return w.document.meshReady(0); }, 30000));
  QTest::qWait(50);
  EXPECT_EQ(differing(viewPixels(view), first), 0u) << "the frame changed when the mesh came";
  EXPECT_TRUE(infoText(w).contains(QStringLiteral("Closed      yes"))) << infoText(w).toStdString();
  EXPECT_FALSE(infoText(w).contains(QStringLiteral("computing")));
  EXPECT_EQ(w.document.scene().at(0).mesh->n_faces(), 800u * 500u * 2u);
}

TEST(WindowFirstFrame, ApplyRightAfterOpeningWaitsForTheMesh) {
  TempDir dir;
  const std::string file = bigTorus(dir);
  TestWindow w;
  w.document.clearScene();
  HeldBuilds held;
  openThroughTheAction(w, file);
  ASSERT_FALSE(w.document.meshReady(0));
  w.window.sceneDock()->setCurrentIndex(0);
  qv::ShearScale v;
  v.scale[2] = 2.0;
  w.window.transformDock()->setValues(v);
  // Apply before the build is done: it waits on this thread (the build runs
  // once another thread lets it go).
  std::thread releaser([&held] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    held.release();
  });
  w.window.transformDock()->apply();
  releaser.join();
  ASSERT_TRUE(w.document.meshReady(0));
  const qv::SceneObject& o = w.document.scene().at(0);
  float zmax = 0.0f;
  for (const auto vh : o.mesh->vertices()) {
    zmax = std::max(zmax, o.mesh->point(vh)[2]);
  }
  EXPECT_NEAR(zmax, 0.7f, 1e-3f) << "the scale did not reach the built mesh";
  double b[6];
  o.polyData->GetBounds(b);
  EXPECT_NEAR(b[5], 0.7, 1e-3) << "the drawn polydata was not updated";
}

TEST(WindowFirstFrame, AFileThatFailsValidationDrawsNothing) {
  TempDir dir;
  std::string bytes = readText(bigTorus(dir));
  bytes.resize(bytes.size() - 7); // the last face cut short
  const std::string bad = dir.file("cut.ply");
  writeText(bad, bytes);
  TestWindow w;
  w.document.clearScene();
  qv::RenderView* view = w.window.viewArea()->activeView();
  const std::vector<unsigned char> before = viewPixels(view);
  QString shown;
  closeNextDialog(&shown);
  openThroughTheAction(w, bad);
  QTest::qWait(300);
  EXPECT_TRUE(shown.contains(QStringLiteral("cut.ply"))) << shown.toStdString();
  EXPECT_EQ(w.document.scene().size(), 0u);
  EXPECT_EQ(differing(viewPixels(view), before), 0u) << "a refused file drew something";
}
