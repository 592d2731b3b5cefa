// SPDX-License-Identifier: BSD-3-Clause
// Level of detail while dragging (issue: interaction stays fluid on big
// meshes): during a drag a big mesh is drawn with its proxy, the frame after
// the release is the full mesh again, pixel for pixel, and small meshes are
// never simplified. In-process, through the real interactor and style.
#include "LevelOfDetail.h"
#include "OffscreenView.h"
#include "SceneMeshes.h"
#include "SceneRenderer.h"
#include "SurfaceColoring.h"
#include "TestShapes.h"
#include "ViewController.h"
#include "WindowPixels.h"
#include "mesh/MeshBridge.h"
#include "mesh/Primitives.h"
#include "scene/Scene.h"
#include "scene/SceneColoring.h"
#include "vtkQuatviewTrackballStyle.h"

#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>

#include <chrono>
#include <gtest/gtest.h>
#include <thread>
#include <vector>

namespace {

constexpr int kW = 400, kH = 300;

std::vector<unsigned char> grab(vtkRenderWindow* w) {
  return qvtest::windowPixels(w);
}

// Pixels that are not the background's gradient, as a mask.
std::vector<bool> silhouette(const std::vector<unsigned char>& rgb,
                             const std::vector<unsigned char>& empty) {
  std::vector<bool> m(rgb.size() / 3);
  for (std::size_t i = 0; i < m.size(); ++i) {
    int d = 0;
    for (int c = 0; c < 3; ++c) {
      d = std::max(d, std::abs(int(rgb[3 * i + c]) - int(empty[3 * i + c])));
    }
    m[i] = d > 6;
  }
  return m;
}

double agreement(const std::vector<bool>& a, const std::vector<bool>& b) {
  std::size_t same = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    same += a[i] == b[i];
  }
  return static_cast<double>(same) / static_cast<double>(a.size());
}

struct Fixture {
  qv::Scene scene;
  qv::OffscreenView view{kW, kH};
  std::vector<unsigned char> empty;
  explicit Fixture(qv::PolyMesh mesh, qv::FieldList fields = {}, bool colorsFromFile = false) {
    empty = grab(view.window()); // the background alone
    qvtest::addWithArrays(scene, "big", std::move(mesh), std::move(fields), colorsFromFile);
    view.controller().syncScene(scene);
    view.render();
  }
  qv::SceneRenderer& renderer() { return view.controller().sceneRenderer(); }
  void send(unsigned long event, int x, int y) {
    view.interactor()->SetEventInformation(x, y, 0, 0, 0, 0, nullptr);
    view.interactor()->InvokeEvent(event, nullptr);
  }
};

TEST(LevelOfDetail, ABigMeshIsDrawnWithItsProxyWhileDraggingAndInFullAfter) {
  Fixture f(qvtest::makeTorus(900, 300, 1.0, 0.35)); // 540k triangles
  // A drag that ends at rest: a release right after a move would spin (the
  // spin's own frames are the next test).
  f.view.controller().style()->SetSpinEnabled(false);
  vtkPolyData* full = f.renderer().surface(0); // the view's copy of the surface
  ASSERT_GT(qv::drawnTriangles(full), qv::SceneRenderer::kDefaultLodThreshold);
  EXPECT_EQ(f.renderer().drawn(0), full);

  f.send(vtkCommand::LeftButtonPressEvent, 200, 150);
  EXPECT_TRUE(f.renderer().interacting());
  vtkPolyData* proxy = f.renderer().drawn(0);
  ASSERT_NE(proxy, full);
  const vtkIdType proxyTriangles = qv::drawnTriangles(proxy);
  std::cout << "[          ] proxy: " << proxyTriangles << " of " << qv::drawnTriangles(full)
            << " triangles\n";
  EXPECT_LE(proxyTriangles, qv::SceneRenderer::kDefaultLodBudget * 5 / 4);
  EXPECT_GE(proxyTriangles, qv::SceneRenderer::kDefaultLodBudget / 8);

  f.send(vtkCommand::MouseMoveEvent, 240, 170); // renders a frame with the proxy
  const auto moving = grab(f.view.window());
  EXPECT_EQ(f.renderer().drawn(0), proxy);

  f.send(vtkCommand::LeftButtonReleaseEvent, 240, 170);
  EXPECT_FALSE(f.renderer().interacting());
  EXPECT_EQ(f.renderer().drawn(0), full);
  const auto still = grab(f.view.window()); // the style's closing render

  // The same camera with level of detail off: the frame after the release is it.
  f.renderer().setLodThreshold(0);
  f.view.render();
  EXPECT_EQ(still, grab(f.view.window())) << "the frame after release is not full resolution";

  // The proxy shows the same shape to within a few pixels.
  const double a = agreement(silhouette(moving, f.empty), silhouette(still, f.empty));
  std::cout << "[          ] proxy silhouette agrees on " << 100.0 * a << "% of the pixels\n";
  EXPECT_GT(a, 0.98);
}

TEST(LevelOfDetail, ASpinDrawsTheProxyAndItsStillFrameIsFull) {
  Fixture f(qvtest::makeTorus(900, 300, 1.0, 0.35));
  vtkQuatviewTrackballStyle* style = f.view.controller().style();
  double now = 10.0; // the style's clock: the release is surely "while moving"
  style->SetClock([&now] { return now; });
  vtkPolyData* full = f.renderer().surface(0); // the view's copy of the surface
  f.send(vtkCommand::LeftButtonPressEvent, 200, 150);
  now += 0.01;
  f.send(vtkCommand::MouseMoveEvent, 230, 160);
  now += 0.01;
  f.send(vtkCommand::LeftButtonReleaseEvent, 230, 160);
  ASSERT_TRUE(style->IsSpinning());
  EXPECT_TRUE(f.renderer().interacting()) << "a spin draws like a drag";
  int timer = style->GetAnimationTimerId();
  now += 0.016;
  f.view.interactor()->InvokeEvent(vtkCommand::TimerEvent, &timer);
  EXPECT_NE(f.renderer().drawn(0), full);
  // Any key stops it: the still frame is the full mesh.
  f.view.interactor()->SetEventInformation(200, 150, 0, 0, 0, 0, "Shift_L");
  f.view.interactor()->InvokeEvent(vtkCommand::KeyPressEvent, nullptr);
  EXPECT_FALSE(style->IsSpinning());
  EXPECT_FALSE(f.renderer().interacting());
  EXPECT_EQ(f.renderer().drawn(0), full);
  const auto still = grab(f.view.window());
  f.renderer().setLodThreshold(0);
  f.view.render();
  EXPECT_EQ(still, grab(f.view.window())) << "the frame after the spin is not full resolution";
}

TEST(LevelOfDetail, SmallMeshesAndLevelOfDetailOffAreNeverSimplified) {
  Fixture small(qvtest::makeTorus(120, 60, 1.0, 0.35));
  small.send(vtkCommand::LeftButtonPressEvent, 200, 150);
  EXPECT_EQ(small.renderer().drawn(0), small.renderer().surface(0));
  small.send(vtkCommand::LeftButtonReleaseEvent, 200, 150);

  Fixture big(qvtest::makeTorus(900, 300, 1.0, 0.35));
  big.renderer().setLodThreshold(0);
  big.send(vtkCommand::RightButtonPressEvent, 200, 150);
  EXPECT_EQ(big.renderer().drawn(0), big.renderer().surface(0));
  big.send(vtkCommand::RightButtonReleaseEvent, 200, 150);
}

TEST(LevelOfDetail, ChangedGeometryGetsANewProxy) {
  Fixture f(qvtest::makeTorus(900, 300, 1.0, 0.35));
  f.send(vtkCommand::LeftButtonPressEvent, 200, 150);
  double before[6];
  f.renderer().drawn(0)->GetBounds(before);
  f.send(vtkCommand::LeftButtonReleaseEvent, 200, 150);
  // What a bake does: new vertex positions in the same polydata.
  vtkPolyData* scenePoly = f.scene.at(0).polyData;
  vtkPoints* pts = scenePoly->GetPoints();
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i) {
    double p[3];
    pts->GetPoint(i, p);
    pts->SetPoint(i, 2.0 * p[0], p[1], p[2]);
  }
  pts->Modified();
  scenePoly->Modified();
  f.send(vtkCommand::LeftButtonPressEvent, 200, 150);
  double after[6];
  f.renderer().drawn(0)->GetBounds(after);
  f.send(vtkCommand::LeftButtonReleaseEvent, 200, 150);
  EXPECT_NEAR(after[1] - after[0], 2.0 * (before[1] - before[0]), 0.05 * (before[1] - before[0]));
}

} // namespace

// A big mesh coloured by a field keeps its colours in a drag: the proxy
// carries the values as cell data and its mapper maps them through the same
// transfer function, so the moving frame is as colourful as the still one.
TEST(LevelOfDetail, AColouredMeshKeepsItsColoursOnTheProxy) {
  qv::PolyMesh torus = qvtest::makeTorus(900, 300, 1.0, 0.35);
  qv::FieldArray height{"height", qv::FieldAssociation::Point, 1, {}};
  for (const auto vh : torus.vertices()) {
    height.values.push_back(torus.point(vh)[0]);
  }
  Fixture f(std::move(torus), {height});
  qv::Coloring c;
  c.array = "height";
  c.colormap = "coolwarm";
  ASSERT_EQ(qv::setColoring(f.scene, 0, c), "");
  f.view.controller().updateObject(0);
  f.view.controller().style()->SetSpinEnabled(false);
  f.view.render();
  // Blue on one side, red on the other: count the strongly coloured pixels.
  auto colourful = [](const std::vector<unsigned char>& rgb) {
    int blue = 0, red = 0;
    for (std::size_t i = 0; i + 2 < rgb.size(); i += 3) {
      blue += rgb[i + 2] > rgb[i] + 60 ? 1 : 0;
      red += rgb[i] > rgb[i + 2] + 60 ? 1 : 0;
    }
    return std::make_pair(blue, red);
  };
  const auto still = colourful(grab(f.view.window()));
  f.send(vtkCommand::LeftButtonPressEvent, 200, 150);
  vtkPolyData* proxy = f.renderer().drawn(0);
  ASSERT_NE(proxy, f.renderer().surface(0));
  EXPECT_NE(proxy->GetCellData()->GetArray(qv::SurfaceColoring::kArrayName), nullptr);
  f.send(vtkCommand::MouseMoveEvent, 201, 150);
  const auto moving = colourful(grab(f.view.window()));
  f.send(vtkCommand::LeftButtonReleaseEvent, 201, 150);
  EXPECT_GT(still.first, 1000);
  EXPECT_GT(still.second, 1000);
  EXPECT_GT(moving.first, still.first / 2) << "the proxy lost the blue end";
  EXPECT_GT(moving.second, still.second / 2) << "the proxy lost the red end";
}

// A mesh with colours from its file, coloured by a field and back to none:
// the file's colours are drawn again as they are (not through the map).
TEST(LevelOfDetail, FileColoursComeBackAfterAFieldColouring) {
  qv::PolyMesh torus = qvtest::makeTorus(60, 30, 1.0, 0.35);
  torus.request_vertex_colors();
  qv::FieldArray x{"x", qv::FieldAssociation::Point, 1, {}};
  for (const auto vh : torus.vertices()) {
    torus.set_color(vh, qv::PolyMesh::Color(230, 20, 20));
    x.values.push_back(torus.point(vh)[0]);
  }
  Fixture f(std::move(torus), {x}, true);
  auto reddish = [](const std::vector<unsigned char>& rgb) {
    int n = 0;
    for (std::size_t i = 0; i + 2 < rgb.size(); i += 3) {
      n += rgb[i] > 3 * rgb[i + 1] + 20 && rgb[i] > 3 * rgb[i + 2] + 20 ? 1 : 0;
    }
    return n;
  };
  f.view.controller().updateObject(0);
  f.view.render();
  const int before = reddish(grab(f.view.window()));
  ASSERT_GT(before, 1000) << "the file's red is not drawn";
  qv::Coloring c;
  c.array = "x";
  c.colormap = "grey";
  ASSERT_EQ(qv::setColoring(f.scene, 0, c), "");
  f.view.controller().updateObject(0);
  f.view.render();
  EXPECT_LT(reddish(grab(f.view.window())), before / 10) << "grey map, yet red";
  ASSERT_EQ(qv::setColoring(f.scene, 0, qv::Coloring{}), "");
  f.view.controller().updateObject(0);
  f.view.render();
  EXPECT_GT(reddish(grab(f.view.window())), before * 9 / 10) << "the file's colours did not return";
}

// As the window's views do: the proxy is made on a worker after a frame, a
// drag before it is ready draws the full mesh (no wait), and a later drag
// draws the proxy without making one.
// What a drag draws while the proxy is made: vertices only, a sample of the
// full mesh's points within the budget.
void expectPointSample(vtkPolyData* drawn, vtkPolyData* full) {
  ASSERT_NE(drawn, nullptr);
  EXPECT_NE(drawn, full) << "a drag drew the full mesh while the proxy was made";
  EXPECT_EQ(drawn->GetNumberOfPolys(), 0);
  EXPECT_GT(drawn->GetNumberOfVerts(), 1000);
  EXPECT_LE(drawn->GetNumberOfVerts(), qv::SceneRenderer::kDefaultLodBudget / 4);
  EXPECT_NE(drawn->GetPointData()->GetNormals(), nullptr) << "the sample is unlit";
}

TEST(LevelOfDetail, InTheBackgroundTheFirstDragDoesNotWaitForTheProxy) {
  Fixture f(qvtest::makeTorus(900, 300, 1.0, 0.35));
  f.view.controller().style()->SetSpinEnabled(false);
  vtkPolyData* full = f.renderer().surface(0); // the view's copy of the surface
  f.renderer().setBackgroundProxies(true);
  EXPECT_FALSE(f.renderer().proxyPending(0));
  f.view.render(); // the frame after which the proxy is made
  ASSERT_TRUE(f.renderer().proxyPending(0));
  f.send(vtkCommand::LeftButtonPressEvent, 200, 150);
  // Neither waits for the proxy nor draws the full mesh: a point sample.
  expectPointSample(f.renderer().drawn(0), full);
  f.send(vtkCommand::MouseMoveEvent, 240, 170);
  expectPointSample(f.renderer().drawn(0), full);
  const auto sampled = grab(f.view.window());
  f.send(vtkCommand::LeftButtonReleaseEvent, 200, 150);
  EXPECT_EQ(f.renderer().drawn(0), full) << "the release does not draw the full mesh";
  // The sample covers the shape's silhouette, if thinly.
  const auto still = grab(f.view.window());
  const std::vector<bool> cloud = silhouette(sampled, f.empty);
  const std::vector<bool> shape = silhouette(still, f.empty);
  std::size_t inShape = 0, lit = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    lit += cloud[i] ? 1 : 0;
    inShape += cloud[i] && shape[i] ? 1 : 0;
  }
  EXPECT_GT(lit, 2000u) << "the sample draws almost nothing";
  EXPECT_GT(static_cast<double>(inShape), 0.9 * static_cast<double>(lit))
      << "the sample is drawn outside the shape";
  // Later drags take it once it is made (well under 10 s here).
  vtkPolyData* drawn = full;
  auto isProxy = [&](vtkPolyData* d) {
    return d != full && d->GetNumberOfPolys() > 0;
  };
  for (int i = 0; i < 200 && !isProxy(drawn); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    f.send(vtkCommand::LeftButtonPressEvent, 200, 150);
    drawn = f.renderer().drawn(0);
    f.send(vtkCommand::LeftButtonReleaseEvent, 200, 150);
  }
  ASSERT_TRUE(isProxy(drawn)) << "the background proxy never came";
  EXPECT_FALSE(f.renderer().proxyPending(0));
  EXPECT_LE(qv::drawnTriangles(drawn), qv::SceneRenderer::kDefaultLodBudget * 5 / 4);
  // A bake (new points) makes the proxy stale: made again in the background.
  f.scene.at(0).polyData->GetPoints()->Modified();
  f.scene.at(0).polyData->Modified();
  f.view.render();
  EXPECT_TRUE(f.renderer().proxyPending(0));
  f.send(vtkCommand::LeftButtonPressEvent, 200, 150);
  EXPECT_NE(f.renderer().drawn(0), drawn) << "a stale proxy was drawn";
  expectPointSample(f.renderer().drawn(0), full);
  f.send(vtkCommand::LeftButtonReleaseEvent, 200, 150);
}

namespace {
// The proxy's triangles and bounds, for comparing two proxies of one shape.
struct ProxyShape {
  vtkIdType triangles;
  double bounds[6];
};
ProxyShape shapeOf(vtkPolyData* proxy) {
  ProxyShape s{qv::drawnTriangles(proxy), {}};
  proxy->GetBounds(s.bounds);
  return s;
}
} // namespace

TEST(LevelOfDetail, DoublePointsGetTheFiltersProxyOfTheSameShape) {
  // Float points take the flat clustering; doubles (a polydata from outside
  // toPolyData) VTK's quadric clustering. Both keep the budget and the shape.
  auto floats = qv::toPolyData(qvtest::makeTorus(500, 200, 1.0, 0.35));
  auto doubles = vtkSmartPointer<vtkPolyData>::New();
  doubles->DeepCopy(floats);
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->DeepCopy(floats->GetPoints());
  doubles->SetPoints(points);
  ASSERT_EQ(doubles->GetPoints()->GetDataType(), VTK_DOUBLE);
  const vtkIdType budget = 20000;
  const ProxyShape a = shapeOf(qv::makeLodProxy(floats, budget));
  const ProxyShape b = shapeOf(qv::makeLodProxy(doubles, budget));
  for (const ProxyShape& s : {a, b}) { // (the grid is sized from an estimate)
    EXPECT_LE(s.triangles, budget * 3 / 2);
    EXPECT_GE(s.triangles, budget / 8);
  }
  // The same grid: the same cells' triangles survive either way.
  EXPECT_NEAR(static_cast<double>(a.triangles), static_cast<double>(b.triangles),
              0.05 * static_cast<double>(b.triangles));
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(a.bounds[i], b.bounds[i], 0.05) << "bound " << i;
  }
}

TEST(LevelOfDetail, AProxyFromTheCopiedArraysIsThePolyDatasProxy) {
  // What a worker makes from lodSourceOf's copy is what makeLodProxy makes
  // from the polydata itself, value for value.
  auto full = qv::toPolyData(qvtest::makeTorus(400, 150, 1.0, 0.35));
  const qv::LodSource source = qv::lodSourceOf(full);
  ASSERT_FALSE(source.empty());
  auto a = qv::makeLodProxy(full, 15000);
  auto b = qv::makeLodProxy(source, 15000);
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  ASSERT_EQ(a->GetNumberOfPolys(), b->GetNumberOfPolys());
  ASSERT_GT(a->GetNumberOfPolys(), 1000);
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i) {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    ASSERT_EQ(p[0], q[0]);
    ASSERT_EQ(p[1], q[1]);
    ASSERT_EQ(p[2], q[2]);
  }
  vtkIdType na = 0, nb = 0;
  const vtkIdType *ia = nullptr, *ib = nullptr;
  a->GetPolys()->InitTraversal();
  b->GetPolys()->InitTraversal();
  while (a->GetPolys()->GetNextCell(na, ia)) {
    ASSERT_TRUE(b->GetPolys()->GetNextCell(nb, ib));
    ASSERT_EQ(std::vector<vtkIdType>(ia, ia + na), std::vector<vtkIdType>(ib, ib + nb));
  }
  ASSERT_NE(b->GetPointData()->GetNormals(), nullptr);
}
