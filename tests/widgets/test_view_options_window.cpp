// SPDX-License-Identifier: BSD-3-Clause
// The window's view options as one value (view/ViewOptions.h, issue 28):
// the View menu shows and edits it, every view takes it, the settings keep
// it, and an export's view takes the active view's.
#include "GuiTestUtil.h"
#include "RenderView.h"
#include "SceneRenderer.h"
#include "ViewActions.h"
#include "ViewArea.h"
#include "ViewController.h"
#include "vtkQuatviewTrackballStyle.h"

#include <QAction>
#include <QSettings>
#include <QTemporaryDir>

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
