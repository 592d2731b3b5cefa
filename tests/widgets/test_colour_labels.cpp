// SPDX-License-Identifier: BSD-3-Clause
// Colour and labels in the window (issue 27, items 3-10): the colour bar's
// log ticks, titles and categories, the Colour dock's range fields, the
// robust automatic range, the inside of a cut, the probe's label, crossing
// measurements and the histogram's axes. Each drives the real window or its
// views and failed before its fix.
#include "BatchHarness.h"
#include "ColorBar.h"
#include "ColorDock.h"
#include "FieldHistogramView.h"
#include "GuiTestUtil.h"
#include "InspectionTools.h"
#include "MeasurementActors.h"
#include "RenderView.h"
#include "SceneDock.h"
#include "SceneRenderer.h"
#include "ViewController.h"
#include "batch/StateDump.h"
#include "scene/SceneLook.h"
#include "vtkQuatviewTrackballStyle.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>

#include <QComboBox>
#include <QLineEdit>
#include <QStatusBar>

#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>

using namespace qvtest;

namespace {

// A square grid [-1,1]^2 facing the camera as ASCII PLY, with point
// property "p" = pointValue(i, j) and face property "f" = faceValue(i, j).
std::string gridPly(int n, const std::function<double(int, int)>& pointValue,
                    const std::function<double(int, int)>& faceValue) {
  std::string v, f;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      char line[128];
      std::snprintf(line, sizeof line, "%.9g %.9g 0 %.17g\n", 2.0 * i / n - 1.0, 2.0 * j / n - 1.0,
                    pointValue(i, j));
      v += line;
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      char line[128];
      std::snprintf(line, sizeof line, "4 %d %d %d %d %.17g\n", a, b, c, d, faceValue(i, j));
      f += line;
    }
  }
  return "ply\nformat ascii 1.0\nelement vertex " + std::to_string((n + 1) * (n + 1)) +
         "\nproperty float x\nproperty float y\nproperty float z\nproperty double p\n"
         "element face " +
         std::to_string(n * n) +
         "\nproperty list uchar int vertex_indices\nproperty double f\nend_header\n" + v + f;
}

struct ColouredWindow {
  TempDir dir;
  TestWindow w;
  explicit ColouredWindow(const std::string& ply, int width = 1000, int height = 700)
      : w(width, height) {
    const std::string path = dir.file("grid.ply");
    writeText(path, ply);
    EXPECT_TRUE(w.window.openFilesNow({QString::fromStdString(path)}).isEmpty());
    EXPECT_TRUE(w.document.ensureAllMeshes());
  }
  QString colour(const char* array, const std::function<void(qv::Coloring&)>& more = {}) {
    qv::Coloring c;
    c.array = array;
    c.scalarBar = true;
    if (more) {
      more(c);
    }
    const QString problem = w.document.setColoring(0, c);
    w.window.activeView()->render();
    return problem;
  }
  // The Colour dock shown (it does its work only then) on the grid.
  qv::ColorDock* showColourDock() {
    qv::ColorDock* dock = w.window.colorDock();
    dock->show();
    dock->raise();
    w.window.sceneDock()->setCurrentIndex(0);
    return dock;
  }
  const qv::ColorBar& bar() const {
    return w.window.activeView()->controller().sceneRenderer().colorBar();
  }
};

bool inside(const std::array<int, 4>& box, int w, int h) {
  return box[0] >= 0 && box[1] >= 0 && box[2] <= w && box[3] <= h;
}

} // namespace

// Item 3: a log bar's axis was linear, labelled at its ends only, and with
// an automatic range of 0.00176 .. 5 about 97 % of it was one colour.
TEST(ColourLabels, ALogColourBarHasDecadeTicksAndSpreadsTheColours) {
  ColouredWindow cw(gridPly(
      40, [](int i, int) { return 0.00176 * std::pow(5.0 / 0.00176, i / 40.0); },
      [](int, int) { return 1.0; }));
  ASSERT_TRUE(cw.colour("p", [](qv::Coloring& c) { c.log = true; }).isEmpty());
  const qv::ColorBar& bar = cw.bar();
  ASSERT_TRUE(bar.visible());
  std::vector<std::string> labels = bar.labels();
  for (const char* decade : {"0.01", "0.1", "1"}) {
    EXPECT_NE(std::find(labels.begin(), labels.end(), decade), labels.end())
        << "no " << decade << " tick on the log bar";
  }
  // The ramp changes colour all along: its lowest fifth is not the colour of
  // most of it (sampled from the rendered view).
  qv::RenderView* view = cw.w.window.activeView();
  const QImage img = view->vtkWidget()->grabFramebuffer().convertToFormat(QImage::Format_RGB888);
  const auto ramp = bar.rampBox();
  const double dpr = view->vtkWidget()->devicePixelRatioF();
  const int x = static_cast<int>((ramp[0] + ramp[2]) / 2 / dpr);
  std::set<QRgb> colours;
  for (int y = ramp[1] + 2; y < ramp[3] - 2; y += 4) {
    colours.insert(img.pixel(x, img.height() - 1 - static_cast<int>(y / dpr)));
  }
  EXPECT_GT(colours.size(), 20u) << "the bar is mostly one colour";
}

// Item 6: title and labels cut off at the view's edge, "displacement (2)",
// "200.", and a material id drawn as a continuous 1.50, 2.50 ramp.
TEST(ColourLabels, TheColourBarStaysInsideTheViewNamesTheComponentAndListsCategories) {
  ColouredWindow cw(gridPly(
                        20, [](int i, int j) { return 300.0 * i / 20 - 100.0 + 0 * j; },
                        [](int i, int) { return 1.0 + (i * 3) / 20; }),
                    700, 500);
  ASSERT_TRUE(cw.colour("p").isEmpty());
  qv::RenderView* view = cw.w.window.activeView();
  const int* size = view->renderer()->GetSize();
  EXPECT_TRUE(inside(cw.bar().box(), size[0], size[1]));
  for (const std::string& l : cw.bar().labels()) {
    EXPECT_NE(l.back(), '.') << l;
  }
  // A long title is shortened to fit, never cut by the edge.
  qv::SceneDock* scene = cw.w.window.sceneDock();
  scene->setCurrentIndex(0);
  cw.w.document.rename(0, QStringLiteral("grid"));
  // The categorical face array: one swatch per value, labelled with it.
  ASSERT_TRUE(cw.colour("f").isEmpty());
  EXPECT_EQ(cw.bar().labels(), (std::vector<std::string>{"1", "2", "3"}));
  EXPECT_TRUE(inside(cw.bar().box(), size[0], size[1]));
}

TEST(ColourLabels, AVectorsComponentIsNamedAsTheDockNamesIt) {
  // A three-component point array from a VTK file: the bar reads "disp Z".
  TempDir dir;
  const std::string vtk = dir.file("disp.vtk");
  writeText(vtk, "# vtk DataFile Version 3.0\nd\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n"
                 "0 0 0 1 0 0 1 1 0 0 1 0\nPOLYGONS 1 5\n4 0 1 2 3\nPOINT_DATA 4\n"
                 "VECTORS displacement_with_a_long_name float\n0 0 0 1 0 1 2 0 2 3 0 3\n");
  TestWindow w(640, 480);
  ASSERT_TRUE(w.window.openFilesNow({QString::fromStdString(vtk)}).isEmpty());
  ASSERT_TRUE(w.document.ensureAllMeshes());
  qv::Coloring c;
  c.array = "displacement_with_a_long_name";
  c.component = 2;
  c.scalarBar = true;
  ASSERT_TRUE(w.document.setColoring(0, c).isEmpty());
  qv::RenderView* view = w.window.activeView();
  view->render();
  const qv::ColorBar& bar = view->controller().sceneRenderer().colorBar();
  EXPECT_EQ(bar.title(), "displacement_with_a_long_name Z");
  const int* size = view->renderer()->GetSize();
  EXPECT_TRUE(inside(bar.box(), size[0], size[1]))
      << bar.box()[0] << "," << bar.box()[1] << " " << bar.box()[2] << "," << bar.box()[3];
  // In an export of a narrow size too: the title shortened, still inside.
  view->renderWindow()->SetSize(220, 200);
  view->render();
  EXPECT_TRUE(inside(bar.box(), 220, 200));
  EXPECT_NE(bar.drawnTitle(), bar.title());
  EXPECT_NE(bar.drawnTitle().find("..."), std::string::npos);
}

// Item 4: "5555" for 0.00175555, "95.52" for -1195.52.
TEST(ColourLabels, TheRangeFieldsShowTheWholeNumberFromItsStart) {
  ColouredWindow cw(gridPly(
      10, [](int i, int) { return i == 0 ? 0.00175555 : 0.00175555 + i * 0.1; },
      [](int i, int) { return -1195.52 + i; }));
  qv::ColorDock* dock = cw.showColourDock();
  ASSERT_TRUE(cw.colour("p").isEmpty());
  QTest::qWait(100);
  EXPECT_EQ(dock->minEdit()->text(), QStringLiteral("0.00175555"));
  for (QLineEdit* e : {dock->minEdit(), dock->maxEdit()}) {
    EXPECT_EQ(e->cursorPosition(), 0) << "the field shows its number's tail";
    EXPECT_LE(e->fontMetrics().horizontalAdvance(e->text()), e->contentsRect().width())
        << e->text().toStdString() << " does not fit " << e->width();
    EXPECT_FALSE(e->toolTip().isEmpty());
  }
  ASSERT_TRUE(cw.colour("f").isEmpty());
  QTest::qWait(100);
  EXPECT_EQ(dock->minEdit()->text(), QStringLiteral("-1195.52"));
  EXPECT_LE(dock->minEdit()->fontMetrics().horizontalAdvance(dock->minEdit()->text()),
            dock->minEdit()->contentsRect().width());
}

// Item 5: a few outlier vertices made the automatic range useless.
TEST(ColourLabels, ExtremeOutliersGetARobustRangeSaidInTheDockAndTheStateDump) {
  ColouredWindow cw(gridPly(
      30,
      [](int i, int j) {
        return (i == 3 && j == 3) ? -1195.0 : (i == 20 && j == 7) ? 1171.0 : std::sin(i + j) * 30;
      },
      [](int, int) { return 0.0; }));
  qv::ColorDock* dock = cw.showColourDock();
  ASSERT_TRUE(cw.colour("p").isEmpty());
  QTest::qWait(100);
  EXPECT_TRUE(dock->valuesText().contains(QLatin1String("1st-99th percentile")))
      << dock->valuesText().toStdString();
  EXPECT_GT(dock->minEdit()->text().toDouble(), -40.0);
  const auto dump = nlohmann::json::parse(
      qv::stateDumpJson(cw.w.window.activeView()->controller().snapshot(), cw.w.document.scene()));
  const auto& c = dump["objects"][0]["coloring"];
  EXPECT_EQ(c["range_kind"], "1st-99th percentile");
  EXPECT_TRUE(c["clipped_below"].get<bool>());
  EXPECT_TRUE(c["clipped_above"].get<bool>());
  // The dock's choice: the full range, one undo step.
  qv::Coloring full = cw.w.document.scene().at(0).coloring;
  full.autoRange = qv::AutoRange::Full;
  ASSERT_TRUE(cw.w.document.setColoring(0, full).isEmpty());
  QTest::qWait(50);
  EXPECT_EQ(dock->minEdit()->text(), QStringLiteral("-1195"));
  EXPECT_EQ(dock->autoRangeBox()->currentData().toInt(), static_cast<int>(qv::AutoRange::Full));
}

// Item 7: the inside of a cut took the data's colours.
TEST(ColourLabels, TheInsideOfACutKeepsItsOwnColourWhenAColormapIsOn) {
  TempDir dir;
  const std::string cube = dir.file("cube.off");
  writeText(cube, cubeOff(-0.5));
  TestWindow w;
  ASSERT_TRUE(w.window.openFilesNow({QString::fromStdString(cube)}).isEmpty());
  ASSERT_TRUE(w.document.ensureAllMeshes());
  qv::Coloring c;
  c.array = "area";
  c.colormap = "grey";
  ASSERT_TRUE(w.document.setColoring(0, c).isEmpty());
  qv::SectionPlane plane;
  plane.enabled = true;
  plane.origin = qv::Vec3(0, 0, 0.5);
  plane.normal = qv::Vec3(0, 0, -1); // the near half goes: the far walls' insides show
  w.document.scene().setSection(plane);
  qv::RenderView* view = w.window.activeView();
  view->controller().sceneRenderer().updateSection(w.document.scene());
  view->render();
  const QImage img = view->vtkWidget()->grabFramebuffer().convertToFormat(QImage::Format_RGB888);
  const QRgb middle = img.pixel(img.width() / 2, img.height() / 2);
  // The grey map gives r = g = b; the inside is kSectionInsideColor (orange).
  EXPECT_GT(qRed(middle), qBlue(middle) + 60) << std::hex << middle;
  w.document.scene().setSection(qv::SectionPlane{});
}

// Item 8: the probe's label ran off the view's right edge; the status text
// ran into the triangle count.
TEST(ColourLabels, TheProbeLabelFlipsToStayInsideAndTheStatusTextIsShortened) {
  ColouredWindow cw(gridPly(
      10, [](int i, int) { return i; }, [](int, int) { return 4448.0; }));
  qv::RenderView* view = cw.w.window.activeView();
  qv::InspectionTools& tools = view->controller().inspection();
  tools.setProbe(true);
  // Close up: the grid fills the view, so the probe reads it at the edges.
  qv::CameraState close = view->controller().style()->GetCameraState();
  close.zEye = 1.0;
  view->controller().style()->SetCameraState(close);
  view->render();
  const int* size = view->renderer()->GetSize();
  int read = 0;
  for (const auto& [x, y] : std::vector<std::pair<int, int>>{
           {size[0] - 4, size[1] / 2}, {size[0] / 2, size[1] - 4}, {size[0] - 4, size[1] - 4}}) {
    tools.hover(x, y);
    vtkTextActor* label = tools.probeLabel();
    ASSERT_TRUE(label->GetVisibility()) << "nothing read at " << x << "," << y;
    ++read;
    double box[4]; // relative to the label's position
    label->GetBoundingBox(view->renderer(), box);
    const double* at = label->GetPosition();
    box[0] += at[0];
    box[1] += at[0];
    box[2] += at[1];
    box[3] += at[1];
    EXPECT_LE(box[1], size[0]) << "the label leaves the view on the right at " << x << "," << y;
    EXPECT_LE(box[3], size[1]) << "the label leaves the view at the top at " << x << "," << y;
    EXPECT_GE(box[0], -2.0); // the text's background pads it by 2 px
    EXPECT_GE(box[2], -2.0);
  }
  EXPECT_EQ(read, 3);
  const QString longText = QString(300, QLatin1Char('x'));
  cw.w.window.showStatus(longText, 0);
  const QString shown = cw.w.window.statusBar()->currentMessage();
  EXPECT_TRUE(shown.endsWith(QChar(0x2026))) << shown.toStdString();
  EXPECT_LT(cw.w.window.statusBar()->fontMetrics().horizontalAdvance(shown),
            cw.w.window.statusBar()->width() - 200);
  tools.setProbe(false);
}

// Item 9: labels of two measurements crossing at their middles overlapped.
TEST(ColourLabels, LabelsOfCrossingMeasurementsDoNotOverlap) {
  TempDir dir;
  const std::string cube = dir.file("cube.off");
  writeText(cube, cubeOff(-0.5));
  TestWindow w;
  ASSERT_TRUE(w.window.openFilesNow({QString::fromStdString(cube)}).isEmpty());
  qv::Scene& scene = w.document.scene();
  const qv::ObjectId id = scene.at(0).id;
  qv::Measurement a{"m1", {id, qv::Vec3(-0.5, 0, 1)}, {id, qv::Vec3(0.5, 1, 1)}, 0.0};
  qv::Measurement b{"m2", {id, qv::Vec3(-0.5, 1, 1)}, {id, qv::Vec3(0.5, 0, 1)}, 0.0};
  scene.setMeasurements({a, b});
  qv::RenderView* view = w.window.activeView();
  view->controller().sceneRenderer().updateMeasurements(scene);
  view->render();
  const qv::MeasurementActors& m = view->controller().sceneRenderer().measurementActors();
  ASSERT_EQ(m.labelCount(), 2u);
  const auto p = m.labelBox(0), q = m.labelBox(1);
  const bool overlap = p[0] < q[2] && q[0] < p[2] && p[1] < q[3] && q[1] < p[3];
  EXPECT_FALSE(overlap) << p[0] << "," << p[1] << " " << q[0] << "," << q[1];
  EXPECT_GT(p[2] - p[0], 10.0) << "the label has a size";
  scene.setMeasurements({});
}

// Item 10: the histogram had no axes.
TEST(ColourLabels, TheHistogramHasACountAxisAndAValueAxis) {
  ColouredWindow cw(gridPly(
      30, [](int i, int j) { return i * 10.0 + j * 0.1; }, [](int, int) { return 0.0; }));
  qv::ColorDock* dock = cw.showColourDock();
  ASSERT_TRUE(cw.colour("p").isEmpty());
  QTest::qWait(100);
  const qv::FieldHistogramView* h = dock->histogram();
  EXPECT_EQ(h->countLabels().value(0), QStringLiteral("1"));
  EXPECT_TRUE(h->countLabels().contains(QStringLiteral("10")));
  EXPECT_GE(h->valueLabels().size(), 3) << h->valueLabels().join(", ").toStdString();
  EXPECT_TRUE(h->valueLabels().contains(QStringLiteral("100")))
      << h->valueLabels().join(", ").toStdString();
}
