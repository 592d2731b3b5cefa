// SPDX-License-Identifier: BSD-3-Clause
// The Colour dock's "Show only" (widgets/ThresholdBox.h, issue 30): on a
// two-material block, ticking it and giving material 2's range draws only
// that material's solid, as one undo step; a range no cell is in is
// refused in the dock, the object unchanged.
#include "BatchHarness.h"
#include "ColorDock.h"
#include "GuiTestUtil.h"
#include "SceneRenderer.h"
#include "TetraBlock.h"
#include "ThresholdBox.h"
#include "ViewController.h"

#include <vtkPolyData.h>

#include <QComboBox>
#include <QLineEdit>

using namespace qvtest;

TEST(ThresholdDock, ShowOnlyDrawsOneMaterialAndUndoes) {
  TempDir dir;
  const std::string block = dir.file("block.vtu");
  writeTetraBlock(block, [](double x, double, double) { return x; });
  TestWindow w;
  ASSERT_TRUE(w.document.openFiles({QString::fromStdString(block)}).isEmpty());
  ASSERT_TRUE(w.document.ensureAllMeshes()); // the arrays are the built mesh's
  w.window.colorDock()->show();
  w.window.colorDock()->raise();
  w.window.colorDock()->setObject(0);
  qv::ThresholdBox* box = w.window.colorDock()->threshold();
  qv::SceneRenderer& r = w.window.activeView()->controller().sceneRenderer();
  const vtkIdType whole = r.surface(0)->GetNumberOfPolys();
  ASSERT_GE(box->arrayBox()->findData(QStringLiteral("mat")), 0)
      << "the block's arrays are offered";
  box->arrayBox()->setCurrentIndex(box->arrayBox()->findData(QStringLiteral("mat")));
  box->minEdit()->setText(QStringLiteral("2"));
  box->maxEdit()->setText(QStringLiteral("2"));
  box->setChecked(true); // applies
  ASSERT_TRUE(w.document.scene().at(0).threshold.active()) << box->problem().toStdString();
  EXPECT_EQ(w.document.scene().at(0).threshold.min, 2.0);
  const vtkIdType half = r.surface(0)->GetNumberOfPolys();
  EXPECT_GT(half, 0);
  EXPECT_LT(half, whole) << "only material 2's outer surface is drawn";
  double b[6];
  r.surface(0)->GetBounds(b);
  EXPECT_NEAR(b[0], 0.0, 1e-6) << "material 2 is x >= 0";
  EXPECT_NEAR(b[1], 1.0, 1e-6);

  // A range no cell is in: refused, said, nothing changed.
  box->minEdit()->setText(QStringLiteral("7"));
  box->maxEdit()->setText(QStringLiteral("9"));
  emit box->minEdit()->editingFinished();
  EXPECT_NE(box->problem().indexOf(QStringLiteral("no value")), -1) << box->problem().toStdString();
  EXPECT_EQ(w.document.scene().at(0).threshold.min, 2.0);

  w.document.undoStack()->undo();
  EXPECT_FALSE(w.document.scene().at(0).threshold.active()) << "Undo shows the whole block again";
  EXPECT_EQ(r.surface(0)->GetNumberOfPolys(), whole);
}
