// SPDX-License-Identifier: BSD-3-Clause
// The window's view options as one value (view/ViewOptions.h, issue 28):
// the View menu shows and edits it, every view takes it, the settings keep
// it, and an export's view takes the active view's.
#include "BatchHarness.h"
#include "GuiTestUtil.h"
#include "RenderView.h"
#include "SceneRenderer.h"
#include "ViewActions.h"
#include "ViewArea.h"
#include "ViewController.h"
#include "vtkQuatviewTrackballStyle.h"

#include <vtkPolyData.h>

#include <QAction>
#include <QSettings>
#include <QTemporaryDir>

#include <cstdint>
#include <fstream>

using namespace qvtest;

TEST(ViewOptionsWindow, OneValueReachesEveryViewTheMenuAndTheSettings) {
  TestWindow w;
  w.document.addSample();
  qv::ViewActions* actions = w.window.viewActions();
  w.window.viewArea()->setLayoutMode(qv::ViewArea::Layout::Quad);
  qv::ViewOptions o = actions->options();
  o.grid = true;
  o.background = *qv::parseBackground("black");
  o.rotation = qv::RotationMode::Turntable;
  o.rotationStep = 5.0;
  o.spin = false;
  o.parallel = true;
  actions->setOptions(o);
  EXPECT_EQ(actions->options(), o);
  for (int i = 0; i < w.window.viewArea()->viewCount(); ++i) {
    qv::ViewController& c = w.window.viewArea()->view(i)->controller();
    EXPECT_TRUE(c.sceneRenderer().gridVisible()) << "view " << i;
    EXPECT_EQ(c.sceneRenderer().background().first, qv::Vec3(0.0)) << "view " << i;
    EXPECT_EQ(c.style()->GetRotationMode(), qv::RotationMode::Turntable) << "view " << i;
    EXPECT_EQ(c.style()->GetRotationStep(), 5.0);
    EXPECT_FALSE(c.style()->GetSpinEnabled());
    EXPECT_TRUE(c.style()->GetCameraState().parallel) << "view " << i << " starts parallel";
    EXPECT_EQ(c.viewOptions(), o);
  }
  EXPECT_TRUE(actions->gridAction()->isChecked());
  EXPECT_FALSE(actions->spinAction()->isChecked());
  EXPECT_TRUE(actions->rotationModeAction(qv::RotationMode::Turntable)->isChecked());
  EXPECT_EQ(actions->background(), "#000000");

  // The menu edits the value: Grid off.
  actions->gridAction()->trigger();
  EXPECT_FALSE(actions->options().grid);
  EXPECT_FALSE(w.window.activeView()->controller().sceneRenderer().gridVisible());

  // Kept between runs.
  QTemporaryDir dir;
  const QString ini = dir.filePath(QStringLiteral("settings.ini"));
  {
    QSettings settings(ini, QSettings::IniFormat);
    actions->writeSettings(settings);
  }
  TestWindow again;
  QSettings settings(ini, QSettings::IniFormat);
  again.window.viewActions()->readSettings(settings);
  qv::ViewOptions expected = actions->options();
  expected.parallel = false; // the projection is each view's, not a setting
  EXPECT_EQ(again.window.viewActions()->options(), expected);
}

TEST(ViewOptionsWindow, FeatureAnglePointSizeAndEdgesReachEveryViewAndAreKept) {
  TempDir dir;
  const std::string cube = dir.file("cube.off");
  writeText(cube, cubeOff(0));
  TestWindow w;
  ASSERT_TRUE(w.document.openFiles({QString::fromStdString(cube)}).isEmpty());
  w.window.viewArea()->setLayoutMode(qv::ViewArea::Layout::Quad);
  qv::ViewActions* actions = w.window.viewActions();
  EXPECT_EQ(qv::ViewOptions{}.featureAngle, 30.0) << "vtkPolyDataNormals' and MeshLab's default";
  actions->setOptions(qv::ViewOptions{});
  EXPECT_TRUE(actions->edgeAction(qv::EdgeDisplay::None)->isChecked());
  // The cube's corners split at 30 degrees: three fans each.
  auto drawnPoints = [&](int view) {
    return w.window.viewArea()
        ->view(view)
        ->controller()
        .sceneRenderer()
        .surface(0)
        ->GetNumberOfPoints();
  };
  EXPECT_EQ(drawnPoints(0), 24);
  actions->edgeAction(qv::EdgeDisplay::Feature)->trigger();
  qv::ViewOptions o = actions->options();
  EXPECT_EQ(o.edges, qv::EdgeDisplay::Feature);
  o.featureAngle = 180.0;
  o.pointSize = 7.0;
  actions->setOptions(o);
  for (int i = 0; i < w.window.viewArea()->viewCount(); ++i) {
    qv::SceneRenderer& r = w.window.viewArea()->view(i)->controller().sceneRenderer();
    EXPECT_EQ(r.edgeDisplay(), qv::EdgeDisplay::Feature) << "view " << i;
    EXPECT_EQ(r.featureAngle(), 180.0) << "view " << i;
    EXPECT_EQ(r.pointSize(), 7.0) << "view " << i;
    EXPECT_EQ(drawnPoints(i), 8) << "smooth everywhere: the cube's own vertices, view " << i;
  }
  EXPECT_TRUE(actions->edgeAction(qv::EdgeDisplay::Feature)->isChecked());
  QTemporaryDir settingsDir;
  const QString ini = settingsDir.filePath(QStringLiteral("settings.ini"));
  {
    QSettings settings(ini, QSettings::IniFormat);
    actions->writeSettings(settings);
  }
  TestWindow again;
  QSettings settings(ini, QSettings::IniFormat);
  again.window.viewActions()->readSettings(settings);
  EXPECT_EQ(again.window.viewActions()->options().featureAngle, 180.0);
  EXPECT_EQ(again.window.viewActions()->options().edges, qv::EdgeDisplay::Feature);
  EXPECT_EQ(again.window.viewActions()->options().pointSize, 7.0);
}

namespace {

// A binary PLY strip of 2 x `n` quads as triangles, bent at a right angle
// along its middle line: one crease of n + 1 vertices.
void writeFoldedStrip(const std::string& path, int n) {
  std::ofstream f(path, std::ios::binary);
  f << "ply\nformat binary_little_endian 1.0\nelement vertex " << 3 * (n + 1)
    << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << 4 * n
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (int i = 0; i <= n; ++i) {
    const float x = float(i) / float(n);
    const float p[9] = {x, 0, 0, x, 1, 0, x, 1, 1};
    f.write(reinterpret_cast<const char*>(p), sizeof p);
  }
  for (int i = 0; i < n; ++i) {
    const std::int32_t a = 3 * i, b = 3 * (i + 1);
    for (int row = 0; row < 2; ++row) {
      const std::int32_t t[2][3] = {{a + row, b + row, b + row + 1},
                                    {a + row, b + row + 1, a + row + 1}};
      for (const auto& tri : t) {
        const unsigned char three = 3;
        f.write(reinterpret_cast<const char*>(&three), 1);
        f.write(reinterpret_cast<const char*>(tri), sizeof tri);
      }
    }
  }
}

} // namespace

TEST(ViewOptionsWindow, ABigSurfaceIsDrawnFirstAndSplitBehindTheFirstFrame) {
  TempDir dir;
  const std::string strip = dir.file("strip.ply");
  const int n = 60'000; // 240k triangles: above FeatureSurface::kBackgroundFrom
  writeFoldedStrip(strip, n);
  TestWindow w;
  qv::ViewOptions o = w.window.viewActions()->options();
  o.featureAngle = qv::kDefaultFeatureAngle; // whatever an earlier window saved
  w.window.viewActions()->setOptions(o);
  ASSERT_TRUE(w.document.openFiles({QString::fromStdString(strip)}).isEmpty());
  qv::SceneRenderer& r = w.window.activeView()->controller().sceneRenderer();
  const vtkIdType vertices = 3 * (n + 1);
  ASSERT_GE(r.surface(0)->GetNumberOfPolys(), qv::FeatureSurface::kBackgroundFrom);
  // The window draws it as it is, splits on a worker, and draws the split
  // when the worker is done, with nothing else happening.
  ASSERT_TRUE(waitFor([&] { return r.surface(0)->GetNumberOfPoints() > vertices; }))
      << "the split never reached the view";
  EXPECT_EQ(r.surface(0)->GetNumberOfPoints(), vertices + n + 1) << "the crease, once copied";
  EXPECT_FALSE(r.splitsPending());
  for (vtkIdType k = 0; k <= n; k += 997) {
    EXPECT_EQ(r.sourcePoint(0, vertices + k) % 3, 1) << "copy " << k << " repeats a crease vertex";
  }
}
