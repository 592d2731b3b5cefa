// SPDX-License-Identifier: BSD-3-Clause
// Colouring by a field in the window (issue 15), driven by real X input
// (xdotool): a PLY with a property opens, the Colour dock's chooser colours
// it by that property (the view shows the map's ends at the field's ends),
// the colormap, a fixed range and the colour bar are set from the dock, the
// histogram counts every vertex, and undo returns to the solid colour.
// Screenshots under build/tests/journey/colour-*.png.
#include "ColorBar.h"
#include "ColorDock.h"
#include "FieldHistogramView.h"
#include "JourneyUtil.h"
#include "RampMesh.h"
#include "SceneRenderer.h"
#include "ViewActions.h"
#include "ViewController.h"

#include <QCheckBox>
#include <QComboBox>
#include <QLineEdit>
#include <QTemporaryDir>
#include <QUndoStack>

#include <fstream>
#include <numeric>

using namespace qvtest;

namespace {

// The leftmost and rightmost pixels of the middle row that are not the
// background (it is grey: r, g and b within a few steps of each other).
std::pair<QRgb, QRgb> rowEnds(const QImage& img) {
  const int y = img.height() / 2;
  int first = -1, last = -1;
  for (int x = 0; x < img.width() * 3 / 4; ++x) {
    const QRgb p = img.pixel(x, y);
    const int spread =
        std::max({qRed(p), qGreen(p), qBlue(p)}) - std::min({qRed(p), qGreen(p), qBlue(p)});
    if (spread > 40) {
      first = first < 0 ? x : first;
      last = x;
    }
  }
  EXPECT_GT(last - first, 50) << "no coloured square in the view";
  return {img.pixel(std::max(first + 2, 0), y), img.pixel(std::max(last - 2, 0), y)};
}

// Picks `text` in a combo box the way a user does: click it, then arrow
// keys to the item and Return.
bool choose(QComboBox* box, const QString& text) {
  const int want = box->findText(text);
  if (want < 0 || !XDo::click(box, box->rect().center())) {
    return false;
  }
  QTest::qWait(300);
  const int steps = want - box->currentIndex();
  for (int i = 0; i < std::abs(steps); ++i) {
    XDo::key(steps > 0 ? QStringLiteral("Down") : QStringLiteral("Up"));
  }
  XDo::key(QStringLiteral("Return"));
  return waitFor([&] { return box->currentText() == text; }, 3000);
}

} // namespace

TEST(WindowJourney, ColourDockColoursByAFieldWithMapRangeBarAndUndo) {
  REQUIRE_XDOTOOL();
  QTemporaryDir dir;
  const std::string path = dir.filePath(QStringLiteral("ramp.ply")).toStdString();
  std::ofstream(path) << rampPly({12});
  TestWindow w(1280, 860);
  w.window.viewActions()->spinAction()->setChecked(false);
  ASSERT_TRUE(w.document.openFiles({QString::fromStdString(path)}).isEmpty());
  ASSERT_TRUE(XDo::focus(&w.window));
  qv::ColorDock* dock = w.window.colorDock();
  ASSERT_NE(dock, nullptr);
  dock->show();
  dock->raise();
  QTest::qWait(200);
  const qv::Scene& scene = w.document.scene();
  qv::RenderView* view = w.window.activeView();

  const int base = w.document.undoStack()->index(); // after the open

  // 1. Colour by t from the chooser: viridis from the left edge to the right.
  ASSERT_TRUE(choose(dock->arrayBox(), QStringLiteral("t (point)")));
  ASSERT_TRUE(waitFor([&] { return scene.at(0).coloring.active(); }, 3000));
  EXPECT_EQ(scene.at(0).coloring.array, "t");
  EXPECT_NE(dock->valuesText().indexOf(QStringLiteral("Values 0 .. 1")), -1)
      << dock->valuesText().toStdString();
  QTest::qWait(200);
  const auto [left, right] = rowEnds(viewImage(view));
  shot(w.window, "colour-1-viridis");
  EXPECT_NEAR(qRed(left), 68, 12); // viridis(0) = (68, 1, 84)
  EXPECT_NEAR(qBlue(left), 84, 12);
  EXPECT_NEAR(qRed(right), 253, 12); // viridis(1) = (253, 231, 37)
  EXPECT_NEAR(qGreen(right), 231, 12);
  // The histogram counts every vertex once.
  const auto& counts = dock->histogram()->counts();
  EXPECT_EQ(std::accumulate(counts.begin(), counts.end(), std::size_t{0}), 13u * 13u);

  // 2. The colormap: grey, black to white.
  ASSERT_TRUE(choose(dock->colormapBox(), QStringLiteral("grey")));
  ASSERT_TRUE(waitFor([&] { return scene.at(0).coloring.colormap == "grey"; }, 3000));
  QTest::qWait(200);
  const QImage grey = viewImage(view);
  // Right of the middle (t about 0.75): a light grey, r = g = b.
  const QRgb g = grey.pixel(grey.width() / 2 + 60, grey.height() / 2);
  EXPECT_NEAR(qRed(g), qGreen(g), 3);
  EXPECT_NEAR(qGreen(g), qBlue(g), 3);
  EXPECT_GT(qRed(g), 150);

  // 3. A fixed range typed in: 0.5 .. 1 makes the left half black.
  ASSERT_TRUE(XDo::click(dock->automaticBox(), QPoint(8, dock->automaticBox()->height() / 2)));
  ASSERT_TRUE(waitFor([&] { return !dock->automaticBox()->isChecked(); }, 3000));
  ASSERT_TRUE(XDo::click(dock->minEdit(), dock->minEdit()->rect().center()));
  XDo::key(QStringLiteral("ctrl+a"));
  XDo::type(QStringLiteral("0.5"));
  XDo::key(QStringLiteral("Tab"));
  ASSERT_TRUE(waitFor(
      [&] {
        const auto& r = scene.at(0).coloring.range;
        return r && (*r)[0] == 0.5 && (*r)[1] == 1.0;
      },
      3000));
  QTest::qWait(200);
  const QImage ranged = viewImage(view);
  const QPoint centre(ranged.width() / 2, ranged.height() / 2);
  // Left of the middle t < 0.5: the low end, black.
  const QRgb leftHalf = ranged.pixel(centre.x() - 40, centre.y());
  EXPECT_LT(qRed(leftHalf) + qGreen(leftHalf) + qBlue(leftHalf), 3 * 12);
  shot(w.window, "colour-2-grey-range");

  // 4. The colour bar.
  ASSERT_TRUE(XDo::click(dock->scalarBarBox(), QPoint(8, dock->scalarBarBox()->height() / 2)));
  ASSERT_TRUE(waitFor([&] { return scene.at(0).coloring.scalarBar; }, 3000));
  const qv::ColorBar& bar = view->controller().sceneRenderer().colorBar();
  EXPECT_TRUE(bar.visible());
  EXPECT_EQ(bar.title(), "t");
  shot(w.window, "colour-3-bar");

  // 5. Undo, step by step, back to the solid colour.
  QUndoStack* undo = w.document.undoStack();
  // colour by, colormap, the range fixed (at the values'), then typed, the bar
  EXPECT_EQ(undo->index() - base, 5);
  while (undo->index() > base) {
    undo->undo();
  }
  EXPECT_FALSE(scene.at(0).coloring.active());
  EXPECT_EQ(dock->arrayBox()->currentText(), QStringLiteral("Solid colour"));
  EXPECT_FALSE(bar.visible());
  w.document.undoStack()->setClean();
}
